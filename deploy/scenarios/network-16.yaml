# A network of 16 rotating radars of our own design on a 4 x 4 grid over central Europe, 150-250
# km apart, each scanning at its own period (4-12 s) and phase, 250 km range, and 56 aircraft at
# cruise (9.5-11.9 km, 200-260 m/s, straight great-circle-like legs), each seen only by the
# radars it is above the horizon of and in range of (4-9 of them). Generated once with a fixed
# seed (the values below are the scenario; nothing regenerates them).
version: 1
name: network-16
description: 16 radars, 56 aircraft at cruise, asynchronous scans 4-12 s, 180 s

sites:
  - id: A
    lat_deg: 49.9308
    lon_deg: 7.9863
    height_m: 175
    sigma_range_m: 60
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.12
    bias: {range_m: 211.0, azimuth_rad: -0.00262, elevation_rad: -0.00278}
    max_range_m: 250000
    scan_period_s: 8
    time_offset_s: 2.37
  - id: B
    lat_deg: 50.1575
    lon_deg: 10.9167
    height_m: 381
    sigma_range_m: 60
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.12
    bias: {range_m: -246.5, azimuth_rad: 0.00394, elevation_rad: 0.00308}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 8.01
  - id: C
    lat_deg: 49.7637
    lon_deg: 13.5698
    height_m: 437
    sigma_range_m: 90
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.1
    bias: {range_m: -241.8, azimuth_rad: 0.00288, elevation_rad: -0.00152}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 5.08
  - id: D
    lat_deg: 50.0715
    lon_deg: 16.7139
    height_m: 368
    sigma_range_m: 120
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.08
    bias: {range_m: 23.4, azimuth_rad: -0.00265, elevation_rad: -0.00345}
    max_range_m: 250000
    scan_period_s: 6
    time_offset_s: 1.83
  - id: E
    lat_deg: 51.7804
    lon_deg: 7.6960
    height_m: 315
    sigma_range_m: 60
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.1
    bias: {range_m: -486.0, azimuth_rad: 0.00340, elevation_rad: 0.00199}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 1.48
  - id: F
    lat_deg: 51.9665
    lon_deg: 10.5047
    height_m: 63
    sigma_range_m: 90
    sigma_azimuth_deg: 0.08
    sigma_elevation_deg: 0.08
    bias: {range_m: 419.5, azimuth_rad: 0.00397, elevation_rad: -0.00467}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 0.52
  - id: G
    lat_deg: 51.8751
    lon_deg: 13.6727
    height_m: 331
    sigma_range_m: 60
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.1
    bias: {range_m: -399.1, azimuth_rad: -0.00407, elevation_rad: -0.00378}
    max_range_m: 250000
    scan_period_s: 8
    time_offset_s: 0.07
  - id: H
    lat_deg: 51.8628
    lon_deg: 16.6931
    height_m: 456
    sigma_range_m: 60
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.08
    bias: {range_m: 399.7, azimuth_rad: 0.00193, elevation_rad: -0.00260}
    max_range_m: 250000
    scan_period_s: 4
    time_offset_s: 2.33
  - id: J
    lat_deg: 53.4695
    lon_deg: 7.8211
    height_m: 107
    sigma_range_m: 90
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.1
    bias: {range_m: -93.0, azimuth_rad: -0.00095, elevation_rad: 0.00384}
    max_range_m: 250000
    scan_period_s: 4
    time_offset_s: 1.87
  - id: K
    lat_deg: 53.4799
    lon_deg: 10.4914
    height_m: 159
    sigma_range_m: 120
    sigma_azimuth_deg: 0.08
    sigma_elevation_deg: 0.1
    bias: {range_m: -396.7, azimuth_rad: -0.00284, elevation_rad: -0.00084}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 1.3
  - id: L
    lat_deg: 53.4079
    lon_deg: 13.5538
    height_m: 181
    sigma_range_m: 90
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.1
    bias: {range_m: 1.4, azimuth_rad: -0.00104, elevation_rad: -0.00138}
    max_range_m: 250000
    scan_period_s: 8
    time_offset_s: 3.97
  - id: M
    lat_deg: 53.4371
    lon_deg: 16.3356
    height_m: 285
    sigma_range_m: 60
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.1
    bias: {range_m: 72.5, azimuth_rad: 0.00474, elevation_rad: 0.00348}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 9.02
  - id: N
    lat_deg: 55.5433
    lon_deg: 8.1660
    height_m: 344
    sigma_range_m: 150
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.12
    bias: {range_m: -58.0, azimuth_rad: -0.00366, elevation_rad: 0.00053}
    max_range_m: 250000
    scan_period_s: 5
    time_offset_s: 3.82
  - id: P
    lat_deg: 55.6456
    lon_deg: 10.5251
    height_m: 222
    sigma_range_m: 150
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.1
    bias: {range_m: 227.9, azimuth_rad: -0.00448, elevation_rad: -0.00165}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 2.06
  - id: Q
    lat_deg: 55.5055
    lon_deg: 13.5317
    height_m: 86
    sigma_range_m: 90
    sigma_azimuth_deg: 0.06
    sigma_elevation_deg: 0.08
    bias: {range_m: 218.4, azimuth_rad: 0.00131, elevation_rad: -0.00278}
    max_range_m: 250000
    scan_period_s: 8
    time_offset_s: 3.16
  - id: R
    lat_deg: 55.4616
    lon_deg: 16.0888
    height_m: 63
    sigma_range_m: 60
    sigma_azimuth_deg: 0.04
    sigma_elevation_deg: 0.12
    bias: {range_m: 456.3, azimuth_rad: 0.00192, elevation_rad: -0.00277}
    max_range_m: 250000
    scan_period_s: 12
    time_offset_s: 6.04

