format: gaitscope-calibration/1
model: matrix
device: wagyromag
unit: imu
sensor: mag
axes: [x, y, z]
raw_unit: counts
physical_unit: G
# x = T^-1 S^-1 (raw - b): the lab's diagonal gains S and lower-triangular non-orthogonality T.
parameters_from:
  file: ${GAITSCOPE_DATA}/wagyromag_pitch/calib_wagyromag.mat
  variables: {K: S, R: T, b: b}
created: '2012-07-20'
source: aolivares/inmed2014 Scripts/data/calib_wagyromag.mat
notes: >-
  The lab's magnetometer calibration (S, T, b). Its scale is the lab's: on the pitch-rig recordings
  the calibrated field norm is about 0.40 (1.5 % spread), in the lab's reference unit.
