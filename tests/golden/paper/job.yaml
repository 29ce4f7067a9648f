# The seed paper's case (../shared/PAPER.md): a 581.9 mm rim at a 5 mm glue margin, sampled at
# 146 equal arc-length points, 0.1 s per interval (14.6 s round the closed rim), the paper's robot.
robot: paper2014
orient:
  up: "+z"              # the sample is written in its own sole frame: z up, x heel to toe
  toe: "+x"
extract_rim:
  inset_mm: 5
resample:
  points: 146
frames:
  method: surface
  spin: fixed           # the paper fixes the spin by its tangent; the golden keeps that
trajectory:
  sample_time_s: 0.1
cell:
  # Toe along base +y, the sole's bottom at base z = 200: the part frame's origin is the top of the
  # bonding surface, 20.993366241455078 mm (float32 in the STL) above the bottom. Pinned, so the
  # golden does not move with the automatic placement.
  part_pose: [300, 0, 220.99336624145508, 90, 0, 0]
