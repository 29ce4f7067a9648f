# A straight glue gun on the flange axis, 150 mm from the flange to the nozzle's tip.
# Schema: docs/tools.md.
name: straight_gun_150
notes: >-
  The default tool of every arm but paper2014. The TCP is 150 mm along the flange's z axis,
  the tool axis along it. The body, 30 mm across, runs from the nozzle's back (10 mm behind the
  TCP) to the flange. Mass 1.2 kg with its centre 70 mm out along the flange axis: plausible
  for a small hot-melt or cold-glue gun, not one maker's data.
tcp: [0, 0, 150, 0, 0, 0]
nozzle_length_mm: 10
body:
  - {from_mm: [0, 0, -10], to_mm: [0, 0, -150], radius_mm: 15}
mass_kg: 1.2
com_mm: [0, 0, 70]
