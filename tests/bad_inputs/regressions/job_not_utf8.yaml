robot: paper201만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만만�4
orient: {up: "+z", toe: "+x"}
resample: {spacing_mm: 8}
frames: {spin: fixed}
cell: {part_pose: [300, 0, 200, 90, 0, 0]}
