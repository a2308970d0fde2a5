format: gaitscope-calibration-set/1
id: ecnsole-default
device: ecnsole
label: ECnsole nominal values
description: 'Nominal calibration of the ECnsole insoles'' IMUs: the datasheet values are unknown, so
  accelerometer gain and gyroscope bias are estimated from the standing rests of the real recording gw02.csv,
  the gyroscope scale is the ITG-3200 datasheet value and the magnetometer is uncalibrated (see each file''s
  notes and docs/calibration.md). Pressure cells stay in counts.'
