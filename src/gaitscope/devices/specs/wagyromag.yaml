# Wagyromag MIMU (the GaitWatch lab's own sensor), as logged on the one-axis pitch rig:
# first line "WAGYRO;10", then ';'-separated rows with a trailing ';', 40 Hz, 10-bit values.
# Time is a 0-99 sample counter; Angle is the rig's potentiometer (the reference).
id: wagyromag
name: Wagyromag
title: Wagyromag
description: Wagyromag 9-axis MIMU with 10-bit converters; Angle is a reference potentiometer.
sampling_rate_hz: 40
format:
  kind: csv
  delimiter: ";"
  skip_rows: 1
  time: {column: Time, unit: samples, wrap: 100}
detect:
  extensions: [.csv, .txt]
  first_line: "^WAGYRO;"
  priority: 5
calibration_set: wagyromag-inmed2014
orientation_defaults:
  rig: [acc, gyro, kf, gated_kf]
units:
  - id: imu
    label: Wagyromag
    side: center
    segment: rig
    body: {x: 0.50, y: 0.36, width: 0.12, height: 0.12}
    sensors:
      acc: {axes: {x: {channel: Ax}, y: {channel: Ay}, z: {channel: Az}}, unit: g, adc_range: [0, 1023], calibration: matrix}
      gyr: {axes: {x: {channel: Gx}, y: {channel: Gy}, z: {channel: Gz}}, unit: deg/s, adc_range: [0, 1023], calibration: matrix}
      mag: {axes: {x: {channel: Hx}, y: {channel: Hy}, z: {channel: Hz}}, unit: G, calibration: matrix}
      reference: {axes: {angle: {channel: Angle}}, unit: deg, adc_range: [0, 1023], calibration: lookup}
      aux: {axes: {temperature: {channel: Temp}, battery: {channel: AnBat}}, unit: counts, calibration: none}
