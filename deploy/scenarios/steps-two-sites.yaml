# steps-clean.yaml's network (A every 5 s, B every 10 s, C every 4 s: C anchors the alignment)
# and a fourth radar D (every 6 s), with steps of two sites at once (A's range, B's azimuth) at
# 150 s, about 10 sd of the estimate then (sd at 150 s: A 16 m, 0.15 mrad; B 26 m, 0.21 mrad;
# C 16 m, 0.17 mrad; D 19 m, 0.18 mrad). The change detector must blame both sites and no
# other, and the estimate must forget what they learnt at the old bias (docs/changes.md). With
# three radars two stepping at once is nearly confounded with the other pairs
# (steps-two-of-three.yaml).
version: 1
name: steps-two-sites
description: steps of sites A (range) and B (azimuth) at 150 s, of four radars

sites:
  - id: A
    lat_deg: 57.05
    lon_deg: 9.92
    height_m: 40
    sigma_range_m: 150
    sigma_azimuth_deg: 0.05
    sigma_elevation_deg: 0.08
    bias: {range_m: 600, azimuth_rad: 0.004, elevation_rad: -0.006}
    scan_period_s: 5
    time_offset_s: 0.7
    bias_steps:
      - {t_s: 150, range_m: 180, azimuth_rad: 0, elevation_rad: 0}
  - id: B
    lat_deg: 58.45
    lon_deg: 11.35
    height_m: 120
    sigma_range_m: 200
    sigma_azimuth_deg: 0.08
    sigma_elevation_deg: 0.1
    bias: {range_m: -350, azimuth_rad: -0.007, elevation_rad: 0.005}
    scan_period_s: 10
    time_offset_s: 2.3
    bias_steps:
      - {t_s: 150, range_m: 0, azimuth_rad: 0.0022, elevation_rad: 0}
  - id: C
    lat_deg: 57.60
    lon_deg: 12.60
    height_m: 80
    sigma_range_m: 120
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.08
    bias: {range_m: 900, azimuth_rad: 0.002, elevation_rad: 0.009}
    scan_period_s: 4
    time_offset_s: 1.1
    max_range_m: 120000

  - id: D
    lat_deg: 56.85
    lon_deg: 11.40
    height_m: 60
    sigma_range_m: 160
    sigma_azimuth_deg: 0.07
    sigma_elevation_deg: 0.09
    bias: {range_m: -500, azimuth_rad: -0.003, elevation_rad: 0.004}
    scan_period_s: 6
    time_offset_s: 0.4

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
  steps: 450

filter:
  estimator: relinearized
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}
  pairing_tolerance_s: 0.1
  change_detection:
    enabled: true
    window_epochs: 60
    probability: 0.999999
    reinflate_sd: {range_m: 500, azimuth_rad: 0.005, elevation_rad: 0.005}

runs: 500
seed: 38
