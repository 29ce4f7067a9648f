# The seed paper's glue gun (PAPER.md): the paper robot's d7 = 195 mm already reaches the gun's
# tip, so the TCP is the flange itself. Schema: docs/tools.md.
name: paper_gun
notes: >-
  For paper2014 only: its last link length c4 = d7 = 195 mm is measured to the nozzle's tip, so
  the TCP is the flange (identity). The body is the 30 mm gun behind a 10 mm nozzle that
  solepath has always checked against the sole; the paper gives no mass, so 1 kg at the middle
  of the gun (97.5 mm before the flange's reference point, i.e. at z -97.5 in the flange frame,
  which here is also the TCP frame) is a plausible value, not a measured one.
tcp: [0, 0, 0, 0, 0, 0]
nozzle_length_mm: 10
body:
  - {from_mm: [0, 0, -10], to_mm: [0, 0, -160], radius_mm: 15}
mass_kg: 1.0
com_mm: [0, 0, -97.5]
