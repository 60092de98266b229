# Estimator settings: every value of core::EstimatorParams with its unit (config/README.md).
# A key left out keeps its built-in default; an unknown key is an error.
mode: dual                                # dual (prior + local map, eq. (7)), lio (local map only), map (prior map only)
T_imu_lidar:                              # nominal fused-LiDAR (base) pose in the IMU frame; the agent sets it from vehicle.yaml
  translation: [-0.6, 0.2, 0.35]          # [m]
  rpy_deg: [0.0, 0.0, 0.0]                # [deg] roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)
gravity: 9.80665                          # [m/s^2]
imu_timeout: 0.025                        # [s] without IMU: the constant-velocity model takes over
cv_step: 0.01                             # [s] timer of the constant-velocity model (eq. (5))
late_imu_tolerance: 0.005                 # [s] an older IMU sample is still used
late_sweep_tolerance: 0.05                # [s] a sweep ending this much before the filter time is still used
process:                                  # continuous-time process noise densities (eq. (2))
  angular_velocity_walk: 2.0              # [rad/s^2/sqrt(Hz)]
  acceleration_walk: 8.0                  # [m/s^3/sqrt(Hz)]
  gyro_bias_walk: 2e-05                   # [rad/s^2/sqrt(Hz)]; the agent sets it from vehicle.yaml's gyro_bias_random_walk
  accel_bias_walk: 0.0004                 # [m/s^3/sqrt(Hz)]; the agent sets it from vehicle.yaml's accel_bias_random_walk
  cv_velocity_walk: 0.3                   # [m/s^2/sqrt(Hz)] CV mode only
  cv_angular_velocity_walk: 0.1           # [rad/s^2/sqrt(Hz)] CV mode only
imu:                                      # the IMU as a measurement (eqs. (8)-(12))
  gyro_noise: 0.01                        # [rad/s] std of one reading; the agent sets it from vehicle.yaml (density * sqrt(rate))
  accel_noise: 0.15                       # [m/s^2] std of one reading; likewise
  gyro_saturation: 8.7                    # [rad/s] readings at or beyond are dropped
  accel_saturation: 78.0                  # [m/s^2]
  chi2_gate: 10000.0                      # normalised innovation above it: a glitch, rejected
imu_noise:                                # the IMU's noise measured from its readings (vibration); never below imu's
  enabled: true                           # false: the datasheet figures alone
  mean_time_s: 0.2                        # [s] running mean (high-pass corner ~0.8 Hz)
  variance_time_s: 2.0                    # [s] variance average
  max_gap_s: 0.1                          # [s] a longer gap restarts the running mean
head_calibration:                         # each head's mount refined online against the prior map
  enabled: true                           # false: vehicle.yaml's nominal head mounts as they are
  period_sweeps: 5                        # a calibration step every n-th sweep
  forgetting: 0.995                       # weight of the past per step, (0, 1]
  prior_rotation: 0.005                   # [rad] 1 sigma per axis of the build tolerance
  prior_translation: 0.03                 # [m] 1 sigma per axis (when estimated)
  estimate_translation: false             # also the heads' translations (common part unobservable)
  gate: 0.3                               # [m] farther points from their prior-map plane are not used
  min_points: 50                          # per head and step; fewer: the step is skipped
  max_rotation: 0.035                     # [rad] a larger correction is refused
  max_translation: 0.15                   # [m] a larger correction is refused
update:                                   # the iterated LiDAR update (eq. (7))
  max_iterations: 4                       # re-associations per sweep
  converged_rotation: 0.0001              # [rad] step below this: converged
  converged_translation: 0.001            # [m] ... and below this
  huber_k: [4.0, 1.5]                     # [sigmas] Huber threshold: prior map, local map
preprocess:                               # the sweep before the update
  min_range: 2.0                          # [m] nearer returns are dropped
  max_range: 100.0                        # [m]
  voxel_size: 1.3                         # [m] one point per voxel of this edge
  max_points: 1600                        # soft point budget per sweep; 0: none
  max_voxel_size: 2.6                     # [m] the budget's largest voxel edge
initial:                                  # one standard deviation of the initial uncertainty
  position: 0.5                           # [m]
  yaw: 0.035                              # [rad]
  roll_pitch: 0.02                        # [rad]
  velocity: 0.3                           # [m/s]
  angular_velocity: 0.05                  # [rad/s]
  acceleration: 0.5                       # [m/s^2]
  gyro_bias: 0.005                        # [rad/s]
  accel_bias: 0.1                         # [m/s^2]
  gravity: 0.005                          # [rad] of direction
  extrinsic_rotation: 0.005               # [rad] roll and pitch
  extrinsic_yaw: 0.0001                   # [rad] held near the drawing's (unobservable)
  extrinsic_translation: 0.0001           # [m] held near the drawing's (barely observable)
initial_refine_iterations: 15             # iterations of the first prior-map refinement of the start pose
initial_search_radius: 1.6                # [m] start pose searched on the prior map within this radius
initial_search_step: 0.4                  # [m] grid of that search
recovery_gap_s: 2.0                       # [s] LiDAR gaps longer than this search again
recovery_radius_per_s: 0.4                # [m/s] search radius per s of gap
recovery_max_radius: 6.0                  # [m]
recovery_step: 0.5                        # [m] grid of the recovery search
prior_sigma: 0.04                         # [m] point-to-plane std against the prior map
local_sigma: 0.08                         # [m] ... against the local map
prior_gate: 0.8                           # [m] larger prior-map distances are not associated
local_gate: 0.5                           # [m] ... local-map distances
local_neighbours: 5                       # k of the local plane fit
local_max_neighbour_distance: 0.7         # [m] farther neighbours make no plane
local_map:                                # the live local map (voxel hash)
  voxel_size: 1.0                         # [m] edge of a hashed voxel
  max_points_per_voxel: 30                # a full voxel takes no more
  min_point_spacing: 0.2                  # [m] closer points are dropped
  max_voxels: 50000                       # capacity; the least recently seen go
  max_range: 100.0                        # [m] farther voxels go
  range_check_travel: 1.0                 # [m] the range rule runs again after this travel
  max_age_frames: 0                       # voxels unseen longer go; 0: no limit
  max_search_radius: 1.0                  # [m] nearest() reports no farther
local_plane:                              # the local-map plane of a sweep point
  min_points: 5                           # fewer neighbours give no plane
  max_point_distance: 0.1                 # [m] a neighbour this far from the plane rejects it
  min_spread: 0.01                        # [m] below it the neighbours are a line
reassociate_translation: 0.1              # [m] the iterate moved more: associate again
reassociate_rotation: 0.01                # [rad]
evidence_cell: 10.0                       # [m] grid of the map-change evidence
