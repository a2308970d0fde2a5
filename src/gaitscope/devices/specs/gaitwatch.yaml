# GaitWatch: seven body-worn units logging int16 samples to a microSD card.
# Channel numbers are 1-based, as in the lab's manual. Gyro signs (-1) are the manual's:
# the counts grow for negative rotation about leg Y, arm X and trunk X.
id: gaitwatch
name: GaitWatch
title: GaitWatch Manager
description: >-
  Seven-unit gait monitor: both shanks and thighs (biaxial accelerometer X/Z, gyroscope Y),
  both arms (gyroscope X/Y) and a trunk box (3-axis accelerometer, gyroscope and a magnetometer
  whose axes are multiplexed in one channel). int16 samples at 50-400 Hz on a microSD card.
sampling_rate_hz: 200
format: {kind: gaitwatch, n_channels: 23}
detect: {extensions: [.mat, .img, .bin, .sd, .raw], priority: 10}
calibration_set: gaitwatch-lab-2014
# The lab's shank units sit mid-shank, 16 cm below the knee: about 27 cm above the ankle.
gait:
  shank_stride_length: {ankle_distance_m: 0.27}
  leg_angles: {ankle_distance_m: 0.27}
orientation_defaults:
  shank: [acc, gyro, kf]
  thigh: [acc, gyro, kf]
  arm: [int, hpf]
  trunk: [acc, gyro, mag, kf, double_kf, ekf]
units:
  - id: right_shank
    label: Right Shank
    side: right
    segment: shank
    body: {x: 0.43, y: 0.79, width: 0.07, height: 0.15}
    sensors:
      acc: {axes: {x: {channel: 3}, z: {channel: 2}}, unit: g, adc_range: [-32768, 32767], calibration: two_point}
      gyr: {axes: {y: {channel: 1, sign: -1}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: right_thigh
    label: Right Thigh
    side: right
    segment: thigh
    body: {x: 0.43, y: 0.59, width: 0.08, height: 0.15}
    sensors:
      acc: {axes: {x: {channel: 6}, z: {channel: 5}}, unit: g, adc_range: [-32768, 32767], calibration: two_point}
      gyr: {axes: {y: {channel: 4, sign: -1}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: left_shank
    label: Left Shank
    side: left
    segment: shank
    body: {x: 0.57, y: 0.79, width: 0.07, height: 0.15}
    sensors:
      acc: {axes: {x: {channel: 9}, z: {channel: 8}}, unit: g, adc_range: [-32768, 32767], calibration: two_point}
      gyr: {axes: {y: {channel: 7, sign: -1}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: left_thigh
    label: Left Thigh
    side: left
    segment: thigh
    body: {x: 0.57, y: 0.59, width: 0.08, height: 0.15}
    sensors:
      acc: {axes: {x: {channel: 12}, z: {channel: 11}}, unit: g, adc_range: [-32768, 32767], calibration: two_point}
      gyr: {axes: {y: {channel: 10, sign: -1}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: left_arm
    label: Left Arm
    side: left
    segment: arm
    body: {x: 0.70, y: 0.36, width: 0.06, height: 0.17}
    sensors:
      gyr: {axes: {x: {channel: 14, sign: -1}, y: {channel: 13}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: right_arm
    label: Right Arm
    side: right
    segment: arm
    body: {x: 0.30, y: 0.36, width: 0.06, height: 0.17}
    sensors:
      gyr: {axes: {x: {channel: 16, sign: -1}, y: {channel: 15}}, unit: deg/s, adc_range: [-32768, 32767], calibration: gyro_bias_scale}
  - id: trunk
    label: Center Trunk
    side: center
    segment: trunk
    body: {x: 0.50, y: 0.36, width: 0.14, height: 0.18}
    sensors:
      acc:
        axes: {x: {channel: 22}, y: {channel: 21}, z: {channel: 20}}
        unit: g
        adc_range: [-32768, 32767]
        calibration: ellipsoid
      gyr:
        axes: {x: {channel: 19, sign: -1}, y: {channel: 18}, z: {channel: 17}}
        unit: deg/s
        adc_range: [-32768, 32767]
        calibration: gyro_bias_scale
      mag:
        # One axis per sample, told apart by value range (values >= 32764 are dropped).
        multiplexed:
          channel: 23
          resample: cubic
          ranges:
            - {axis: x, max: -10000, offset: 20000}
            - {axis: y, min: -10000, max: 10000}
            - {axis: z, min: 10000, max: 32764, offset: -20000}
        unit: G
        calibration: ellipsoid
        detect_spikes: true
