# The paper's section 2 (deploy/scenarios/zhang2013.yaml) with corrupted plots, as real data
# has them: 1 % of all plots, half with a gross range error of +-5 km (a range glitch), half
# carrying another target's id (a Mode S code read wrong). Without a gate every estimator
# follows them; with the chi-square gate (the default) radreg stays on the bound of the clean
# plots.
#
# Section 2 of Zhang, Wang, Chen, Zhang (2013), "Real-time robust estimation of sensor bias for
# radar network under multi-target circumstance", exactly as printed.
#
# Units: SI and radians except where a key says _deg. The paper gives the site heights in
# nautical miles: 0.0275 nmi = 50.93 m and 0.1182 nmi = 218.9064 m (1 nmi = 1852 m).
#
# The four tracks are straight lines in site A's local ENU frame, p(k) = p0 + v k (k = 1..100,
# period 1 s). Track 3 is kept as printed although its height, -10 k - 3500 m, lies below A's
# horizon plane. Site B is about 490 km from A, so every target lies below B's horizon plane
# too (B measures negative elevations); the paper's model ignores the earth's shadow, and so do
# we: both sites "see" every target at every step (min_elevation_deg: -90; the default is the
# horizon plane).
version: 1
name: outliers
description: the paper's scenario with 1 % of its plots corrupted (gross range errors, wrong target ids)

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

outliers: {fraction: 0.01, range_error_m: 5000, swap_fraction: 0.5}

runs: 1000
seed: 1
