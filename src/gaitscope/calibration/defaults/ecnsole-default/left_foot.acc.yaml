format: gaitscope-calibration/1
model: ellipsoid
device: ecnsole
unit: left_foot
sensor: acc
axes: [x, y, z]
raw_unit: counts
physical_unit: g
parameters:
  S:
  - [243.5, 0.0, 0.0]
  - [0.0, 243.5, 0.0]
  - [0.0, 0.0, 243.5]
  b: [0.0, 0.0, 0.0]
  axis_signs: [-1, -1, -1]
  norm: 1.0
created: null
source: 'ecnsole/gw02.csv (GaitScope real-data set, from aolivares/APA): the standing rests at its start
  and end'
source_sha256: 43f463d32072f20e39c76849bfb1fd275bc35d27feee5f3e5d879eb0bc728fa6
software: null
notes: 'NOMINAL. Gain: the norm of the mean raw vector over the 5 standing rests of gw02.csv (243.5 counts
  = 1 g), the same on every axis (an ADXL345-class accelerometer: datasheet 256 LSB/g typical, 230-282
  at full resolution). Bias: 0, not measurable from one pose. Calibrate with `gaitscope calibrate acc3d`
  for real values.'
quality: null
