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
  mean: [29.32, 28.001, 26.72, 25.654, 24.464, 22.856, 20.971, 19.29, 17.881, 16.564, 15.318, 14.174,
    13.115, 12.164, 11.346, 10.638, 9.998, 9.407, 8.855, 8.335, 7.843, 7.371, 6.918, 6.477, 6.045, 5.62,
    5.202, 4.788, 4.373, 3.95, 3.515, 3.065, 2.6, 2.12, 1.621, 1.096, 0.538, -0.058, -0.698, -1.383, -2.116,
    -2.899, -3.736, -4.632, -5.597, -6.638, -7.761, -8.975, -10.289, -11.707, -13.233, -14.866, -16.611,
    -18.471, -20.455, -22.563, -24.799, -27.17, -29.686, -32.324, -35.03, -37.711, -40.238, -42.497, -44.428,
    -45.947, -46.912, -47.239, -47.003, -46.378, -45.483, -44.314, -42.833, -41.017, -38.888, -36.482,
    -33.838, -30.986, -27.953, -24.761, -21.425, -17.961, -14.387, -10.729, -7.02, -3.289, 0.442, 4.152,
    7.815, 11.391, 14.826, 18.068, 21.079, 23.815, 26.219, 28.216, 29.698, 30.556, 30.754, 30.344, 29.421]
  sd: [5.615, 5.391, 5.332, 5.243, 5.016, 4.809, 4.788, 4.762, 4.601, 4.413, 4.254, 4.123, 4.016, 3.911,
    3.781, 3.634, 3.484, 3.355, 3.269, 3.225, 3.211, 3.214, 3.225, 3.238, 3.254, 3.271, 3.286, 3.298,
    3.308, 3.317, 3.328, 3.34, 3.351, 3.363, 3.373, 3.379, 3.376, 3.36, 3.332, 3.296, 3.258, 3.224, 3.197,
    3.175, 3.155, 3.136, 3.114, 3.089, 3.063, 3.041, 3.029, 3.026, 3.027, 3.031, 3.036, 3.041, 3.041,
    3.028, 2.996, 2.943, 2.831, 2.637, 2.414, 2.223, 2.072, 1.944, 1.77, 1.557, 1.479, 1.632, 1.859, 2.04,
    2.184, 2.32, 2.454, 2.576, 2.675, 2.749, 2.801, 2.83, 2.835, 2.82, 2.789, 2.75, 2.719, 2.709, 2.738,
    2.814, 2.943, 3.127, 3.375, 3.697, 4.089, 4.521, 4.96, 5.381, 5.754, 5.985, 6.003, 5.847, 5.613]
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 1 SD of the subjects' mean curves
