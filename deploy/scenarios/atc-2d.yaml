# The air-traffic network of atc-2d-adsb.yaml without its ADS-B station: four Mode S radars
# (2d: slant range, azimuth, and each aircraft's height from its own altitude report with the
# day's atmosphere below; each aircraft's altimeter off by its own constant, sd 30 m) and 40
# aircraft at cruise for 10 minutes. Without a reference only the radars' biases relative to
# each other are observable: adding a common rotation of every azimuth, or a common range
# offset, or a common clock offset, changes the plots little, so those directions stay near
# their prior (each radar estimates range, azimuth and time, a 2d radar's default model). The estimate's
# observability (docs/design.md §4.6) names them instead of publishing them as converged.
#
# The radars stand 92-148 km apart and scan at 4, 4.8, 8 and 10 s.
#
# Units: SI and radians except where a key says _deg.
version: 1
name: atc-2d
description: four 2d Mode S radars without ADS-B, relative biases only

atmosphere: {qnh_hpa: 1021, temperature_offset_c: 6, geoid_undulation_m: 47.5, sigma_baro_m: 30}

sites:
  - id: R1
    kind: 2d
    lat_deg: 50.03
    lon_deg: 8.57
    height_m: 160
    sigma_range_m: 30
    sigma_azimuth_deg: 0.05
    bias: {range_m: 120, azimuth_rad: 0.0020, time_s: 0.12}
    scan_period_s: 4
    time_offset_s: 0.37
    max_range_m: 250000
  - id: R2
    kind: 2d
    lat_deg: 50.95
    lon_deg: 8.95
    height_m: 520
    sigma_range_m: 30
    sigma_azimuth_deg: 0.05
    bias: {range_m: -80, azimuth_rad: -0.0015, time_s: -0.08}
    scan_period_s: 4.8
    time_offset_s: 1.91
    max_range_m: 250000
  - id: R3
    kind: 2d
    lat_deg: 49.75
    lon_deg: 9.85
    height_m: 610
    sigma_range_m: 40
    sigma_azimuth_deg: 0.06
    bias: {range_m: 200, azimuth_rad: 0.0030, time_s: 0.25}
    scan_period_s: 8
    time_offset_s: 2.6
    max_range_m: 250000
  - id: R4
    kind: 2d
    lat_deg: 50.55
    lon_deg: 10.20
    height_m: 850
    sigma_range_m: 40
    sigma_azimuth_deg: 0.06
    bias: {range_m: 60, azimuth_rad: -0.0025, time_s: 0.05}
    scan_period_s: 10
    time_offset_s: 5.3
    max_range_m: 250000

