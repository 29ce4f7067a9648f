# KUKA KR 6 R700 sixx (KR AGILUS). Schema: docs/robots.md.
name: kuka_kr6_r700
vendor: kuka
verified: true
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, verified there
  against the real robot; FK at all joints 0.2 rad reproduces the published check value
  (FORMATS.md, tests/kinematics/test_opw.cpp). Axis ranges and speeds as recalled from KUKA's
  KR AGILUS sixx data sheet (A2 -190/+45, A3 -120/+156 deg; 360/300/360/381/388/615 deg/s):
  plausible, not checked against the document. KUKA publishes no joint accelerations; the values
  here are plausible placeholders.
opw: {a1: 25, a2: -35, b: 0, c1: 400, c2: 315, c3: 365, c4: 80}
offsets_deg: [0, -90, 0, 0, 0, 0]
signs: [-1, 1, 1, -1, 1, -1]
lower_deg: [-170, -190, -120, -185, -120, -350]
upper_deg: [170, 45, 156, 185, 120, 350]
max_speed_deg_s: [360, 300, 360, 381, 388, 615]
max_accel_deg_s2: [1500, 1500, 1500, 2500, 2500, 4000]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 50 kg (KR 6 R700 sixx data sheet, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 13.5, com_mm: [12.5, 0, 240], inertia_kg_m2: [0.2286, 0.2286, 0.0972, 0, 0, 0], armature_kg_m2: 1}
  - {mass_kg: 11, com_mm: [0, 0, 157.5], inertia_kg_m2: [0.09489, 0.09489, 0.007859, 0, 0, 0], armature_kg_m2: 1}
  - {mass_kg: 8.5, com_mm: [-12.25, 0, 109.5], inertia_kg_m2: [0.03805, 0.03805, 0.008153, 0, 0, 0], armature_kg_m2: 0.6}
  - {mass_kg: 3, com_mm: [0, 0, -121.7], inertia_kg_m2: [0.01248, 0.01248, 0.0009792, 0, 0, 0], armature_kg_m2: 0.15}
  - {mass_kg: 1.5, com_mm: [0, 0, 24], inertia_kg_m2: [0.0014, 0.0014, 0.0012, 0, 0, 0], armature_kg_m2: 0.15}
  - {mass_kg: 1, com_mm: [0, 0, -24], inertia_kg_m2: [0.000336, 0.000336, 0.000288, 0, 0, 0], armature_kg_m2: 0.08}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# KUKA's dimension drawing of the KR 6 R700 sixx (KR AGILUS sixx specification, "Dimensions"
# figure) is the reference; the radii below are ESTIMATES (the housings' half widths as recalled from
# it: turret 200 mm wide, arms 110-130 mm, ISO 9409-1-31.5 flange), not measured from the document.
collision:
  - # link 1
    - {a_mm: [0, 0, 140], b_mm: [0, 0, 400], radius_mm: 100}
    - {a_mm: [0, 0, 400], b_mm: [25, 0, 400], radius_mm: 65}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 315], radius_mm: 65}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-35, 0, 0], radius_mm: 55}
    - {a_mm: [-35, 0, 0], b_mm: [-35, 0, 320], radius_mm: 55}
  - # link 4
    - {a_mm: [0, 0, -45], b_mm: [0, 0, 0], radius_mm: 45}
  - # link 5
    - {a_mm: [0, -45, 0], b_mm: [0, 45, 0], radius_mm: 40}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 70], radius_mm: 20}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 20}
# Home: KUKA's HOME ($H_POS as delivered: A2 -90, A3 +90, the rest 0).
home_deg: [0, -90, 90, 0, 0, 0]
