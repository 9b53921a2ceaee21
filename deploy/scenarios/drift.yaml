# The three-site network (three-site.yaml) with moving biases: every component of every site
# drifts as a random walk (0.5 m, 5 microradians per sqrt(s); over the 120 s run about 5.5 m and
# 55 microradians, comparable to the estimate's sd), and site B's range jumps by 200 m at
# t = 30 s (maintenance). The filter knows the drift (process_noise) and watches for steps
# (change_detection); docs/design.md §4.4.
version: 1
name: drift
description: the three-site network with drifting biases and a 200 m range step of site B at 30 s

sites:
  - id: A
    lat_deg: 57.05
    lon_deg: 9.92
    height_m: 40
    sigma_range_m: 150
    sigma_azimuth_deg: 0.05
    sigma_elevation_deg: 0.08
    bias: {range_m: 600, azimuth_rad: 0.004, elevation_rad: -0.006}
    bias_drift: {range_m: 0.5, azimuth_rad: 5.0e-6, elevation_rad: 5.0e-6}   # per sqrt(s)
  - id: B
    lat_deg: 58.45
    lon_deg: 11.35
    height_m: 120
    sigma_range_m: 200
    sigma_azimuth_deg: 0.08
    sigma_elevation_deg: 0.1
    bias: {range_m: -350, azimuth_rad: -0.007, elevation_rad: 0.005}
    bias_drift: {range_m: 0.5, azimuth_rad: 5.0e-6, elevation_rad: 5.0e-6}   # per sqrt(s)
    bias_steps:
      - {t_s: 30, range_m: 200, azimuth_rad: 0, elevation_rad: 0}   # after maintenance
  - id: C
    lat_deg: 57.60
    lon_deg: 12.60
    height_m: 80
    sigma_range_m: 120
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.08
    bias: {range_m: 900, azimuth_rad: 0.002, elevation_rad: 0.009}
    bias_drift: {range_m: 0.5, azimuth_rad: 5.0e-6, elevation_rad: 5.0e-6}   # per sqrt(s)
    max_range_m: 120000

targets:
  - id: 101
    trajectory: {type: linear, frame: A, p0_m: [20000, 30000, 10500], velocity_mps: [180, 120, 0]}
  - id: 102
    trajectory: {type: linear, frame: B, p0_m: [-10000, -40000, 9000], velocity_mps: [60, -210, 5]}
  - id: 103
    trajectory: {type: linear, frame: C, p0_m: [-60000, 10000, 4000], velocity_mps: [-150, 40, 25]}
  - id: 104
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 57.40, lon_deg: 10.30, height_m: 11000}
        - {t_s: 60, lat_deg: 57.80, lon_deg: 11.20, height_m: 11000}
        - {t_s: 130, lat_deg: 58.10, lon_deg: 12.30, height_m: 9500}
  - id: 105
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 58.30, lon_deg: 12.40, height_m: 7000}
        - {t_s: 130, lat_deg: 57.30, lon_deg: 11.00, height_m: 8000}
  - id: 106
    trajectory: {type: linear, frame: A, p0_m: [90000, 5000, 12000], velocity_mps: [-240, 10, 0]}

sampling:
  period_s: 1
  steps: 120

filter:
  estimator: relinearized
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}
  pairing_tolerance_s: 0.1
  process_noise: {range_m: 0.5, azimuth_rad: 5.0e-6, elevation_rad: 5.0e-6}   # the sites' drift
  change_detection:
    enabled: true
    window_epochs: 60        # onsets sought over the last 60 epochs
    probability: 0.999999    # docs/changes.md: about 0.2 false alarms per site per day
    reinflate_sd: {range_m: 500, azimuth_rad: 0.005, elevation_rad: 0.005}

runs: 1000
seed: 7
