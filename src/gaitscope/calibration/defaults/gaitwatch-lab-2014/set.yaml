format: gaitscope-calibration-set/1
id: gaitwatch-lab-2014
device: gaitwatch
label: GaitWatch lab tables (2014)
description: The GaitWatch lab's published calibration of its seven units (1-axis leg accelerometers,
  gyroscopes, trunk accelerometer and magnetometer). Values as in the 2014 GaitWatch Manager tables; no
  quality report (they are table values, not fits).
