# Universal Robots UR10e. Schema: docs/robots.md.
name: ur10e
vendor: ur
verified: false
notes: >-
  Not an OPW arm (offset wrist): class ur, solved by its own closed form (kinematics/src/ur.cpp).
  DH lengths are Universal Robots' published nominal values for the UR10e ("DH parameters for
  calculations of kinematics and dynamics", universal-robots.com: d1 0.1807, a2 -0.6127,
  a3 -0.57155, d4 0.17415, d5 0.11985, d6 0.11655 m); each real arm carries its own factory
  calibration on top of them, which these do not include. Joint angles are UR's own (the DH
  thetas: offsets 0, signs +1). Ranges +-360 deg on every joint; speeds 120 deg/s for base and
  shoulder, 180 deg/s for elbow and wrists, as in UR's e-Series data sheet as recalled, not
  checked against the document. UR publishes no joint accelerations; the values here are
  plausible placeholders.
class: ur
ur: {d1: 180.7, a2: -612.7, a3: -571.55, d4: 174.15, d5: 119.85, d6: 116.55}
offsets_deg: [0, 0, 0, 0, 0, 0]
signs: [1, 1, 1, 1, 1, 1]
lower_deg: [-360, -360, -360, -360, -360, -360]
upper_deg: [360, 360, 360, 360, 360, 360]
max_speed_deg_s: [120, 120, 180, 180, 180, 180]
max_accel_deg_s2: [600, 600, 800, 800, 800, 800]
# Collision model for the whole-arm check (docs/safety.md): capsules per link in the link
# frames of docs/robots.md (link_frames), laid along the kinematic lengths above.
# Universal Robots' dimension drawing of the UR10e (UR10e technical specifications / user manual,
# "Dimensions") is the reference; the radii and the tube offsets along the joint axes (upper arm
# at 176 mm, forearm at 39 mm in DH frames 1-3) are ESTIMATES as recalled from it, not measured.
collision:
  - # link 1
    - {a_mm: [0, -108.4, 0], b_mm: [0, 0, 0], radius_mm: 75}
    - {a_mm: [0, 0, 0], b_mm: [0, 0, 176], radius_mm: 75}
  - # link 2
    - {a_mm: [612.7, 0, 176], b_mm: [0, 0, 176], radius_mm: 55}
    - {a_mm: [0, 0, 176], b_mm: [0, 0, 39], radius_mm: 45}
  - # link 3
    - {a_mm: [571.5, 0, 39], b_mm: [0, 0, 39], radius_mm: 45}
  - # link 4
    - {a_mm: [0, -135.2, 0], b_mm: [0, 0, 0], radius_mm: 45}
  - # link 5
    - {a_mm: [0, 119.8, 0], b_mm: [0, 0, 0], radius_mm: 45}
  - # link 6
    - {a_mm: [0, 0, -116.5], b_mm: [0, 0, 0], radius_mm: 32}
# Home: UR's upright pose (base 0, shoulder -90, elbow 0, wrist 1 -90, wrist 2 0, wrist 3 0).
home_deg: [0, -90, 0, -90, 0, 0]
