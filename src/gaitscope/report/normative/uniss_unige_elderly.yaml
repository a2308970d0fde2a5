# Normative set built by GaitScope:
#   gaitscope report normative build \
#   ../shared/data/gait/uniss_unige/S001-dataMIMU.mat \
#   ../shared/data/gait/uniss_unige/S002-dataMIMU.mat \
#   ../shared/data/gait/uniss_unige/S003-dataMIMU.mat \
#   ../shared/data/gait/uniss_unige/S004-dataMIMU.mat \
#   --device benchmarks/devices/uniss-unige-opal.yaml \
#   --age 65: \
#   --name 'UNISS-UNIGE elderly walkers (n = 4; testing and validation use)' \
#   --source-key uniss_unige \
#   --source 'UNISS-UNIGE gait set, elderly subjects S001-S004: one back-and-forth walk of about 60 s each over a 12 m walkway, APDM Opal IMUs on both lower shanks (128 Hz). Trojaniello D, et al. Estimation of step-by-step spatio-temporal parameters of normal and impaired gait using shank-mounted magneto-inertial sensors: application to elderly, hemiparetic, parkinsonian and choreic gait. J NeuroEng Rehabil. 2014;11:152. Copy: github.com/bckxpsq/Gait-Temporal-Parameters-Estimation-on-Accelerometry-Data-in-Hemiplegic-Subjects @d49dc10 (MIT licence for the repository; the data owners'"'"' own terms are not stated: testing and validation use only).' \
#   --description 'Shank pitch curve and gait parameters of four elderly walkers, measured with GaitScope'"'"'s default processing and gait analysis. The dataset gives no ages (its metadata says '"'"'elderly subjects'"'"'): the stratum age >= 65 is the conventional definition of elderly, not a measured range. Four subjects give a rough band for testing and demonstration, not a clinical reference.' \
#   -o src/gaitscope/report/normative/uniss_unige_elderly.yaml \
#   --force
name: UNISS-UNIGE elderly walkers (n = 4; testing and validation use)
description: 'Shank pitch curve and gait parameters of four elderly walkers, measured with GaitScope''s
  default processing and gait analysis. The dataset gives no ages (its metadata says ''elderly subjects''):
  the stratum age >= 65 is the conventional definition of elderly, not a measured range. Four subjects
  give a rough band for testing and demonstration, not a clinical reference. Built by GaitScope from 4
  recordings (one per subject): between-subject mean ± k·SD of each subject''s mean over straight-walking
  strides.'
sources:
  uniss_unige: 'UNISS-UNIGE gait set, elderly subjects S001-S004: one back-and-forth walk of about 60
    s each over a 12 m walkway, APDM Opal IMUs on both lower shanks (128 Hz). Trojaniello D, et al. Estimation
    of step-by-step spatio-temporal parameters of normal and impaired gait using shank-mounted magneto-inertial
    sensors: application to elderly, hemiparetic, parkinsonian and choreic gait. J NeuroEng Rehabil. 2014;11:152.
    Copy: github.com/bckxpsq/Gait-Temporal-Parameters-Estimation-on-Accelerometry-Data-in-Hemiplegic-Subjects
    @d49dc10 (MIT licence for the repository; the data owners'' own terms are not stated: testing and
    validation use only).'
bands:
- parameter: stride_time
  unit: s
  mean: 1.0494
  sd: 0.0963
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: cadence
  unit: steps/min
  mean: 115.2012
  sd: 10.7695
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stance_time
  unit: s
  mean: 0.6293
  sd: 0.0664
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: swing_time
  unit: s
  mean: 0.4201
  sd: 0.0303
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stance_pct
  unit: '%'
  mean: 59.8946
  sd: 0.9423
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: swing_pct
  unit: '%'
  mean: 40.1054
  sd: 0.9423
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: step_time
  unit: s
  mean: 0.5238
  sd: 0.048
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: double_support_pct
  unit: '%'
  mean: 19.7001
  sd: 1.8497
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stride_length
  unit: m
  mean: 1.2758
  sd: 0.1376
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 292 strides; mean ± 2 SD of the subjects' means
- parameter: gait_speed
  unit: m/s
  mean: 1.2216
  sd: 0.1104
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 292 strides; mean ± 2 SD of the subjects' means
- parameter: trunk_roll_rms
  unit: deg
  mean: 2.5565
  sd: 0.741
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: trunk_pitch_rms
  unit: deg
  mean: 0.994
  sd: 0.3444
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
curves:
- curve: shank_pitch
  unit: deg
  mean: [30.279, 28.959, 27.678, 26.611, 25.42, 23.811, 21.926, 20.244, 18.834, 17.516, 16.269, 15.125,
    14.065, 13.113, 12.295, 11.586, 10.946, 10.354, 9.801, 9.281, 8.787, 8.315, 7.861, 7.419, 6.987, 6.561,
    6.143, 5.728, 5.312, 4.888, 4.452, 4.002, 3.536, 3.055, 2.555, 2.03, 1.471, 0.873, 0.233, -0.453,
    -1.187, -1.971, -2.809, -3.706, -4.672, -5.713, -6.838, -8.052, -9.367, -10.787, -12.313, -13.948,
    -15.693, -17.555, -19.539, -21.648, -23.884, -26.256, -28.773, -31.413, -34.12, -36.801, -39.329,
    -41.589, -43.521, -45.041, -46.007, -46.335, -46.1, -45.476, -44.582, -43.414, -41.934, -40.119, -37.99,
    -35.585, -32.942, -30.091, -27.059, -23.868, -20.533, -17.07, -13.497, -9.84, -6.132, -2.401, 1.329,
    5.037, 8.7, 12.275, 15.708, 18.95, 21.961, 24.695, 27.098, 29.094, 30.575, 31.433, 31.63, 31.218,
    30.294]
  sd: [5.625, 5.404, 5.337, 5.23, 4.992, 4.769, 4.725, 4.689, 4.532, 4.351, 4.199, 4.078, 3.985, 3.894,
    3.78, 3.649, 3.515, 3.403, 3.333, 3.303, 3.301, 3.313, 3.33, 3.348, 3.366, 3.384, 3.4, 3.413, 3.423,
    3.432, 3.441, 3.451, 3.459, 3.468, 3.475, 3.478, 3.472, 3.454, 3.424, 3.386, 3.344, 3.306, 3.273,
    3.243, 3.214, 3.184, 3.149, 3.111, 3.07, 3.034, 3.004, 2.982, 2.963, 2.944, 2.924, 2.903, 2.878, 2.842,
    2.788, 2.714, 2.584, 2.383, 2.161, 1.973, 1.814, 1.671, 1.501, 1.338, 1.382, 1.66, 1.964, 2.186, 2.357,
    2.516, 2.671, 2.81, 2.923, 3.009, 3.071, 3.109, 3.123, 3.113, 3.087, 3.051, 3.018, 3.003, 3.02, 3.078,
    3.182, 3.336, 3.548, 3.834, 4.194, 4.6, 5.015, 5.416, 5.773, 5.994, 6.01, 5.856, 5.625]
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 1 SD of the subjects' mean curves
