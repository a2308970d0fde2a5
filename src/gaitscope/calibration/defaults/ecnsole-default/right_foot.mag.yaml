format: gaitscope-calibration/1
model: ellipsoid
device: ecnsole
unit: right_foot
sensor: mag
axes: [x, y, z]
raw_unit: counts
physical_unit: G
parameters:
  S:
  - [271.4, 0.0, 0.0]
  - [0.0, 271.4, 0.0]
  - [0.0, 0.0, 271.4]
  b: [0.0, 0.0, 0.0]
  axis_signs: [1, 1, -1]
  norm: 0.482352
created: null
source: 'ecnsole/gw02.csv (GaitScope real-data set, from aolivares/APA): the standing rests at its start
  and end'
source_sha256: 43f463d32072f20e39c76849bfb1fd275bc35d27feee5f3e5d879eb0bc728fa6
software: null
notes: 'NOMINAL, UNCALIBRATED. The treadmill walk of gw02.csv never turns the foot (the ellipsoid fit
  refuses it), so neither hard-iron bias nor gains can be estimated: gain = median raw norm over gw02.csv
  (130.9 counts) / 0.482352 G (the lab''s Munich field; the study''s site is not recorded), bias 0. Headings
  from this calibration are not trustworthy: calibrate with `gaitscope calibrate mag`.'
quality: null
