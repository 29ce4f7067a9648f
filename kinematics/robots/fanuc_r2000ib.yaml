# Fanuc R-2000iB/200R. Schema: docs/robots.md.
name: fanuc_r2000ib
vendor: fanuc
verified: false
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, flagged there as
  unverified (FORMATS.md). The model's J3 is relative to the upper arm; a Fanuc controller measures
  J3 against the horizontal (J2/J3 interaction, controller J3 about model J3 plus J2), which these
  offsets and signs cannot express: convert at the boundary and check against the robot's manual.
  Axis ranges, speeds and accelerations are plausible values for the R-2000iB family, not checked
  against a data sheet.
opw: {a1: 720, a2: -225, b: 0, c1: 600, c2: 1075, c3: 1280, c4: 235}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-180, -60, -130, -360, -125, -360]
upper_deg: [180, 75, 140, 360, 125, 360]
max_speed_deg_s: [105, 105, 105, 130, 130, 210]
max_accel_deg_s2: [300, 300, 300, 500, 500, 800]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 1190 kg (R-2000iB/200R, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 321.3, com_mm: [360, 0, 360], inertia_kg_m2: [51.28, 51.28, 83.28, 0, 0, 0], armature_kg_m2: 196.9}
  - {mass_kg: 261.8, com_mm: [0, 0, 537.5], inertia_kg_m2: [26.3, 26.3, 2.178, 0, 0, 0], armature_kg_m2: 196.9}
  - {mass_kg: 202.3, com_mm: [-78.75, 0, 384], inertia_kg_m2: [11.14, 11.14, 2.386, 0, 0, 0], armature_kg_m2: 118.2}
  - {mass_kg: 71.4, com_mm: [0, 0, -426.7], inertia_kg_m2: [3.653, 3.653, 0.2866, 0, 0, 0], armature_kg_m2: 29.54}
  - {mass_kg: 35.7, com_mm: [0, 0, 70.5], inertia_kg_m2: [0.2875, 0.2875, 0.2464, 0, 0, 0], armature_kg_m2: 29.54}
  - {mass_kg: 23.8, com_mm: [0, 0, -70.5], inertia_kg_m2: [0.069, 0.069, 0.05915, 0, 0, 0], armature_kg_m2: 15.75}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# FANUC's outline drawing of the R-2000iB (R-2000iB mechanical unit operator's manual, "Robot
# outline and operation area") is the reference; the radii below are ESTIMATES, not measured from it.
collision:
  - # link 1
    - {a_mm: [0, 0, 210], b_mm: [0, 0, 600], radius_mm: 350}
    - {a_mm: [0, 0, 600], b_mm: [720, 0, 600], radius_mm: 200}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 1075], radius_mm: 200}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-225, 0, 0], radius_mm: 160}
    - {a_mm: [-225, 0, 0], b_mm: [-225, 0, 1150], radius_mm: 160}
  - # link 4
    - {a_mm: [0, 0, -130], b_mm: [0, 0, 0], radius_mm: 130}
  - # link 5
    - {a_mm: [0, -120, 0], b_mm: [0, 120, 0], radius_mm: 110}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 225], radius_mm: 80}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 80}
# Home: FANUC's zero position (every axis 0: J2 arm up, J3 arm forward).
home_deg: [0, 0, 0, 0, 0, 0]
