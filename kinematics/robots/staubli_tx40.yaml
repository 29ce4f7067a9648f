# Staubli TX40. Schema: docs/robots.md.
name: staubli_tx40
vendor: staubli
verified: false
notes: >-
  OPW parameters, offsets and signs from the set published with opw_kinematics, flagged there as
  unverified (FORMATS.md); the TX40 has a lateral offset b = 35 mm and no shoulder offset. Axis
  ranges and speeds as recalled from Staubli's TX40 data sheet (J5 -120/+133.5 deg;
  555/475/585/1035/1135/1575 deg/s): plausible, not checked against the document. Accelerations
  are plausible placeholders.
opw: {a1: 0, a2: 0, b: 35, c1: 320, c2: 225, c3: 225, c4: 65}
offsets_deg: [0, 0, -90, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-180, -125, -138, -270, -120, -270]
upper_deg: [180, 125, 138, 270, 133.5, 270]
max_speed_deg_s: [555, 475, 585, 1035, 1135, 1575]
max_accel_deg_s2: [2000, 2000, 2000, 4000, 4000, 6000]
# Mass data for simulate's rigid_body plant: ESTIMATES, not manufacturer data (no preset's
# maker publishes link inertias). Made by docs/estimate_link_inertias.py from the OPW lengths
# and a total mass of 27 kg (TX40 data sheet, as recalled): mass split over the links,
# rods and cylinders for the inertias (kg m^2, about the centre of mass, link frames of
# docs/stages/simulate.md, centre of mass in mm), armature = reflected motor inertia.
links:
  - {mass_kg: 7.29, com_mm: [0, 0, 192], inertia_kg_m2: [0.079, 0.079, 0.03359, 0, 0, 0], armature_kg_m2: 0.3581}
  - {mass_kg: 5.94, com_mm: [0, 0, 112.5], inertia_kg_m2: [0.02614, 0.02614, 0.002165, 0, 0, 0], armature_kg_m2: 0.3581}
  - {mass_kg: 4.59, com_mm: [0, 12.25, 67.5], inertia_kg_m2: [0.007808, 0.007808, 0.001673, 0, 0, 0], armature_kg_m2: 0.2149}
  - {mass_kg: 1.62, com_mm: [0, 0, -75], inertia_kg_m2: [0.002561, 0.002561, 0.0002009, 0, 0, 0], armature_kg_m2: 0.05371}
  - {mass_kg: 0.81, com_mm: [0, 0, 19.5], inertia_kg_m2: [0.0004991, 0.0004991, 0.0004278, 0, 0, 0], armature_kg_m2: 0.05371}
  - {mass_kg: 0.54, com_mm: [0, 0, -19.5], inertia_kg_m2: [0.0001198, 0.0001198, 0.0001027, 0, 0, 0], armature_kg_m2: 0.02865}
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# Staubli's dimension drawing of the TX40 (TX40 arm instruction manual, "Dimensions") is the
# reference; the radii below are ESTIMATES, not measured from it.
collision:
  - # link 1
    - {a_mm: [0, 0, 112], b_mm: [0, 0, 320], radius_mm: 80}
  - # link 2
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 225], radius_mm: 50}
  - # link 3
    - {a_mm: [0, 0, 0], b_mm: [0, 35, 0], radius_mm: 40}
    - {a_mm: [0, 35, 0], b_mm: [0, 35, 190], radius_mm: 40}
  - # link 4
    - {a_mm: [0, 0, -35], b_mm: [0, 0, 0], radius_mm: 35}
  - # link 5
    - {a_mm: [0, -40, 0], b_mm: [0, 40, 0], radius_mm: 30}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 55], radius_mm: 20}
  - # link 6
    - {a_mm: [0, 0, -10], b_mm: [0, 0, 0], radius_mm: 20}
# Home: every joint 0 of this preset's convention (upper arm up, forearm forward).
home_deg: [0, 0, 0, 0, 0, 0]