targets:
  - id: 1001
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.3582, lon_deg: 14.8202, height_m: 10700}
        - {t_s: 200, lat_deg: 54.1349, lon_deg: 14.1923, height_m: 10700}
  - id: 1002
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.7660, lon_deg: 13.0524, height_m: 10100}
        - {t_s: 200, lat_deg: 52.8899, lon_deg: 12.3981, height_m: 10100}
  - id: 1003
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.5633, lon_deg: 12.0606, height_m: 10100}
        - {t_s: 200, lat_deg: 52.8308, lon_deg: 12.5706, height_m: 10100}
  - id: 1004
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.8221, lon_deg: 8.6662, height_m: 9500}
        - {t_s: 200, lat_deg: 51.2204, lon_deg: 8.3757, height_m: 9500}
  - id: 1005
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.0457, lon_deg: 9.8753, height_m: 9500}
        - {t_s: 200, lat_deg: 50.7107, lon_deg: 9.4178, height_m: 9500}
  - id: 1006
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.7596, lon_deg: 14.1330, height_m: 9500}
        - {t_s: 200, lat_deg: 53.5239, lon_deg: 14.7230, height_m: 9500}
  - id: 1007
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.1740, lon_deg: 9.1648, height_m: 10100}
        - {t_s: 200, lat_deg: 51.4936, lon_deg: 9.4401, height_m: 10100}
  - id: 1008
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.0323, lon_deg: 13.8704, height_m: 9500}
        - {t_s: 200, lat_deg: 51.2413, lon_deg: 14.3785, height_m: 9500}
  - id: 1009
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.9138, lon_deg: 9.3524, height_m: 9500}
        - {t_s: 200, lat_deg: 54.1807, lon_deg: 8.8376, height_m: 9500}
  - id: 1010
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.2324, lon_deg: 12.9045, height_m: 11300}
        - {t_s: 200, lat_deg: 52.9855, lon_deg: 13.4458, height_m: 11300}
  - id: 1011
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.3814, lon_deg: 9.9248, height_m: 11300}
        - {t_s: 200, lat_deg: 50.7864, lon_deg: 10.2746, height_m: 11300}
  - id: 1012
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.5515, lon_deg: 8.9051, height_m: 11900}
        - {t_s: 200, lat_deg: 54.6571, lon_deg: 9.6471, height_m: 11900}
  - id: 1013
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.9396, lon_deg: 12.3227, height_m: 10100}
        - {t_s: 200, lat_deg: 51.6392, lon_deg: 12.6502, height_m: 10100}
  - id: 1014
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.3013, lon_deg: 15.6214, height_m: 9500}
        - {t_s: 200, lat_deg: 52.4836, lon_deg: 16.1400, height_m: 9500}
  - id: 1015
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.4669, lon_deg: 13.2205, height_m: 9500}
        - {t_s: 200, lat_deg: 54.4665, lon_deg: 12.4806, height_m: 9500}
  - id: 1016
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.9867, lon_deg: 15.6491, height_m: 10100}
        - {t_s: 200, lat_deg: 51.2118, lon_deg: 16.2774, height_m: 10100}
  - id: 1017
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.4966, lon_deg: 10.6780, height_m: 9500}
        - {t_s: 200, lat_deg: 53.2882, lon_deg: 10.0585, height_m: 9500}
  - id: 1018
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.5466, lon_deg: 15.1540, height_m: 10100}
        - {t_s: 200, lat_deg: 50.1318, lon_deg: 15.0777, height_m: 10100}
  - id: 1019
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.8065, lon_deg: 13.0455, height_m: 10100}
        - {t_s: 200, lat_deg: 51.4708, lon_deg: 12.7169, height_m: 10100}
  - id: 1020
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.1664, lon_deg: 15.4791, height_m: 11900}
        - {t_s: 200, lat_deg: 52.7542, lon_deg: 15.1923, height_m: 11900}
  - id: 1021
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.6952, lon_deg: 13.6029, height_m: 10700}
        - {t_s: 200, lat_deg: 51.0735, lon_deg: 13.2927, height_m: 10700}
  - id: 1022
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.5603, lon_deg: 13.3304, height_m: 10700}
        - {t_s: 200, lat_deg: 51.4117, lon_deg: 12.6317, height_m: 10700}
  - id: 1023
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.6580, lon_deg: 14.5231, height_m: 10700}
        - {t_s: 200, lat_deg: 50.9622, lon_deg: 14.1436, height_m: 10700}
  - id: 1024
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.4645, lon_deg: 15.8402, height_m: 9500}
        - {t_s: 200, lat_deg: 54.0866, lon_deg: 15.5609, height_m: 9500}
  - id: 1025
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.8517, lon_deg: 15.0759, height_m: 11300}
        - {t_s: 200, lat_deg: 50.4744, lon_deg: 15.4997, height_m: 11300}
  - id: 1026
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.6904, lon_deg: 14.2981, height_m: 9500}
        - {t_s: 200, lat_deg: 51.6404, lon_deg: 14.8752, height_m: 9500}
  - id: 1027
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.7533, lon_deg: 14.9593, height_m: 11900}
        - {t_s: 200, lat_deg: 53.8670, lon_deg: 14.3523, height_m: 11900}
  - id: 1028
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.9607, lon_deg: 15.3654, height_m: 10700}
        - {t_s: 200, lat_deg: 54.5887, lon_deg: 15.7835, height_m: 10700}
  - id: 1029
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.9511, lon_deg: 14.6631, height_m: 10100}
        - {t_s: 200, lat_deg: 54.9869, lon_deg: 13.9800, height_m: 10100}
  - id: 1030
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.0934, lon_deg: 12.8451, height_m: 10100}
        - {t_s: 200, lat_deg: 51.8411, lon_deg: 13.3139, height_m: 10100}
  - id: 1031
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.1652, lon_deg: 12.3742, height_m: 9500}
        - {t_s: 200, lat_deg: 53.7837, lon_deg: 12.2376, height_m: 9500}
  - id: 1032
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.9441, lon_deg: 14.7470, height_m: 9500}
        - {t_s: 200, lat_deg: 53.1515, lon_deg: 14.2171, height_m: 9500}
  - id: 1033
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 52.6891, lon_deg: 11.1454, height_m: 10700}
        - {t_s: 200, lat_deg: 53.0558, lon_deg: 11.1590, height_m: 10700}
  - id: 1034
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.5999, lon_deg: 14.9442, height_m: 11300}
        - {t_s: 200, lat_deg: 53.3995, lon_deg: 15.5740, height_m: 11300}
  - id: 1035
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.7557, lon_deg: 13.0063, height_m: 10100}
        - {t_s: 200, lat_deg: 54.6263, lon_deg: 13.6324, height_m: 10100}
  - id: 1036
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.1311, lon_deg: 13.9665, height_m: 9500}
        - {t_s: 200, lat_deg: 50.9093, lon_deg: 14.4337, height_m: 9500}
  - id: 1037
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.3956, lon_deg: 14.1522, height_m: 11300}
        - {t_s: 200, lat_deg: 53.7897, lon_deg: 13.8183, height_m: 11300}
  - id: 1038
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.7360, lon_deg: 10.4539, height_m: 11300}
        - {t_s: 200, lat_deg: 51.1615, lon_deg: 10.1861, height_m: 11300}
  - id: 1039
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.9170, lon_deg: 14.2870, height_m: 10700}
        - {t_s: 200, lat_deg: 52.0123, lon_deg: 13.6531, height_m: 10700}
  - id: 1040
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.4994, lon_deg: 8.6823, height_m: 11300}
        - {t_s: 200, lat_deg: 51.8932, lon_deg: 8.5960, height_m: 11300}
  - id: 1041
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 55.0962, lon_deg: 11.5104, height_m: 11900}
        - {t_s: 200, lat_deg: 54.7387, lon_deg: 11.9067, height_m: 11900}
  - id: 1042
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.9796, lon_deg: 10.2726, height_m: 10100}
        - {t_s: 200, lat_deg: 50.9890, lon_deg: 10.8734, height_m: 10100}
  - id: 1043
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.5628, lon_deg: 11.1719, height_m: 10100}
        - {t_s: 200, lat_deg: 51.9745, lon_deg: 11.1125, height_m: 10100}
  - id: 1044
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.3160, lon_deg: 10.3105, height_m: 10700}
        - {t_s: 200, lat_deg: 53.8629, lon_deg: 10.4643, height_m: 10700}
  - id: 1045
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.7539, lon_deg: 10.3043, height_m: 11300}
        - {t_s: 200, lat_deg: 53.4445, lon_deg: 10.6182, height_m: 11300}
  - id: 1046
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.5049, lon_deg: 14.5615, height_m: 11300}
        - {t_s: 200, lat_deg: 54.6247, lon_deg: 15.2680, height_m: 11300}
  - id: 1047
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.3579, lon_deg: 8.5560, height_m: 11900}
        - {t_s: 200, lat_deg: 53.6983, lon_deg: 8.0299, height_m: 11900}
  - id: 1048
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.4738, lon_deg: 8.7087, height_m: 11900}
        - {t_s: 200, lat_deg: 53.8146, lon_deg: 9.1051, height_m: 11900}
  - id: 1049
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.4275, lon_deg: 15.4113, height_m: 10700}
        - {t_s: 200, lat_deg: 51.3665, lon_deg: 16.0605, height_m: 10700}
  - id: 1050
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 53.8297, lon_deg: 10.8137, height_m: 9500}
        - {t_s: 200, lat_deg: 53.6354, lon_deg: 11.3795, height_m: 9500}
  - id: 1051
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.9546, lon_deg: 10.5819, height_m: 10700}
        - {t_s: 200, lat_deg: 54.8532, lon_deg: 9.9177, height_m: 10700}
  - id: 1052
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.8782, lon_deg: 9.0959, height_m: 10100}
        - {t_s: 200, lat_deg: 51.2838, lon_deg: 9.3121, height_m: 10100}
  - id: 1053
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.4472, lon_deg: 11.4422, height_m: 11900}
        - {t_s: 200, lat_deg: 54.6655, lon_deg: 11.9993, height_m: 11900}
  - id: 1054
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 50.5868, lon_deg: 11.0734, height_m: 10700}
        - {t_s: 200, lat_deg: 50.9827, lon_deg: 11.1336, height_m: 10700}
  - id: 1055
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 51.9216, lon_deg: 11.6748, height_m: 9500}
        - {t_s: 200, lat_deg: 51.7612, lon_deg: 12.3834, height_m: 9500}
  - id: 1056
    trajectory:
      type: waypoints
      points:
        - {t_s: 0, lat_deg: 54.5652, lon_deg: 13.0399, height_m: 9500}
        - {t_s: 200, lat_deg: 54.9027, lon_deg: 12.5826, height_m: 9500}

sampling:
  period_s: 1
  steps: 180

filter:
  estimator: relinearized
  prior:
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}

runs: 500
seed: 16
