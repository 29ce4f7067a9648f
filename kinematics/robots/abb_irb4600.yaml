# ABB IRB 4600-60/2.05. Schema: docs/robots.md.
name: abb_irb4600
vendor: abb
verified: false
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, flagged there as
  unverified (FORMATS.md). Axis ranges and speeds as recalled from ABB's IRB 4600 product
  specification (axis 2 -90/+150, axis 3 -180/+75, axis 5 -125/+120 deg;
  175/175/175/250/250/360 deg/s): plausible, not checked against the document. Accelerations are
  plausible placeholders.
opw: {a1: 175, a2: -175, b: 0, c1: 495, c2: 900, c3: 960, c4: 135}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-180, -90, -180, -400, -125, -400]
upper_deg: [180, 150, 75, 400, 120, 400]
max_speed_deg_s: [175, 175, 175, 250, 250, 360]
max_accel_deg_s2: [600, 600, 600, 1200, 1200, 1800]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 425 kg (IRB 4600-60/2.05 data sheet, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 114.8, com_mm: [87.5, 0, 297], inertia_kg_m2: [3.222, 3.222, 1.757, 0, 0, 0], armature_kg_m2: 35.4}
  - {mass_kg: 93.5, com_mm: [0, 0, 450], inertia_kg_m2: [6.584, 6.584, 0.5453, 0, 0, 0], armature_kg_m2: 35.4}
  - {mass_kg: 72.25, com_mm: [-61.25, 0, 288], inertia_kg_m2: [2.237, 2.237, 0.4794, 0, 0, 0], armature_kg_m2: 21.24}
  - {mass_kg: 25.5, com_mm: [0, 0, -320], inertia_kg_m2: [0.7338, 0.7338, 0.05758, 0, 0, 0], armature_kg_m2: 5.31}
  - {mass_kg: 12.75, com_mm: [0, 0, 40.5], inertia_kg_m2: [0.03389, 0.03389, 0.02905, 0, 0, 0], armature_kg_m2: 5.31}
  - {mass_kg: 8.5, com_mm: [0, 0, -40.5], inertia_kg_m2: [0.008133, 0.008133, 0.006971, 0, 0, 0], armature_kg_m2: 2.832}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# ABB's dimension drawing of the IRB 4600 (product specification IRB 4600, "Dimensions") is the
# reference; the radii below are ESTIMATES (housing half widths as recalled), not measured from it.
collision:
  - # link 1
    - {a_mm: [0, 0, 173.2], b_mm: [0, 0, 495], radius_mm: 250}
    - {a_mm: [0, 0, 495], b_mm: [175, 0, 495], radius_mm: 150}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 900], radius_mm: 150}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-175, 0, 0], radius_mm: 120}
    - {a_mm: [-175, 0, 0], b_mm: [-175, 0, 870], radius_mm: 120}
  - # link 4
    - {a_mm: [0, 0, -90], b_mm: [0, 0, 0], radius_mm: 90}
  - # link 5
    - {a_mm: [0, -90, 0], b_mm: [0, 90, 0], radius_mm: 80}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 125], radius_mm: 60}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 60}
# Home: ABB's calibration position (every axis 0: upper arm up, forearm forward).
home_deg: [0, 0, 0, 0, 0, 0]
