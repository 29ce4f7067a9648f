# ABB IRB 2400/10. Schema: docs/robots.md.
name: abb_irb2400
vendor: abb
verified: true
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, verified there
  against the real robot (FORMATS.md). Axis ranges and speeds as recalled from ABB's IRB 2400
  product specification (axis 3 +65/-60 deg, axis 6 +-400 deg; 150/150/150/360/360/450 deg/s):
  plausible, not checked against the document. ABB publishes no joint accelerations; the values
  here are plausible placeholders.
opw: {a1: 100, a2: -135, b: 0, c1: 615, c2: 705, c3: 755, c4: 85}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-180, -100, -60, -200, -120, -400]
upper_deg: [180, 110, 65, 200, 120, 400]
max_speed_deg_s: [150, 150, 150, 360, 360, 450]
max_accel_deg_s2: [600, 600, 600, 1500, 1500, 2000]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 380 kg (IRB 2400/10 data sheet, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 102.6, com_mm: [50, 0, 369], inertia_kg_m2: [4.107, 4.107, 1.746, 0, 0, 0], armature_kg_m2: 29.38}
  - {mass_kg: 83.6, com_mm: [0, 0, 352.5], inertia_kg_m2: [3.612, 3.612, 0.2992, 0, 0, 0], armature_kg_m2: 29.38}
  - {mass_kg: 64.6, com_mm: [-47.25, 0, 226.5], inertia_kg_m2: [1.237, 1.237, 0.2651, 0, 0, 0], armature_kg_m2: 17.63}
  - {mass_kg: 22.8, com_mm: [0, 0, -251.7], inertia_kg_m2: [0.4058, 0.4058, 0.03184, 0, 0, 0], armature_kg_m2: 4.407}
  - {mass_kg: 11.4, com_mm: [0, 0, 25.5], inertia_kg_m2: [0.01201, 0.01201, 0.0103, 0, 0, 0], armature_kg_m2: 4.407}
  - {mass_kg: 7.6, com_mm: [0, 0, -25.5], inertia_kg_m2: [0.002883, 0.002883, 0.002471, 0, 0, 0], armature_kg_m2: 2.35}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# ABB's dimension drawing of the IRB 2400 (product specification IRB 2400, "Dimensions") is the
# reference; the radii below are ESTIMATES (housing half widths as recalled), not measured from it.
collision:
  - # link 1
    - {a_mm: [0, 0, 215.2], b_mm: [0, 0, 615], radius_mm: 200}
    - {a_mm: [0, 0, 615], b_mm: [100, 0, 615], radius_mm: 110}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 705], radius_mm: 110}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [-135, 0, 0], radius_mm: 90}
    - {a_mm: [-135, 0, 0], b_mm: [-135, 0, 685], radius_mm: 90}
  - # link 4
    - {a_mm: [0, 0, -70], b_mm: [0, 0, 0], radius_mm: 70}
  - # link 5
    - {a_mm: [0, -70, 0], b_mm: [0, 70, 0], radius_mm: 65}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 75], radius_mm: 40}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 40}
# Home: ABB's calibration position (every axis 0: upper arm up, forearm forward).
home_deg: [0, 0, 0, 0, 0, 0]
