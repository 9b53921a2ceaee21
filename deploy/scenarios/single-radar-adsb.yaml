# One radar registered against ADS-B alone (docs/design.md §4.6): no second radar, so every
# bias is absolute. A 15 rpm Mode S radar (a plot of each aircraft every 4 s), 2d: it measures
# slant range and azimuth, and takes each aircraft's height from the aircraft's own altitude
# report (flight level, 25 ft steps) in the day's atmosphere below; each aircraft's altimeter
# is off by its own constant (sd 30 m), a nuisance the engine estimates per target. An ADS-B
# ground station 38 km away receives a report of each equipped aircraft every second (NACp 8:
# EPU < 0.05 NM, 37.8 m per horizontal axis, and the geometric height). Twelve aircraft at
# FL300-380, 40-180 km out, over 10 minutes; 70 % of them carry ADS-B. The station is the knot
# site: each radar plot is compared with the two reports around it, interpolated
# (docs/design.md §4.3). The radar's clock is 0.2 s off: a 2d radar's default bias model is
# [range, azimuth, time]. Tracks are straight lines in the radar's ENU frame.
#
# Units: SI and radians except where a key says _deg.
version: 1
name: single-radar-adsb
description: one 2d Mode S radar registered against one ADS-B station

sites:
  - id: R
    kind: 2d
    lat_deg: 50.03
    lon_deg: 8.57
    height_m: 160
    sigma_range_m: 40
    sigma_azimuth_deg: 0.04
    bias: {range_m: 150, azimuth_rad: 0.0025, time_s: 0.2}
    scan_period_s: 4
    time_offset_s: 0.37
    max_range_m: 250000
  - id: ADSB
    kind: adsb
    lat_deg: 50.25
    lon_deg: 8.97
    height_m: 420
    sigma_vertical_m: 15     # geometric height (I021/140)
    nacp: 8
    equipped_fraction: 0.7
    scan_period_s: 1
    max_range_m: 400000

atmosphere: {qnh_hpa: 1021, temperature_offset_c: 6, geoid_undulation_m: 47.5, sigma_baro_m: 30}

targets:
  - {id: 101, trajectory: {type: linear, frame: R, p0_m: [-93952, 78718, 11582], velocity_mps: [-57.6, -218.1, 0]}}
  - {id: 102, trajectory: {type: linear, frame: R, p0_m: [-89449, 102464, 9753], velocity_mps: [181.9, 121.3, 0]}}
  - {id: 103, trajectory: {type: linear, frame: R, p0_m: [-13014, 109103, 9144], velocity_mps: [-15.1, -215.9, 0]}}
  - {id: 104, trajectory: {type: linear, frame: R, p0_m: [98432, -115086, 9753], velocity_mps: [-222.8, -6.7, 0]}}
  - {id: 105, trajectory: {type: linear, frame: R, p0_m: [133477, -111381, 9144], velocity_mps: [208.8, 34.3, 0]}}
  - {id: 106, trajectory: {type: linear, frame: R, p0_m: [-13985, 142317, 9144], velocity_mps: [-188.0, 140.6, 0]}}
  - {id: 107, trajectory: {type: linear, frame: R, p0_m: [71717, -139160, 11582], velocity_mps: [220.5, 81.4, 0]}}
  - {id: 108, trajectory: {type: linear, frame: R, p0_m: [87080, -40270, 9144], velocity_mps: [221.0, -31.0, 0]}}
  - {id: 109, trajectory: {type: linear, frame: R, p0_m: [-72839, 85649, 11582], velocity_mps: [176.9, -147.0, 0]}}
  - {id: 110, trajectory: {type: linear, frame: R, p0_m: [9169, 166559, 11582], velocity_mps: [-193.7, -64.2, 0]}}
  - {id: 111, trajectory: {type: linear, frame: R, p0_m: [37225, 155250, 9144], velocity_mps: [97.1, 211.6, 0]}}
  - {id: 112, trajectory: {type: linear, frame: R, p0_m: [45018, 15347, 10973], velocity_mps: [40.5, 211.0, 0]}}

sampling:
  period_s: 1
  steps: 600

filter:
  estimator: relinearized
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}
  pairing_tolerance_s: 0.1

runs: 1000
seed: 20261219
