format: gaitscope-calibration/1
model: gyro_bias_scale
device: gaitwatch
unit: left_shank
sensor: gyr
axes: [y]
raw_unit: counts
physical_unit: deg/s
parameters:
  y:
    k: -5.84
    b: 11591.0
created: '2014'
source: GaitWatch lab published calibration tables (2014 GaitWatch Manager GUI), as quoted in GaitScope
  issue 3 section 7
source_sha256: null
software: null
notes: 'Lab table (gyroscopes): w = (raw - b)/k in deg/s, k in counts per deg/s carrying the axis sign
  of the device description (-1 for leg Y, arm X, trunk X), b in counts.'
quality: null
