format: gaitscope-calibration/1
model: matrix
device: wagyromag
unit: imu
sensor: acc
axes: [x, y, z]
raw_unit: counts
physical_unit: g
# x = R^-1 K^-1 (raw - b) with K = Ka * 9.797024: the lab's Ka is in counts per m/s^2 and the
# lab divided the calibrated acceleration by its local g, 9.797024 m/s^2 (INMED 2014 scripts).
parameters_from:
  file: ${GAITSCOPE_DATA}/wagyromag_pitch/calib_wagyromag.mat
  variables: {K: Ka, R: Ra, b: ba}
  scale: {K: 9.797024}
created: '2012-07-20'
source: aolivares/inmed2014 Scripts/data/calib_wagyromag.mat
notes: >-
  The lab's accelerometer calibration (Ka, Ra, ba), in g with the lab's local gravity 9.797024 m/s^2.
  Axes are the sensor's own: the lab's INMED scripts swap the calibrated X and Z before computing pitch.
