# steps-clean.yaml's three radars (A every 5 s, B every 10 s, C every 4 s: C anchors the
# alignment) where A also estimates its clock's offset (bias_model with time) and A's clock
# steps by 0.45 s at 150 s, its range, azimuth and elevation unchanged: a clock reset. 0.45 s
# is about 10 sd of A's time estimate then (0.043 s). A time offset moves each plot along its
# target's track (v dt), so it is told from a range or azimuth offset only by targets flying
# in many directions: twelve aircraft on straight lines, one every 30 degrees of heading.
# The change detector must blame A (in time) and no other site, and the estimate must forget
# what it learnt at the old clock (docs/changes.md).
version: 1
name: steps-time-only
description: a clock step of site A at 150 s (time only)

sites:
  - id: A
    lat_deg: 57.05
    lon_deg: 9.92
    height_m: 40
    sigma_range_m: 150
    sigma_azimuth_deg: 0.05
    sigma_elevation_deg: 0.08
    bias_model: [range, azimuth, elevation, time]
    bias: {range_m: 600, azimuth_rad: 0.004, elevation_rad: -0.006, time_s: 0.2}
    scan_period_s: 5
    time_offset_s: 0.7
    bias_steps:
      - {t_s: 150, range_m: 0, azimuth_rad: 0, elevation_rad: 0, time_s: 0.45}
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

targets:
  - {id: 201, trajectory: {type: linear, frame: C, p0_m: [48595, 8063, 10169], velocity_mps: [234.3, 22.7, 0]}}
  - {id: 202, trajectory: {type: linear, frame: C, p0_m: [21354, 51438, 5189], velocity_mps: [151.8, 125.9, 0]}}
  - {id: 203, trajectory: {type: linear, frame: C, p0_m: [-20451, 63681, 10856], velocity_mps: [75.7, 151.2, 0]}}
  - {id: 204, trajectory: {type: linear, frame: C, p0_m: [-32637, 24482, 8534], velocity_mps: [20.8, 204.9, 0]}}
  - {id: 205, trajectory: {type: linear, frame: C, p0_m: [-15321, -3527, 6817], velocity_mps: [-93.1, 213.9, 0]}}
  - {id: 206, trajectory: {type: linear, frame: C, p0_m: [-27044, -50306, 10181], velocity_mps: [-135.2, 104.9, 0]}}
  - {id: 207, trajectory: {type: linear, frame: C, p0_m: [17909, -45567, 5012], velocity_mps: [-227.2, 34.2, 0]}}
  - {id: 208, trajectory: {type: linear, frame: C, p0_m: [25723, -6454, 11386], velocity_mps: [-210.8, -91.6, 0]}}
  - {id: 209, trajectory: {type: linear, frame: C, p0_m: [12583, 28235, 8505], velocity_mps: [-71.2, -202.0, 0]}}
  - {id: 210, trajectory: {type: linear, frame: C, p0_m: [-11587, 23568, 9489], velocity_mps: [41.6, -233.6, 0]}}
  - {id: 211, trajectory: {type: linear, frame: C, p0_m: [-50666, 39356, 7348], velocity_mps: [74.3, -156.5, 0]}}
  - {id: 212, trajectory: {type: linear, frame: C, p0_m: [-22956, -1628, 6959], velocity_mps: [159.6, -133.8, 0]}}

sampling:
  period_s: 1
  steps: 450

filter:
  estimator: relinearized
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03, time_s: 2}
  pairing_tolerance_s: 0.1
  change_detection:
    enabled: true
    window_epochs: 60
    probability: 0.999999
    reinflate_sd: {range_m: 500, azimuth_rad: 0.005, elevation_rad: 0.005, time_s: 1}

runs: 500
seed: 39
