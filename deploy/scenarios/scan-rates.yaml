# The paper's two sites (zhang2013.yaml) as real rotating radars: A scans every 4 s, B every
# 10 s from 1.3 s, over 300 s (the tracks of zhang2013 continued). No two plots of a target are
# ever simultaneous. B, the slower, is the knot site: every A plot is compared with B's two
# plots interpolated to its time (docs/design.md §4.3).
#
# Units: SI and radians except where a key says _deg.
version: 1
name: scan-rates
description: the paper's sites scanning every 4 s (A) and every 10 s (B)

sites:
  - id: A
    lat_deg: 68.92
    lon_deg: -137.25
    height_m: 50.93          # 0.0275 nmi
    sigma_range_m: 400
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    bias: {range_m: 1842, azimuth_rad: 0.0087, elevation_rad: 0.0175}
    min_elevation_deg: -90   # as the paper: no earth shadow
    scan_period_s: 4         # a 15 rpm surveillance radar
  - id: B
    lat_deg: 70.17
    lon_deg: -124.72
    height_m: 218.9064       # 0.1182 nmi
    sigma_range_m: 400
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    bias: {range_m: 1842, azimuth_rad: 0.0087, elevation_rad: 0.0175}
    min_elevation_deg: -90   # as the paper: no earth shadow
    scan_period_s: 10        # a 6 rpm long-range radar
    time_offset_s: 1.3       # its first scan 1.3 s after the start of the minute

targets:
  - id: 1
    trajectory: {type: linear, frame: A, p0_m: [10000, -15000, 3500], velocity_mps: [0, 200, 10]}
  - id: 2
    trajectory: {type: linear, frame: A, p0_m: [3100, 6000, 3500], velocity_mps: [100, 100, 60]}
  - id: 3
    trajectory: {type: linear, frame: A, p0_m: [2000, -6000, -3500], velocity_mps: [700, 0, -10]}
  - id: 4
    trajectory: {type: linear, frame: A, p0_m: [25000, 8000, 3500], velocity_mps: [1000, 100, -10]}

sampling:
  period_s: 1
  steps: 300

filter:
  estimator: relinearized    # or paper: the method exactly as printed
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}   # P0 = diag(sd^2) per site
  pairing_tolerance_s: 0.1

runs: 1000
seed: 20130205
