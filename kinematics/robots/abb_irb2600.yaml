# ABB IRB 2600-12/1.65. Schema: docs/robots.md.
name: abb_irb2600
vendor: abb
verified: false
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, flagged there as
  unverified (FORMATS.md). Axis ranges and speeds as recalled from ABB's IRB 2600 product
  specification (axis 2 -95/+155, axis 3 -180/+75 deg; 175/175/175/360/360/500 deg/s): plausible,
  not checked against the document. Accelerations are plausible placeholders.
opw: {a1: 150, a2: -115, b: 0, c1: 445, c2: 700, c3: 795, c4: 85}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-180, -95, -180, -400, -120, -400]
upper_deg: [180, 155, 75, 400, 120, 400]
max_speed_deg_s: [175, 175, 175, 360, 360, 500]
max_accel_deg_s2: [700, 700, 700, 1500, 1500, 2000]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 272 kg (IRB 2600-12/1.65 data sheet, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 73.44, com_mm: [75, 0, 267], inertia_kg_m2: [1.625, 1.625, 0.8262, 0, 0, 0], armature_kg_m2: 16.83}
  - {mass_kg: 59.84, com_mm: [0, 0, 350], inertia_kg_m2: [2.549, 2.549, 0.2111, 0, 0, 0], armature_kg_m2: 16.83}
  - {mass_kg: 46.24, com_mm: [-40.25, 0, 238.5], inertia_kg_m2: [0.982, 0.982, 0.2104, 0, 0, 0], armature_kg_m2: 10.1}
  - {mass_kg: 16.32, com_mm: [0, 0, -265], inertia_kg_m2: [0.3221, 0.3221, 0.02527, 0, 0, 0], armature_kg_m2: 2.524}
  - {mass_kg: 8.16, com_mm: [0, 0, 25.5], inertia_kg_m2: [0.008598, 0.008598, 0.00737, 0, 0, 0], armature_kg_m2: 2.524}
  - {mass_kg: 5.44, com_mm: [0, 0, -25.5], inertia_kg_m2: [0.002063, 0.002063, 0.001769, 0, 0, 0], armature_kg_m2: 1.346}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# ABB's dimension drawing of the IRB 2600 (product specification IRB 2600, "Dimensions") is the
# reference; the radii below are ESTIMATES (housing half widths as recalled), not measured from it.
collision:
  - # link 1
    - {a_mm: [0, 0, 155.8], b_mm: [0, 0, 445], radius_mm: 190}
    - {a_mm: [0, 0, 445], b_mm: [150, 0, 445], radius_mm: 110}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 700], radius_mm: 110}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-115, 0, 0], radius_mm: 90}
    - {a_mm: [-115, 0, 0], b_mm: [-115, 0, 725], radius_mm: 90}
  - # link 4
    - {a_mm: [0, 0, -70], b_mm: [0, 0, 0], radius_mm: 70}
  - # link 5
    - {a_mm: [0, -70, 0], b_mm: [0, 70, 0], radius_mm: 65}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 75], radius_mm: 40}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 40}
# Home: ABB's calibration position (every axis 0: upper arm up, forearm forward).
home_deg: [0, 0, 0, 0, 0, 0]
