# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.0015 s random (exponential gaps), position_error 0.001 0.001 0.001 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
# time: 1801.999752
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 1201732 blocks: 30 samples_per_block: 40058 weighting: occupancy min_weight: 100
# window (time units): start 2.002109544 block_duration 59.99992143
# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan upflow_r nan
# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls
# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan significance nan cell_significance nan
# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan
# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan
# pept: 1201732 location events of 661 grains' tracer(s), 2 tracked segments (a gap over 20 median gaps ends one), median gap 0.0010397 s; samples are location events, min_weight in events
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 10 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00132932 theta 0.00128155 z 0.00147139 x 0.00131248
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.88939363 0.1591 1.6448386 0.2019 0.61369315 0.2287 1.3912205 0.228
1 4.25 0.73374711 0.059 1.858446 0.1516 0.69033353 0.04028 1.8574302 0.1505
2 4.75 0.88602675 0.05053 1.6171503 0.1238 0.86015568 0.03988 1.610464 0.1242
3 5.25 1.0025094 0.06197 1.710096 0.1123 1.0278882 0.04136 1.6994578 0.1085
4 5.75 1.1729991 0.06807 1.8932612 0.13 1.1825113 0.04761 1.8929516 0.1271
5 6.25 1.2973561 0.06435 1.6595463 0.1073 1.2068341 0.04888 1.6594978 0.105
6 6.75 1.3049609 0.07597 1.6064194 0.09725 1.2978457 0.0582 1.6050271 0.09841
7 7.25 1.2129068 0.08756 1.6715637 0.09431 1.2475329 0.06252 1.6676749 0.09307
8 7.75 1.289728 0.06833 1.6921074 0.0585 1.3042371 0.05122 1.6887455 0.05672
9 8.25 1.3063766 0.05086 1.7062194 0.08452 1.3220092 0.04922 1.704716 0.08465
10 8.75 1.354835 0.07024 1.6569203 0.1017 1.3465176 0.06036 1.6563983 0.1019
11 9.25 1.2994872 0.05352 1.8703431 0.1163 1.2943781 0.04003 1.8693934 0.1146
12 9.75 1.3068507 0.07684 1.9094079 0.1059 1.3176572 0.0533 1.9090976 0.1008
13 10.25 1.278626 0.06665 1.6656392 0.08414 1.3011916 0.04517 1.6649821 0.08519
14 10.75 1.2090486 0.06707 1.6596954 0.06976 1.2290389 0.04918 1.6585427 0.06948
15 11.25 1.2014913 0.05148 1.7986613 0.07233 1.2506465 0.04171 1.7980548 0.07101
16 11.75 1.23336 0.05037 1.7435579 0.06886 1.2088907 0.03918 1.7425537 0.06924
17 12.25 1.1737616 0.0517 1.6693411 0.0846 1.1441253 0.04064 1.6686269 0.08189
18 12.75 1.08132 0.06987 1.7154188 0.04838 1.0591304 0.04763 1.7115485 0.04721
19 13.25 0.84242758 0.03562 1.6765528 0.05654 0.87367595 0.02795 1.6755211 0.05684
20 13.75 0.69611892 0.03738 1.8797295 0.08023 0.72716414 0.02892 1.8780147 0.08021
21 14.25 0.51759515 0.05014 2.0187692 0.2105 0.36295239 0.06553 1.4601786 0.6734