targets:
  - {id: 101, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 49.70443, lon_deg: 9.17736, height_m: 11318}, {t_s: 120, lat_deg: 49.92731, lon_deg: 9.41291, height_m: 11318}, {t_s: 240, lat_deg: 50.14972, lon_deg: 9.65065, height_m: 11318}, {t_s: 360, lat_deg: 50.37163, lon_deg: 9.89060, height_m: 11318}, {t_s: 480, lat_deg: 50.59304, lon_deg: 10.13282, height_m: 11318}, {t_s: 600, lat_deg: 50.81395, lon_deg: 10.37731, height_m: 11318}]}}
  - {id: 102, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 49.91553, lon_deg: 9.12738, height_m: 9489}, {t_s: 120, lat_deg: 49.73614, lon_deg: 8.91100, height_m: 9489}, {t_s: 240, lat_deg: 49.55635, lon_deg: 8.69622, height_m: 9489}, {t_s: 360, lat_deg: 49.37617, lon_deg: 8.48301, height_m: 9489}, {t_s: 480, lat_deg: 49.19560, lon_deg: 8.27137, height_m: 9489}, {t_s: 600, lat_deg: 49.01464, lon_deg: 8.06126, height_m: 9489}]}}
  - {id: 103, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.23378, lon_deg: 8.46970, height_m: 12232}, {t_s: 120, lat_deg: 50.46811, lon_deg: 8.46229, height_m: 12232}, {t_s: 240, lat_deg: 50.70245, lon_deg: 8.45480, height_m: 12232}, {t_s: 360, lat_deg: 50.93679, lon_deg: 8.44724, height_m: 12232}, {t_s: 480, lat_deg: 51.17112, lon_deg: 8.43960, height_m: 12232}, {t_s: 600, lat_deg: 51.40546, lon_deg: 8.43189, height_m: 12232}]}}
  - {id: 104, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.46267, lon_deg: 8.54772, height_m: 9794}, {t_s: 120, lat_deg: 50.49454, lon_deg: 8.93356, height_m: 9794}, {t_s: 240, lat_deg: 50.52513, lon_deg: 9.31991, height_m: 9794}, {t_s: 360, lat_deg: 50.55445, lon_deg: 9.70675, height_m: 9794}, {t_s: 480, lat_deg: 50.58248, lon_deg: 10.09406, height_m: 9794}, {t_s: 600, lat_deg: 50.60922, lon_deg: 10.48182, height_m: 9794}]}}
  - {id: 105, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.59897, lon_deg: 9.30019, height_m: 12537}, {t_s: 120, lat_deg: 50.78339, lon_deg: 9.06660, height_m: 12537}, {t_s: 240, lat_deg: 50.96734, lon_deg: 8.83117, height_m: 12537}, {t_s: 360, lat_deg: 51.15081, lon_deg: 8.59386, height_m: 12537}, {t_s: 480, lat_deg: 51.33380, lon_deg: 8.35467, height_m: 12537}, {t_s: 600, lat_deg: 51.51630, lon_deg: 8.11356, height_m: 12537}]}}
  - {id: 106, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.60231, lon_deg: 9.51162, height_m: 11927}, {t_s: 120, lat_deg: 50.36716, lon_deg: 9.51563, height_m: 11927}, {t_s: 240, lat_deg: 50.13201, lon_deg: 9.51961, height_m: 11927}, {t_s: 360, lat_deg: 49.89687, lon_deg: 9.52355, height_m: 11927}, {t_s: 480, lat_deg: 49.66172, lon_deg: 9.52744, height_m: 11927}, {t_s: 600, lat_deg: 49.42657, lon_deg: 9.53131, height_m: 11927}]}}
  - {id: 107, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.83068, lon_deg: 10.32285, height_m: 10403}, {t_s: 120, lat_deg: 50.82011, lon_deg: 10.68345, height_m: 10403}, {t_s: 240, lat_deg: 50.80843, lon_deg: 11.04389, height_m: 10403}, {t_s: 360, lat_deg: 50.79563, lon_deg: 11.40414, height_m: 10403}, {t_s: 480, lat_deg: 50.78173, lon_deg: 11.76418, height_m: 10403}, {t_s: 600, lat_deg: 50.76672, lon_deg: 12.12399, height_m: 10403}]}}
  - {id: 108, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.13570, lon_deg: 9.96953, height_m: 11318}, {t_s: 120, lat_deg: 49.91448, lon_deg: 10.04973, height_m: 11318}, {t_s: 240, lat_deg: 49.69320, lon_deg: 10.12921, height_m: 11318}, {t_s: 360, lat_deg: 49.47187, lon_deg: 10.20796, height_m: 11318}, {t_s: 480, lat_deg: 49.25049, lon_deg: 10.28601, height_m: 11318}, {t_s: 600, lat_deg: 49.02905, lon_deg: 10.36336, height_m: 11318}]}}
  - {id: 109, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.35403, lon_deg: 10.23847, height_m: 9184}, {t_s: 120, lat_deg: 50.10417, lon_deg: 10.37631, height_m: 9184}, {t_s: 240, lat_deg: 49.85415, lon_deg: 10.51272, height_m: 9184}, {t_s: 360, lat_deg: 49.60397, lon_deg: 10.64773, height_m: 9184}, {t_s: 480, lat_deg: 49.35363, lon_deg: 10.78135, height_m: 9184}, {t_s: 600, lat_deg: 49.10315, lon_deg: 10.91363, height_m: 9184}]}}
  - {id: 110, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.65117, lon_deg: 9.86037, height_m: 11013}, {t_s: 120, lat_deg: 50.71278, lon_deg: 9.49661, height_m: 11013}, {t_s: 240, lat_deg: 50.77325, lon_deg: 9.13191, height_m: 11013}, {t_s: 360, lat_deg: 50.83258, lon_deg: 8.76626, height_m: 11013}, {t_s: 480, lat_deg: 50.89077, lon_deg: 8.39970, height_m: 11013}, {t_s: 600, lat_deg: 50.94781, lon_deg: 8.03223, height_m: 11013}]}}
  - {id: 111, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.19972, lon_deg: 9.47930, height_m: 10708}, {t_s: 120, lat_deg: 50.35509, lon_deg: 9.76957, height_m: 10708}, {t_s: 240, lat_deg: 50.50972, lon_deg: 10.06175, height_m: 10708}, {t_s: 360, lat_deg: 50.66362, lon_deg: 10.35584, height_m: 10708}, {t_s: 480, lat_deg: 50.81678, lon_deg: 10.65186, height_m: 10708}, {t_s: 600, lat_deg: 50.96918, lon_deg: 10.94983, height_m: 10708}]}}
  - {id: 112, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.75391, lon_deg: 10.43040, height_m: 10403}, {t_s: 120, lat_deg: 50.96437, lon_deg: 10.68466, height_m: 10403}, {t_s: 240, lat_deg: 51.17428, lon_deg: 10.94124, height_m: 10403}, {t_s: 360, lat_deg: 51.38363, lon_deg: 11.20016, height_m: 10403}, {t_s: 480, lat_deg: 51.59240, lon_deg: 11.46145, height_m: 10403}, {t_s: 600, lat_deg: 51.80058, lon_deg: 11.72516, height_m: 10403}]}}
  - {id: 113, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.91346, lon_deg: 9.62162, height_m: 12232}, {t_s: 120, lat_deg: 51.06164, lon_deg: 9.32746, height_m: 12232}, {t_s: 240, lat_deg: 51.20907, lon_deg: 9.03142, height_m: 12232}, {t_s: 360, lat_deg: 51.35574, lon_deg: 8.73348, height_m: 12232}, {t_s: 480, lat_deg: 51.50166, lon_deg: 8.43363, height_m: 12232}, {t_s: 600, lat_deg: 51.64681, lon_deg: 8.13187, height_m: 12232}]}}
  - {id: 114, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.44083, lon_deg: 9.41582, height_m: 9489}, {t_s: 120, lat_deg: 50.63711, lon_deg: 9.22504, height_m: 9489}, {t_s: 240, lat_deg: 50.83307, lon_deg: 9.03267, height_m: 9489}, {t_s: 360, lat_deg: 51.02871, lon_deg: 8.83867, height_m: 9489}, {t_s: 480, lat_deg: 51.22403, lon_deg: 8.64302, height_m: 9489}, {t_s: 600, lat_deg: 51.41902, lon_deg: 8.44571, height_m: 9489}]}}
  - {id: 115, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 49.67180, lon_deg: 9.37356, height_m: 12537}, {t_s: 120, lat_deg: 49.85487, lon_deg: 9.61397, height_m: 12537}, {t_s: 240, lat_deg: 50.03744, lon_deg: 9.85621, height_m: 12537}, {t_s: 360, lat_deg: 50.21950, lon_deg: 10.10029, height_m: 12537}, {t_s: 480, lat_deg: 50.40105, lon_deg: 10.34625, height_m: 12537}, {t_s: 600, lat_deg: 50.58207, lon_deg: 10.59409, height_m: 12537}]}}
  - {id: 116, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.66839, lon_deg: 9.09650, height_m: 12232}, {t_s: 120, lat_deg: 50.59073, lon_deg: 8.72707, height_m: 12232}, {t_s: 240, lat_deg: 50.51190, lon_deg: 8.35887, height_m: 12232}, {t_s: 360, lat_deg: 50.43191, lon_deg: 7.99190, height_m: 12232}, {t_s: 480, lat_deg: 50.35078, lon_deg: 7.62617, height_m: 12232}, {t_s: 600, lat_deg: 50.26850, lon_deg: 7.26171, height_m: 12232}]}}
  - {id: 117, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 49.82491, lon_deg: 9.07739, height_m: 12232}, {t_s: 120, lat_deg: 50.05330, lon_deg: 8.89689, height_m: 12232}, {t_s: 240, lat_deg: 50.28141, lon_deg: 8.71466, height_m: 12232}, {t_s: 360, lat_deg: 50.50923, lon_deg: 8.53067, height_m: 12232}, {t_s: 480, lat_deg: 50.73676, lon_deg: 8.34491, height_m: 12232}, {t_s: 600, lat_deg: 50.96399, lon_deg: 8.15733, height_m: 12232}]}}
  - {id: 118, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.83039, lon_deg: 8.79785, height_m: 11318}, {t_s: 120, lat_deg: 50.66044, lon_deg: 9.06556, height_m: 11318}, {t_s: 240, lat_deg: 50.48988, lon_deg: 9.33135, height_m: 11318}, {t_s: 360, lat_deg: 50.31872, lon_deg: 9.59521, height_m: 11318}, {t_s: 480, lat_deg: 50.14697, lon_deg: 9.85719, height_m: 11318}, {t_s: 600, lat_deg: 49.97464, lon_deg: 10.11728, height_m: 11318}]}}
  - {id: 119, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.98080, lon_deg: 10.00886, height_m: 9489}, {t_s: 120, lat_deg: 51.20538, lon_deg: 10.19271, height_m: 9489}, {t_s: 240, lat_deg: 51.42967, lon_deg: 10.37837, height_m: 9489}, {t_s: 360, lat_deg: 51.65367, lon_deg: 10.56586, height_m: 9489}, {t_s: 480, lat_deg: 51.87736, lon_deg: 10.75521, height_m: 9489}, {t_s: 600, lat_deg: 52.10074, lon_deg: 10.94645, height_m: 9489}]}}
  - {id: 120, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.04126, lon_deg: 8.25617, height_m: 10403}, {t_s: 120, lat_deg: 49.81770, lon_deg: 8.33913, height_m: 10403}, {t_s: 240, lat_deg: 49.59408, lon_deg: 8.42132, height_m: 10403}, {t_s: 360, lat_deg: 49.37040, lon_deg: 8.50277, height_m: 10403}, {t_s: 480, lat_deg: 49.14666, lon_deg: 8.58347, height_m: 10403}, {t_s: 600, lat_deg: 48.92287, lon_deg: 8.66345, height_m: 10403}]}}
  - {id: 121, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.28710, lon_deg: 8.97447, height_m: 11927}, {t_s: 120, lat_deg: 50.33547, lon_deg: 8.60184, height_m: 11927}, {t_s: 240, lat_deg: 50.38266, lon_deg: 8.22846, height_m: 11927}, {t_s: 360, lat_deg: 50.42864, lon_deg: 7.85434, height_m: 11927}, {t_s: 480, lat_deg: 50.47343, lon_deg: 7.47951, height_m: 11927}, {t_s: 600, lat_deg: 50.51701, lon_deg: 7.10398, height_m: 11927}]}}
  - {id: 122, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.36469, lon_deg: 9.70865, height_m: 12232}, {t_s: 120, lat_deg: 50.36274, lon_deg: 10.11043, height_m: 12232}, {t_s: 240, lat_deg: 50.35940, lon_deg: 10.51216, height_m: 12232}, {t_s: 360, lat_deg: 50.35468, lon_deg: 10.91382, height_m: 12232}, {t_s: 480, lat_deg: 50.34858, lon_deg: 11.31539, height_m: 12232}, {t_s: 600, lat_deg: 50.34109, lon_deg: 11.71685, height_m: 12232}]}}
  - {id: 123, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 49.61915, lon_deg: 9.52459, height_m: 10708}, {t_s: 120, lat_deg: 49.54525, lon_deg: 9.19294, height_m: 10708}, {t_s: 240, lat_deg: 49.47041, lon_deg: 8.86230, height_m: 10708}, {t_s: 360, lat_deg: 49.39462, lon_deg: 8.53268, height_m: 10708}, {t_s: 480, lat_deg: 49.31790, lon_deg: 8.20408, height_m: 10708}, {t_s: 600, lat_deg: 49.24025, lon_deg: 7.87650, height_m: 10708}]}}
  - {id: 124, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.30477, lon_deg: 9.42941, height_m: 9489}, {t_s: 120, lat_deg: 50.53271, lon_deg: 9.32243, height_m: 9489}, {t_s: 240, lat_deg: 50.76054, lon_deg: 9.21441, height_m: 9489}, {t_s: 360, lat_deg: 50.98827, lon_deg: 9.10533, height_m: 9489}, {t_s: 480, lat_deg: 51.21590, lon_deg: 8.99518, height_m: 9489}, {t_s: 600, lat_deg: 51.44343, lon_deg: 8.88394, height_m: 9489}]}}
  - {id: 125, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.74535, lon_deg: 9.85547, height_m: 12232}, {t_s: 120, lat_deg: 50.57545, lon_deg: 9.55652, height_m: 12232}, {t_s: 240, lat_deg: 50.40480, lon_deg: 9.25973, height_m: 12232}, {t_s: 360, lat_deg: 50.23339, lon_deg: 8.96507, height_m: 12232}, {t_s: 480, lat_deg: 50.06124, lon_deg: 8.67252, height_m: 12232}, {t_s: 600, lat_deg: 49.88836, lon_deg: 8.38207, height_m: 12232}]}}
  - {id: 126, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.07044, lon_deg: 9.43127, height_m: 10403}, {t_s: 120, lat_deg: 49.87976, lon_deg: 9.17519, height_m: 10403}, {t_s: 240, lat_deg: 49.68853, lon_deg: 8.92114, height_m: 10403}, {t_s: 360, lat_deg: 49.49674, lon_deg: 8.66907, height_m: 10403}, {t_s: 480, lat_deg: 49.30441, lon_deg: 8.41898, height_m: 10403}, {t_s: 600, lat_deg: 49.11155, lon_deg: 8.17083, height_m: 10403}]}}
  - {id: 127, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.84172, lon_deg: 8.82528, height_m: 9184}, {t_s: 120, lat_deg: 50.63697, lon_deg: 9.01429, height_m: 9184}, {t_s: 240, lat_deg: 50.43192, lon_deg: 9.20165, height_m: 9184}, {t_s: 360, lat_deg: 50.22657, lon_deg: 9.38739, height_m: 9184}, {t_s: 480, lat_deg: 50.02093, lon_deg: 9.57154, height_m: 9184}, {t_s: 600, lat_deg: 49.81500, lon_deg: 9.75412, height_m: 9184}]}}
  - {id: 128, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.79764, lon_deg: 8.83952, height_m: 11622}, {t_s: 120, lat_deg: 50.86316, lon_deg: 8.49365, height_m: 11622}, {t_s: 240, lat_deg: 50.92766, lon_deg: 8.14682, height_m: 11622}, {t_s: 360, lat_deg: 50.99112, lon_deg: 7.79903, height_m: 11622}, {t_s: 480, lat_deg: 51.05355, lon_deg: 7.45029, height_m: 11622}, {t_s: 600, lat_deg: 51.11494, lon_deg: 7.10062, height_m: 11622}]}}
  - {id: 129, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.98903, lon_deg: 10.08539, height_m: 11013}, {t_s: 120, lat_deg: 50.97829, lon_deg: 10.45063, height_m: 11013}, {t_s: 240, lat_deg: 50.96640, lon_deg: 10.81568, height_m: 11013}, {t_s: 360, lat_deg: 50.95338, lon_deg: 11.18055, height_m: 11013}, {t_s: 480, lat_deg: 50.93922, lon_deg: 11.54520, height_m: 11013}, {t_s: 600, lat_deg: 50.92392, lon_deg: 11.90962, height_m: 11013}]}}
  - {id: 130, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 51.09794, lon_deg: 9.54081, height_m: 10403}, {t_s: 120, lat_deg: 51.10294, lon_deg: 9.17185, height_m: 10403}, {t_s: 240, lat_deg: 51.10678, lon_deg: 8.80283, height_m: 10403}, {t_s: 360, lat_deg: 51.10946, lon_deg: 8.43375, height_m: 10403}, {t_s: 480, lat_deg: 51.11098, lon_deg: 8.06463, height_m: 10403}, {t_s: 600, lat_deg: 51.11133, lon_deg: 7.69550, height_m: 10403}]}}
  - {id: 131, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.02527, lon_deg: 10.41639, height_m: 12232}, {t_s: 120, lat_deg: 49.76954, lon_deg: 10.42620, height_m: 12232}, {t_s: 240, lat_deg: 49.51381, lon_deg: 10.43591, height_m: 12232}, {t_s: 360, lat_deg: 49.25808, lon_deg: 10.44551, height_m: 12232}, {t_s: 480, lat_deg: 49.00235, lon_deg: 10.45502, height_m: 12232}, {t_s: 600, lat_deg: 48.74662, lon_deg: 10.46442, height_m: 12232}]}}
  - {id: 132, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.08441, lon_deg: 9.48648, height_m: 10098}, {t_s: 120, lat_deg: 50.04660, lon_deg: 9.09706, height_m: 10098}, {t_s: 240, lat_deg: 50.00748, lon_deg: 8.70825, height_m: 10098}, {t_s: 360, lat_deg: 49.96707, lon_deg: 8.32009, height_m: 10098}, {t_s: 480, lat_deg: 49.92537, lon_deg: 7.93259, height_m: 10098}, {t_s: 600, lat_deg: 49.88237, lon_deg: 7.54577, height_m: 10098}]}}
  - {id: 133, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.90371, lon_deg: 10.10610, height_m: 11927}, {t_s: 120, lat_deg: 50.78914, lon_deg: 9.74319, height_m: 11927}, {t_s: 240, lat_deg: 50.67344, lon_deg: 9.38205, height_m: 11927}, {t_s: 360, lat_deg: 50.55664, lon_deg: 9.02270, height_m: 11927}, {t_s: 480, lat_deg: 50.43873, lon_deg: 8.66514, height_m: 11927}, {t_s: 600, lat_deg: 50.31973, lon_deg: 8.30936, height_m: 11927}]}}
  - {id: 134, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.33197, lon_deg: 9.76733, height_m: 12232}, {t_s: 120, lat_deg: 50.12622, lon_deg: 9.53111, height_m: 12232}, {t_s: 240, lat_deg: 49.92000, lon_deg: 9.29691, height_m: 12232}, {t_s: 360, lat_deg: 49.71331, lon_deg: 9.06471, height_m: 12232}, {t_s: 480, lat_deg: 49.50615, lon_deg: 8.83448, height_m: 12232}, {t_s: 600, lat_deg: 49.29855, lon_deg: 8.60619, height_m: 12232}]}}
  - {id: 135, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.40432, lon_deg: 10.54050, height_m: 9794}, {t_s: 120, lat_deg: 50.47010, lon_deg: 10.88580, height_m: 9794}, {t_s: 240, lat_deg: 50.53486, lon_deg: 11.23205, height_m: 9794}, {t_s: 360, lat_deg: 50.59859, lon_deg: 11.57925, height_m: 9794}, {t_s: 480, lat_deg: 50.66129, lon_deg: 11.92738, height_m: 9794}, {t_s: 600, lat_deg: 50.72294, lon_deg: 12.27644, height_m: 9794}]}}
  - {id: 136, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.30315, lon_deg: 8.39938, height_m: 9489}, {t_s: 120, lat_deg: 50.09519, lon_deg: 8.62109, height_m: 9489}, {t_s: 240, lat_deg: 49.88681, lon_deg: 8.84088, height_m: 9489}, {t_s: 360, lat_deg: 49.67801, lon_deg: 9.05877, height_m: 9489}, {t_s: 480, lat_deg: 49.46881, lon_deg: 9.27481, height_m: 9489}, {t_s: 600, lat_deg: 49.25921, lon_deg: 9.48900, height_m: 9489}]}}
  - {id: 137, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.71897, lon_deg: 9.08101, height_m: 11013}, {t_s: 120, lat_deg: 50.48697, lon_deg: 8.98572, height_m: 11013}, {t_s: 240, lat_deg: 50.25490, lon_deg: 8.89136, height_m: 11013}, {t_s: 360, lat_deg: 50.02276, lon_deg: 8.79791, height_m: 11013}, {t_s: 480, lat_deg: 49.79053, lon_deg: 8.70536, height_m: 11013}, {t_s: 600, lat_deg: 49.55824, lon_deg: 8.61370, height_m: 11013}]}}
  - {id: 138, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.09483, lon_deg: 10.14746, height_m: 9184}, {t_s: 120, lat_deg: 50.08386, lon_deg: 9.77481, height_m: 9184}, {t_s: 240, lat_deg: 50.07169, lon_deg: 9.40234, height_m: 9184}, {t_s: 360, lat_deg: 50.05833, lon_deg: 9.03006, height_m: 9184}, {t_s: 480, lat_deg: 50.04378, lon_deg: 8.65800, height_m: 9184}, {t_s: 600, lat_deg: 50.02804, lon_deg: 8.28618, height_m: 9184}]}}
  - {id: 139, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.95515, lon_deg: 9.41546, height_m: 9184}, {t_s: 120, lat_deg: 51.16609, lon_deg: 9.65279, height_m: 9184}, {t_s: 240, lat_deg: 51.37655, lon_deg: 9.89230, height_m: 9184}, {t_s: 360, lat_deg: 51.58652, lon_deg: 10.13402, height_m: 9184}, {t_s: 480, lat_deg: 51.79598, lon_deg: 10.37798, height_m: 9184}, {t_s: 600, lat_deg: 52.00494, lon_deg: 10.62421, height_m: 9184}]}}
  - {id: 140, trajectory: {type: waypoints, points: [{t_s: 0, lat_deg: 50.39122, lon_deg: 8.33814, height_m: 12537}, {t_s: 120, lat_deg: 50.58622, lon_deg: 8.54863, height_m: 12537}, {t_s: 240, lat_deg: 50.78084, lon_deg: 8.76087, height_m: 12537}, {t_s: 360, lat_deg: 50.97507, lon_deg: 8.97488, height_m: 12537}, {t_s: 480, lat_deg: 51.16891, lon_deg: 9.19069, height_m: 12537}, {t_s: 600, lat_deg: 51.36235, lon_deg: 9.40831, height_m: 12537}]}}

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
seed: 20261221
