robot: paper2014
"resample\nx": 1
