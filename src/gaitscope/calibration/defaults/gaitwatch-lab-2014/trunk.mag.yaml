format: gaitscope-calibration/1
model: ellipsoid
device: gaitwatch
unit: trunk
sensor: mag
axes: [x, y, z]
raw_unit: counts
physical_unit: G
parameters:
  S:
  - [1750.0, 0.0, 0.0]
  - [0.0, 1970.0, 0.0]
  - [0.0, 0.0, 1830.0]
  b: [14.84, 102.43, -42.04]
  axis_signs: [1, 1, 1]
  norm: 0.482352
created: '2014'
source: GaitWatch lab published calibration tables (2014 GaitWatch Manager GUI), as quoted in GaitScope
  issue 3 section 7
source_sha256: null
software: null
notes: 'Lab table (trunk magnetometer, demultiplexed axes): x = D*inv(S)*(raw - b) in gauss, S in counts/G
  (diagonal in the table), b in counts; reference field 0.482352 G (Munich).'
quality: null
