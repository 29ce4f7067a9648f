(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('solepath-data').textContent);

  function fmt(v) {
    if (!isFinite(v)) return String(v);
    var a = Math.abs(v);
    return a >= 1000 ? v.toFixed(0) : a >= 10 ? v.toFixed(2) : v.toPrecision(3);
  }

  // ---- plot readouts
  Array.prototype.forEach.call(document.querySelectorAll('svg.plot'), function (svg) {
    var m = {};
    ['x0', 'x1', 'y0', 'y1', 'px0', 'px1', 'py0', 'py1'].forEach(function (k) { m[k] = parseFloat(svg.getAttribute('data-' + k)); });
    var series = {};
    var order = [];
    Array.prototype.forEach.call(svg.querySelectorAll('polyline[data-name]'), function (line) {
      var name = line.getAttribute('data-name');
      if (!series[name]) { series[name] = []; order.push(name); }
      line.getAttribute('points').trim().split(/\s+/).forEach(function (pair) {
        var xy = pair.split(',');
        series[name].push([parseFloat(xy[0]), parseFloat(xy[1])]);
      });
    });
    order.forEach(function (name) { series[name].sort(function (a, b) { return a[0] - b[0]; }); });
    var cursor = svg.querySelector('.cursor');
    var tip = svg.parentNode.querySelector('.tip');
    var note = tip ? tip.textContent : '';
    var xlabel = svg.getAttribute('data-xlabel');
    function value(py) { return m.y0 + (m.py0 - py) * (m.y1 - m.y0) / (m.py0 - m.py1); }
    svg.addEventListener('mousemove', function (event) {
      var box = svg.getBoundingClientRect();
      var px = (event.clientX - box.left) * svg.viewBox.baseVal.width / box.width;
      if (px < m.px0 || px > m.px1) return;
      var x = m.x0 + (px - m.px0) * (m.x1 - m.x0) / (m.px1 - m.px0);
      cursor.setAttribute('x1', px); cursor.setAttribute('x2', px);
      cursor.setAttribute('visibility', 'visible');
      var parts = [];
      order.forEach(function (name) {
        var pts = series[name], lo = 0, hi = pts.length - 1;
        if (hi < 0) return;
        while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (pts[mid][0] < px) lo = mid; else hi = mid; }
        var best = Math.abs(pts[lo][0] - px) <= Math.abs(pts[hi][0] - px) ? pts[lo] : pts[hi];
        parts.push(name + ' ' + fmt(value(best[1])));
      });
      if (tip) tip.textContent = xlabel + ' ' + fmt(x) + ':  ' + parts.join(',  ');
    });
    svg.addEventListener('mouseleave', function () {
      cursor.setAttribute('visibility', 'hidden');
      if (tip) tip.textContent = note;
    });
  });

  // ---- 3D view: orthographic, painter's order, mesh + path + tool frames
  var canvas = document.getElementById('view3d-canvas');
  if (canvas && data.mesh) {
    var ctx = canvas.getContext('2d');
    var V = data.mesh.v, F = data.mesh.f, P = data.path || [], M = data.margin || [];
    var nf = F.length / 3;
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (var i = 0; i < V.length; i += 3) for (var k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], V[i + k]); hi[k] = Math.max(hi[k], V[i + k]); }
    var centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
    var radius = 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
    var normals = new Float64Array(nf * 3);
    for (var f = 0; f < nf; ++f) {
      var a = 3 * F[3 * f], b = 3 * F[3 * f + 1], c = 3 * F[3 * f + 2];
      var ux = V[b] - V[a], uy = V[b + 1] - V[a + 1], uz = V[b + 2] - V[a + 2];
      var vx = V[c] - V[a], vy = V[c + 1] - V[a + 1], vz = V[c + 2] - V[a + 2];
      var nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      var len = Math.hypot(nx, ny, nz) || 1;
      normals[3 * f] = nx / len; normals[3 * f + 1] = ny / len; normals[3 * f + 2] = nz / len;
    }
    var view = { az: -2.2, el: 0.6, zoom: 1 };
    var presets = { top: [-Math.PI / 2, Math.PI / 2], side: [-Math.PI / 2, 0], iso: [-2.2, 0.6] };
    var dirty = true;
    function draw() {
      dirty = false;
      var dpr = window.devicePixelRatio || 1;
      var w = canvas.clientWidth, h = canvas.clientHeight;
      if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
        canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
      }
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = '#fbfaf7'; ctx.fillRect(0, 0, w, h);
      var ce = Math.cos(view.el), se = Math.sin(view.el), ca = Math.cos(view.az), sa = Math.sin(view.az);
      var e = [ce * ca, ce * sa, se];             // toward the viewer
      var r = [-sa, ca, 0];                       // screen right
      var u = [e[1] * r[2] - e[2] * r[1], e[2] * r[0] - e[0] * r[2], e[0] * r[1] - e[1] * r[0]];  // screen up
      var s = view.zoom * 0.92 * Math.min(w, h) / (2 * radius);
      function project(x, y, z) {
        var dx = x - centre[0], dy = y - centre[1], dz = z - centre[2];
        return [w / 2 + s * (dx * r[0] + dy * r[1] + dz * r[2]), h / 2 - s * (dx * u[0] + dy * u[1] + dz * u[2]),
                dx * e[0] + dy * e[1] + dz * e[2]];
      }
      var pv = new Float64Array(V.length);
      for (var i = 0; i < V.length; i += 3) { var q = project(V[i], V[i + 1], V[i + 2]); pv[i] = q[0]; pv[i + 1] = q[1]; pv[i + 2] = q[2]; }
      var items = [];
      for (var f = 0; f < nf; ++f) {
        var a = 3 * F[3 * f], b = 3 * F[3 * f + 1], c = 3 * F[3 * f + 2];
        items.push({ d: (pv[a + 2] + pv[b + 2] + pv[c + 2]) / 3, f: f });
      }
      // Path and frames sit on the surface: a small bias toward the viewer keeps them in front of
      // the faces they lie on, while the far side of the sole still hides them.
      var bias = 0.012 * radius;
      var pp = P.map(function (p) { return project(p[0], p[1], p[2]); });
      for (var i = 0; i < pp.length; ++i) {
        var j = (i + 1) % pp.length;
        items.push({ d: (pp[i][2] + pp[j][2]) / 2 + bias, seg: [pp[i], pp[j]], colour: M.length ? M[i] : '#333', width: 2.5 });
      }
      (data.frames || []).forEach(function (fr) {
        var L = data.axis_mm;
        var p = project(fr.p[0], fr.p[1], fr.p[2]);
        [[fr.x, '#d62728', 1], [fr.y, '#2ca02c', 1], [fr.z, '#1f5fbf', -1]].forEach(function (ax) {
          var q = project(fr.p[0] + ax[2] * L * ax[0][0], fr.p[1] + ax[2] * L * ax[0][1], fr.p[2] + ax[2] * L * ax[0][2]);
          items.push({ d: (p[2] + q[2]) / 2 + bias, seg: [p, q], colour: ax[1], width: 1.5 });
        });
      });
      items.sort(function (x, y) { return x.d - y.d; });
      ctx.lineJoin = 'round'; ctx.lineCap = 'round';
      items.forEach(function (it) {
        if (it.seg) {
          ctx.strokeStyle = it.colour; ctx.lineWidth = it.width;
          ctx.beginPath(); ctx.moveTo(it.seg[0][0], it.seg[0][1]); ctx.lineTo(it.seg[1][0], it.seg[1][1]); ctx.stroke();
          return;
        }
        var f = it.f, a = 3 * F[3 * f], b = 3 * F[3 * f + 1], c = 3 * F[3 * f + 2];
        var lambert = Math.abs(normals[3 * f] * e[0] + normals[3 * f + 1] * e[1] + normals[3 * f + 2] * e[2]);
        var g = 0.42 + 0.58 * lambert;
        var colour = 'rgb(' + Math.round(226 * g) + ',' + Math.round(216 * g) + ',' + Math.round(196 * g) + ')';
        ctx.fillStyle = colour; ctx.strokeStyle = colour; ctx.lineWidth = 0.6;
        ctx.beginPath(); ctx.moveTo(pv[a], pv[a + 1]); ctx.lineTo(pv[b], pv[b + 1]); ctx.lineTo(pv[c], pv[c + 1]);
        ctx.closePath(); ctx.fill(); ctx.stroke();
      });
      if (pp.length) {
        ctx.strokeStyle = '#111'; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(pp[0][0], pp[0][1], 6, 0, 2 * Math.PI); ctx.stroke();
        ctx.fillStyle = '#111'; ctx.font = '12px sans-serif'; ctx.fillText('start', pp[0][0] + 9, pp[0][1] - 8);
      }
      canvas.setAttribute('data-drawn', String(items.length));
    }
    function request() { if (!dirty) { dirty = true; window.requestAnimationFrame(draw); } }
    var drag = null;
    canvas.addEventListener('pointerdown', function (ev) { drag = [ev.clientX, ev.clientY]; canvas.setPointerCapture(ev.pointerId); });
    canvas.addEventListener('pointerup', function (ev) { drag = null; canvas.releasePointerCapture(ev.pointerId); });
    canvas.addEventListener('pointermove', function (ev) {
      if (!drag) return;
      view.az -= 0.01 * (ev.clientX - drag[0]);
      view.el = Math.max(-Math.PI / 2, Math.min(Math.PI / 2, view.el + 0.01 * (ev.clientY - drag[1])));
      drag = [ev.clientX, ev.clientY];
      request();
    });
    canvas.addEventListener('wheel', function (ev) {
      ev.preventDefault();
      view.zoom = Math.max(0.2, Math.min(30, view.zoom * Math.exp(-0.0015 * ev.deltaY)));
      request();
    }, { passive: false });
    Array.prototype.forEach.call(document.querySelectorAll('button[data-view]'), function (button) {
      button.addEventListener('click', function () {
        var p = presets[button.getAttribute('data-view')];
        view.az = p[0]; view.el = p[1]; view.zoom = 1;
        request();
      });
    });
    window.addEventListener('resize', request);
    draw();
  }
  document.body.setAttribute('data-ready', '1');
})();
