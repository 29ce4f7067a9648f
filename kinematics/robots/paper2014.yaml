# The seed paper's arm (PAPER.md, Table 1) in OPW form. Schema: docs/robots.md.
name: paper2014
vendor: ""
verified: false
notes: >-
  The seed paper's 6-axis arm (Table 1: a1 150, d1 300, a2 260, a3 60, d4 260, d7 195 mm) as an
  OPW model. a2 = -60 because OPW counts a2 negative when the forearm axis sits above axis 3 with
  the forearm pointing forward, which is where the paper's DH offset a3 = +60 puts it (checked in
  tests/kinematics/test_opw.cpp against the paper's own DH chain and IK). c4 = d7 = 195 mm is
  measured to the glue-gun tip, so this robot's default tool is the flange itself. The paper gives
  no zero pose, offsets, limits, speeds or accelerations: zero has the upper arm up and the forearm
  forward (axis 3 offset -90 deg, like the ABB presets); limits as suggested in PAPER.md; speeds
  and accelerations are plausible for a small arm, not from any data sheet.
opw: {a1: 150, a2: -60, b: 0, c1: 300, c2: 260, c3: 260, c4: 195}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-170, -120, -150, -185, -120, -350]
upper_deg: [170, 120, 150, 185, 120, 350]
max_speed_deg_s: [250, 250, 250, 400, 400, 600]
max_accel_deg_s2: [1000, 1000, 1000, 2000, 2000, 3000]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 30 kg (the paper gives none; a plausible small arm with a glue gun): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 8.1, com_mm: [75, 0, 180], inertia_kg_m2: [0.1063, 0.1063, 0.09113, 0, 0, 0], armature_kg_m2: 0.4268}
  - {mass_kg: 6.6, com_mm: [0, 0, 130], inertia_kg_m2: [0.03879, 0.03879, 0.003212, 0, 0, 0], armature_kg_m2: 0.4268}
  - {mass_kg: 5.1, com_mm: [-21, 0, 78], inertia_kg_m2: [0.01158, 0.01158, 0.002482, 0, 0, 0], armature_kg_m2: 0.2561}
  - {mass_kg: 1.8, com_mm: [0, 0, -86.67], inertia_kg_m2: [0.003799, 0.003799, 0.0002981, 0, 0, 0], armature_kg_m2: 0.06402}
  - {mass_kg: 0.9, com_mm: [0, 0, 58.5], inertia_kg_m2: [0.004991, 0.004991, 0.004278, 0, 0, 0], armature_kg_m2: 0.06402}
  - {mass_kg: 0.6, com_mm: [0, 0, -58.5], inertia_kg_m2: [0.001198, 0.001198, 0.001027, 0, 0, 0], armature_kg_m2: 0.03415}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# The paper gives no drawing (PAPER.md): every radius below is an ESTIMATE for a small arm.
# Link 6 is the glue gun (c4 reaches its tip): the tool.body_* default gun, 15 mm round from
# 10 mm (the nozzle) to 160 mm behind the tip, behind a 40 mm wrist neck on link 5.
collision:
  - # link 1
    - {a_mm: [0, 0, 105], b_mm: [0, 0, 300], radius_mm: 90}
    - {a_mm: [0, 0, 300], b_mm: [150, 0, 300], radius_mm: 50}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 260], radius_mm: 50}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-60, 0, 0], radius_mm: 45}
    - {a_mm: [-60, 0, 0], b_mm: [-60, 0, 220], radius_mm: 45}
  - # link 4
    - {a_mm: [0, 0, -40], b_mm: [0, 0, 0], radius_mm: 40}
  - # link 5
    - {a_mm: [0, -45, 0], b_mm: [0, 45, 0], radius_mm: 40}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 40], radius_mm: 40}
  - # link 6
    - {a_mm: [0, 0, -145], b_mm: [0, 0, -25], radius_mm: 15}
# Home: every joint 0 (upper arm up, forearm forward).
home_deg: [0, 0, 0, 0, 0, 0]
