# A template for any IMU that writes a CSV: copy this file, map your columns, and pass it
# with --device my.yaml. Channels may be column names or 1-based column numbers.
# Here: one unit with time in seconds, acceleration in m/s^2, angular rate in rad/s and an
# optional magnetometer in microtesla.
id: generic-csv
name: Generic CSV IMU
title: GaitScope
description: One IMU in a CSV with columns time, acc_x..z (m/s^2), gyr_x..z (rad/s), mag_x..z (uT).
format:
  kind: csv
  delimiter: ","
  time: {column: time, unit: s}
detect:
  extensions: [.csv, .txt]
  header_columns: [time, acc_x, acc_y, acc_z, gyr_x, gyr_y, gyr_z]
  priority: 1
orientation_defaults:
  body: [madgwick, vqf]
units:
  - id: imu
    label: IMU
    side: center
    segment: body
    body: {x: 0.50, y: 0.40, width: 0.12, height: 0.12}
    sensors:
      acc: {axes: {x: {channel: acc_x}, y: {channel: acc_y}, z: {channel: acc_z}}, raw_unit: m/s^2, unit: g, calibration: none}
      gyr: {axes: {x: {channel: gyr_x}, y: {channel: gyr_y}, z: {channel: gyr_z}}, raw_unit: rad/s, unit: deg/s, calibration: none}
      mag: {axes: {x: {channel: mag_x}, y: {channel: mag_y}, z: {channel: mag_z}}, raw_unit: uT, unit: G, calibration: none, optional: true}
