# A glue gun bent 45 deg: a straight part on the flange axis, then the front part and nozzle
# turned 45 deg about the flange's y axis. Schema: docs/tools.md.
name: angled_gun_45
notes: >-
  Geometry (flange frame, mm): a 40 mm wide body on the flange axis from the flange to the bend
  at z 100; from the bend a 30 mm wide front part 80 mm long along (sin 45, 0, cos 45), then a
  10 mm nozzle. The TCP is the nozzle's tip, 90 mm from the bend: (63.640, 0, 163.640), its z
  axis along the front part (A 0, B 45, C 0). In the TCP frame the front part runs on the tool
  axis from z -10 to z -90 (the bend) and the rear part from the bend (0, 0, -90) to the flange
  (70.711, 0, -160.711). Mass 1.5 kg with its centre at (12, 0, 85) in the flange frame:
  plausible values chosen for the shape, not one maker's data. Not round about the tool axis:
  frames leans the axis for the front part only; export's safety gate checks both parts at
  every pose (docs/tools.md).
tcp: [63.640, 0, 163.640, 0, 45, 0]
nozzle_length_mm: 10
body:
  - {from_mm: [0, 0, -10], to_mm: [0, 0, -90], radius_mm: 15}
  - {from_mm: [0, 0, -90], to_mm: [70.711, 0, -160.711], radius_mm: 20}
mass_kg: 1.5
com_mm: [12, 0, 85]
