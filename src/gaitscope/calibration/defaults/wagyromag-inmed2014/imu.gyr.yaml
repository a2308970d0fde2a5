format: gaitscope-calibration/1
model: matrix
device: wagyromag
unit: imu
sensor: gyr
axes: [x, y, z]
raw_unit: counts
physical_unit: deg/s
# x = R^-1 K^-1 (raw - b): Kg in counts per deg/s, Rg the misalignment, bg the bias (counts).
parameters_from:
  file: ${GAITSCOPE_DATA}/wagyromag_pitch/calib_wagyromag.mat
  variables: {K: Kg, R: Rg, b: bg}
created: '2012-07-20'
source: aolivares/inmed2014 Scripts/data/calib_wagyromag.mat
notes: >-
  The lab's gyroscope calibration (Kg, Rg, bg), in deg/s. The lab's INMED scripts also subtract the
  first calibrated sample (bias drift since the calibration): that is processing, not calibration.
