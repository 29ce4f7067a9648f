# Universal Robots UR5e. Schema: docs/robots.md.
name: ur5e
vendor: ur
verified: false
notes: >-
  Not an OPW arm (offset wrist): class ur, solved by its own closed form (kinematics/src/ur.cpp).
  DH lengths are Universal Robots' published nominal values for the UR5e ("DH parameters for
  calculations of kinematics and dynamics", universal-robots.com: d1 0.1625, a2 -0.425,
  a3 -0.3922, d4 0.1333, d5 0.0997, d6 0.0996 m); each real arm carries its own factory
  calibration on top of them, which these do not include. Joint angles are UR's own (the DH
  thetas: offsets 0, signs +1). Ranges +-360 deg on every joint and 180 deg/s per joint as in
  UR's e-Series data sheet as recalled, not checked against the document. UR publishes no joint
  accelerations; the values here are plausible placeholders.
class: ur
ur: {d1: 162.5, a2: -425, a3: -392.2, d4: 133.3, d5: 99.7, d6: 99.6}
offsets_deg: [0, 0, 0, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-360, -360, -360, -360, -360, -360]
upper_deg: [360, 360, 360, 360, 360, 360]
max_speed_deg_s: [180, 180, 180, 180, 180, 180]
max_accel_deg_s2: [800, 800, 800, 800, 800, 800]
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# Universal Robots' dimension drawing of the UR5e (UR5e technical specifications / user manual,
# "Dimensions") is the reference; the radii and the tube offsets along the joint axes (upper arm
# at 138 mm, forearm at 7 mm in DH frames 1-3) are ESTIMATES as recalled from it, not measured.
collision:
  - # link 1
    - {a_mm: [0, -97.5, 0], b_mm: [0, 0, 0], radius_mm: 60}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 138], radius_mm: 60}
  - # link 2
    - {a_mm: [425, 0, 138], b_mm: [0, 0, 138], radius_mm: 45}
    - {a_mm: [0, 0, 138], b_mm: [0, 0, 7], radius_mm: 38}
  - # link 3
    - {a_mm: [392.2, 0, 7], b_mm: [0, 0, 7], radius_mm: 38}
  - # link 4
    - {a_mm: [0, -126.3, 0], b_mm: [0, 0, 0], radius_mm: 38}
  - # link 5
    - {a_mm: [0, 99.7, 0], b_mm: [0, 0, 0], radius_mm: 38}
  - # link 6
    - {a_mm: [0, 0, -99.6], b_mm: [0, 0, 0], radius_mm: 32}
# Home: UR's upright pose (base 0, shoulder -90, elbow 0, wrist 1 -90, wrist 2 0, wrist 3 0).
home_deg: [0, -90, 0, -90, 0, 0]
