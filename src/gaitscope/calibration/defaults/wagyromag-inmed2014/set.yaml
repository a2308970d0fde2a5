format: gaitscope-calibration-set/1
id: wagyromag-inmed2014
device: wagyromag
label: Wagyromag (INMED 2014)
description: >-
  The lab's calibration of its Wagyromag MIMU, as used for the INMED 2014 pitch-rig paper. The
  parameters are not copied: they are read at run time from the lab's files in the GaitScope data
  folder, $GAITSCOPE_DATA/wagyromag_pitch/calib_wagyromag.mat (accelerometer Ka, Ra, ba;
  gyroscope Kg, Rg, bg; magnetometer S, T, b) and LookUpTableSplineMapRaw2Deg.mat (the rig
  potentiometer's y_spline).
