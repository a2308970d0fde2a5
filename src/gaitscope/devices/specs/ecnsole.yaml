# ECnsole instrumented insoles: per foot a 9-axis IMU and four pressure cells, CSV at 20 Hz.
# D (derecho) = right foot, I (izquierdo) = left foot. Time is milliseconds on a 16-bit
# counter. Pressure cells PD1..PD4 are hallux, 1st metatarsal, 5th metatarsal and heel (the
# heel cell, PD4/PI4, is the one that loads first at initial contact in the real recordings).
# No automatic magnetometer spike detection: at 20 Hz a foot's field changes within one or two
# samples during gait, and a Hampel filter flags those genuine changes.
id: ecnsole
name: ECnsole
title: ECnsole
description: Instrumented insoles with a 9-axis IMU and four pressure cells per foot.
sampling_rate_hz: 20
format:
  kind: csv
  delimiter: ","
  time: {column: Time, unit: ms, wrap: 65536}
detect:
  extensions: [.csv, .txt]
  header_columns: [Time, PD1, PD2, PD3, PD4, GDX, ADX, HDX, PI1, GIX, AIX, HIX]
  priority: 5
calibration_set: ecnsole-default
orientation_defaults:
  foot: [acc, gyro, kf, ekf]
units:
  - id: right_foot
    label: Right Foot
    side: right
    segment: foot
    body: {x: 0.42, y: 0.95, width: 0.08, height: 0.06}
    sensors:
      acc: {axes: {x: {channel: ADX}, y: {channel: ADY}, z: {channel: ADZ}}, unit: g, calibration: ellipsoid}
      gyr: {axes: {x: {channel: GDX}, y: {channel: GDY}, z: {channel: GDZ}}, unit: deg/s, calibration: gyro_bias_scale}
      mag: {axes: {x: {channel: HDX}, y: {channel: HDY}, z: {channel: HDZ}}, unit: G, calibration: ellipsoid}
      pressure:
        axes: {hallux: {channel: PD1}, met1: {channel: PD2}, met5: {channel: PD3}, heel: {channel: PD4}}
        unit: counts
        calibration: none
  - id: left_foot
    label: Left Foot
    side: left
    segment: foot
    body: {x: 0.58, y: 0.95, width: 0.08, height: 0.06}
    sensors:
      acc: {axes: {x: {channel: AIX}, y: {channel: AIY}, z: {channel: AIZ}}, unit: g, calibration: ellipsoid}
      gyr: {axes: {x: {channel: GIX}, y: {channel: GIY}, z: {channel: GIZ}}, unit: deg/s, calibration: gyro_bias_scale}
      mag: {axes: {x: {channel: HIX}, y: {channel: HIY}, z: {channel: HIZ}}, unit: G, calibration: ellipsoid}
      pressure:
        axes: {hallux: {channel: PI1}, met1: {channel: PI2}, met5: {channel: PI3}, heel: {channel: PI4}}
        unit: counts
        calibration: none
