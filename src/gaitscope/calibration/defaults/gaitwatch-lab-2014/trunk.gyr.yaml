format: gaitscope-calibration/1
model: gyro_bias_scale
device: gaitwatch
unit: trunk
sensor: gyr
axes: [x, y, z]
raw_unit: counts
physical_unit: deg/s
parameters:
  x:
    k: -16.15
    b: -10.0
  y:
    k: 16.02
    b: 62.0
  z:
    k: 16.23
    b: 31.0
created: '2014'
source: GaitWatch lab published calibration tables (2014 GaitWatch Manager GUI), as quoted in GaitScope
  issue 3 section 7
source_sha256: null
software: null
notes: 'Lab table (gyroscopes): w = (raw - b)/k in deg/s, k in counts per deg/s carrying the axis sign
  of the device description (-1 for leg Y, arm X, trunk X), b in counts.'
quality: null
