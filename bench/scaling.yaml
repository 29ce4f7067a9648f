# The job of bench/run_scaling.sh: the defaults (all four program formats, no dumps) on the
# classic sample, with the part placed where `cell.part_pose: auto` puts the classic sole
# (run `solepath run SOLE.stl` once and read report.json cell.part_pose_base). A production cell
# has its fixture's pose; the placement search is a per-cell set-up whose cost does not depend
# on the mesh (bench/README.md gives it separately).
cell:
  part_pose: [-1.44, -231.94, 20.99, 0, 0, 0]
