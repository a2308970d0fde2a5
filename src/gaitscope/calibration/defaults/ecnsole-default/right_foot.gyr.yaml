format: gaitscope-calibration/1
model: gyro_bias_scale
device: ecnsole
unit: right_foot
sensor: gyr
axes: [x, y, z]
raw_unit: counts
physical_unit: deg/s
parameters:
  x:
    k: 14.375
    b: -33.4
  y:
    k: 14.375
    b: -26.8
  z:
    k: -14.375
    b: -82.8
created: null
source: 'ecnsole/gw02.csv (GaitScope real-data set, from aolivares/APA): the standing rests at its start
  and end'
source_sha256: 43f463d32072f20e39c76849bfb1fd275bc35d27feee5f3e5d879eb0bc728fa6
software: null
notes: 'NOMINAL. Scale: 14.375 counts per deg/s, the ITG-3200 datasheet sensitivity (the board looks like
  an ADXL345 / ITG-3200 / HMC5883L 9-DOF stick; not verified with known turns). Bias: mean raw rate over
  the 4 standing rests of gw02.csv (the sensor was worn, not on a table: a few counts of uncertainty).
  Calibrate with `gaitscope calibrate gyro`.'
quality: null
