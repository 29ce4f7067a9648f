# The boot in ../shared/data/boot/ ("Boot" by inciprocal, CC BY 4.0; metres, tread along -y) on
# the KUKA KR 6 R700: glue round the tread side's rim, the sole placed automatically.
#   solepath run ../shared/data/boot/boot.obj -c samples/boot.yaml -o out
# Measured with no TCP (BootRim.JobFileServesEveryPointWithin5DegAndWritesThePrograms, before the
# tool presets): 208 points, every one on one branch, largest joint step 3.9 deg, the 30 mm x
# 150 mm gun body clear of the heel breast, the KRL programs written. NOT SERVED at present with
# the real 150 mm gun (issue 16 is open; the test is disabled and says why).
robot: kuka_kr6_r700    # a small arm (700 mm reach) for a 307 mm boot: see cell.table_z_mm
orient:
  up: "-y"              # the tread side: orient's automatic choice is not confident on a whole boot
extract_rim:
  normal_radius_mm: 5   # the tread turns by up to 40 deg within 2 mm; 5 mm is what the rim tests use
frames:
  spin: optimal         # a round nozzle: ik chooses the turn about its axis
  # The tread's normals jump 20-40 deg between neighbouring points and the heel breast stands
  # nearly vertical: the tool axis follows the normals averaged over 32 mm of the path instead
  # (16-24 mm leave a 10-12 deg wrist step; docs/stages/frames.md).
  smooth_mm: 32
  # At the 17 mm heel breast the gun's body (tool.body_*) would meet the heel: the axis leans
  # away there (up to 49 deg, over the sole's edge), blended in and out with a 48 mm Gaussian so
  # the wrist's steps stay within ik.max_step_deg (with 24 or 32 mm no place does at 300 mm).
  clear_body_mm: 48
ik:
  max_step_deg: 5       # the bound on every joint step, the closing one included
cell:
  part_pose: auto       # placed by the search (docs/stages/ik.md)
  # The table 300 mm above the robot's base: 250, 300 and 350 mm serve the whole rim on one
  # branch within 5 deg steps (largest 4.9, 3.9, 3.8 deg); at 0, 100, 200 and 400 mm no place
  # does (the wrist nears its singularity or a joint its limit). 300 is the middle.
  table_z_mm: 300
tool:
  # The arm's default gun (docs/tools.md): TCP 150 mm out along the flange axis, its 30 mm body
  # from the nozzle's back to the flange, checked against the boot before export. With it the
  # table height above was tuned for no TCP at all; see the branch report of issue 16.
  preset: straight_gun_150
