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
  mean: 1.0492
  sd: 0.096
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: cadence
  unit: steps/min
  mean: 115.2204
  sd: 10.7421
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stance_time
  unit: s
  mean: 0.6294
  sd: 0.0665
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: swing_time
  unit: s
  mean: 0.4198
  sd: 0.0298
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stance_pct
  unit: '%'
  mean: 59.9148
  sd: 0.9601
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: swing_pct
  unit: '%'
  mean: 40.0852
  sd: 0.9601
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: step_time
  unit: s
  mean: 0.5235
  sd: 0.0476
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: double_support_pct
  unit: '%'
  mean: 19.7183
  sd: 1.8664
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: stride_length
  unit: m
  mean: 1.2757
  sd: 0.1375
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 292 strides; mean ± 2 SD of the subjects' means
- parameter: gait_speed
  unit: m/s
  mean: 1.2218
  sd: 0.1106
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 292 strides; mean ± 2 SD of the subjects' means
- parameter: trunk_roll_rms
  unit: deg
  mean: 2.5568
  sd: 0.7407
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
- parameter: trunk_pitch_rms
  unit: deg
  mean: 0.9939
  sd: 0.3444
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 2 SD of the subjects' means
curves:
- curve: shank_pitch
  unit: deg
  mean: [30.253, 28.939, 27.666, 26.609, 25.428, 23.825, 21.939, 20.255, 18.845, 17.532, 16.286, 15.14,
    14.08, 13.127, 12.307, 11.596, 10.954, 10.36, 9.807, 9.286, 8.792, 8.319, 7.864, 7.422, 6.989, 6.563,
    6.144, 5.729, 5.313, 4.89, 4.454, 4.003, 3.537, 3.056, 2.557, 2.032, 1.474, 0.876, 0.237, -0.448,
    -1.181, -1.965, -2.802, -3.698, -4.663, -5.704, -6.828, -8.041, -9.354, -10.772, -12.296, -13.929,
    -15.672, -17.532, -19.515, -21.622, -23.858, -26.227, -28.742, -31.377, -34.079, -36.755, -39.277,
    -41.533, -43.465, -44.986, -45.957, -46.292, -46.067, -45.451, -44.564, -43.404, -41.933, -40.127,
    -38.007, -35.609, -32.972, -30.127, -27.102, -23.916, -20.589, -17.132, -13.565, -9.913, -6.21, -2.484,
    1.243, 4.948, 8.609, 12.183, 15.616, 18.857, 21.867, 24.601, 27.003, 29.0, 30.483, 31.344, 31.545,
    31.139, 30.221]
  sd: [5.58, 5.371, 5.317, 5.227, 5.006, 4.793, 4.749, 4.708, 4.553, 4.38, 4.229, 4.107, 4.013, 3.919,
    3.802, 3.666, 3.528, 3.413, 3.341, 3.31, 3.308, 3.319, 3.335, 3.351, 3.369, 3.386, 3.402, 3.415, 3.425,
    3.434, 3.443, 3.453, 3.462, 3.47, 3.478, 3.482, 3.476, 3.459, 3.43, 3.393, 3.353, 3.316, 3.284, 3.255,
    3.227, 3.198, 3.165, 3.129, 3.092, 3.058, 3.032, 3.013, 2.997, 2.981, 2.963, 2.945, 2.923, 2.89, 2.839,
    2.769, 2.642, 2.441, 2.218, 2.026, 1.863, 1.713, 1.53, 1.349, 1.373, 1.644, 1.948, 2.177, 2.357, 2.526,
    2.69, 2.839, 2.959, 3.05, 3.117, 3.159, 3.174, 3.164, 3.133, 3.09, 3.046, 3.017, 3.016, 3.055, 3.137,
    3.268, 3.46, 3.727, 4.071, 4.465, 4.871, 5.264, 5.619, 5.842, 5.864, 5.718, 5.499]
  age: [65.0, null]
  source: uniss_unige
  note: n = 4 subjects, 301 strides; mean ± 1 SD of the subjects' mean curves
