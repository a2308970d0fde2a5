format: gaitscope-calibration/1
model: ellipsoid
device: gaitwatch
unit: trunk
sensor: acc
axes: [x, y, z]
raw_unit: counts
physical_unit: g
parameters:
  S:
  - [256.68, 0.0, 0.0]
  - [0.0, 262.74, 0.0]
  - [0.0, 0.0, 263.04]
  b: [-23.69, -6.95, 22.85]
  axis_signs: [1, 1, 1]
  norm: 1.0
created: '2014'
source: GaitWatch lab published calibration tables (2014 GaitWatch Manager GUI), as quoted in GaitScope
  issue 3 section 7
source_sha256: null
software: null
notes: 'Lab table (trunk 3-axis accelerometer): x = D*inv(S)*(raw - b) in g, S in counts/g (diagonal in
  the table), b in counts.'
quality: null
