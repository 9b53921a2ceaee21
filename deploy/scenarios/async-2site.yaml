# The paper's scenario (zhang2013.yaml) with asynchronous radars: site B measures every target
# 0.4 s after site A, both scanning once a second. Paired as if simultaneous (alignment off,
# tolerance 0.45 s) the plots are 80-400 m apart along track (the targets fly at 200-1000 m/s)
# and the estimate is biased; aligned, each B plot is compared with A's two plots interpolated
# to its time (docs/design.md §4.3).
#
# Units: SI and radians except where a key says _deg.
version: 1
name: async-2site
description: zhang2013 with site B scanning 0.4 s after site A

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
  - id: B
    lat_deg: 70.17
    lon_deg: -124.72
    height_m: 218.9064       # 0.1182 nmi
    sigma_range_m: 400
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    bias: {range_m: 1842, azimuth_rad: 0.0087, elevation_rad: 0.0175}
    min_elevation_deg: -90   # as the paper: no earth shadow
    time_offset_s: 0.4       # B scans 0.4 s after A, both every second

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
  steps: 100

filter:
  estimator: relinearized    # or paper: the method exactly as printed
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}   # P0 = diag(sd^2) per site
  pairing_tolerance_s: 0.1

runs: 1000
seed: 20130205
