format: gaitscope-calibration/1
model: two_point
device: gaitwatch
unit: right_thigh
sensor: acc
axes: [x, z]
raw_unit: counts
physical_unit: g
parameters:
  x:
    k: 0.000436
    b: -5.44
  z:
    k: 0.000443
    b: -5.34
created: '2014'
source: GaitWatch lab published calibration tables (2014 GaitWatch Manager GUI), as quoted in GaitScope
  issue 3 section 7
source_sha256: null
software: null
notes: 'Lab table (1-axis accelerometers): a = k*raw + b in g, k in g/count, b in g.'
quality: null
