format: gaitscope-calibration/1
model: lookup
device: wagyromag
unit: imu
sensor: reference
axes: [angle]
raw_unit: counts
physical_unit: deg
# angle = y_spline[raw] (1-based, as in MATLAB), 0 where raw == 0
parameters_from:
  file: ${GAITSCOPE_DATA}/wagyromag_pitch/LookUpTableSplineMapRaw2Deg.mat
  variables: {table: y_spline}
created: '2012-07-10'
source: aolivares/inmed2014 Scripts/data/LookUpTableSplineMapRaw2Deg.mat
notes: The pitch rig's potentiometer map from raw value to degrees (644 entries).
