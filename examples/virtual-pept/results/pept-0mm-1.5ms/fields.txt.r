# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.0015 s random (exponential gaps), position_error 0 0 0 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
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
# pept: position error from the MSD intercept over all bins (box units): r 0.000874553 theta 0.00080373 z 0.00107565 x 0.0008493
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 1.5879021 0.5474 2.1629113 0.5455 0.37238227 0.2962 1.9749071 0.3014
1 4.25 0.68873556 0.06461 1.8172329 0.1418 0.65513086 0.0422 1.8161386 0.1438
2 4.75 0.91606816 0.05541 1.60713 0.1372 0.87387255 0.0452 1.6006822 0.1371
3 5.25 1.0135239 0.06109 1.681212 0.115 1.0256147 0.04144 1.6716514 0.1096
4 5.75 1.2191351 0.07395 1.9528467 0.1434 1.2139356 0.05322 1.9525904 0.1409
5 6.25 1.2713911 0.06501 1.6178299 0.1084 1.191953 0.04759 1.6173748 0.1054
6 6.75 1.2791174 0.06419 1.6361493 0.1077 1.2822535 0.05765 1.6353788 0.1089
7 7.25 1.214649 0.09697 1.679145 0.0915 1.249023 0.06615 1.6762003 0.09165
8 7.75 1.3168468 0.06904 1.6733852 0.06568 1.3411541 0.05574 1.6705564 0.064
9 8.25 1.2986092 0.05019 1.6864792 0.08626 1.3123417 0.04605 1.6850362 0.08652
10 8.75 1.3425582 0.07493 1.6659541 0.1175 1.3280166 0.0648 1.6654208 0.1183
11 9.25 1.3004566 0.06113 1.9074281 0.1284 1.2930523 0.04375 1.9064338 0.1263
12 9.75 1.2987644 0.07128 1.9048987 0.1128 1.3342639 0.05456 1.9043785 0.1078
13 10.25 1.3087484 0.06454 1.6605325 0.0922 1.3288771 0.04419 1.6597796 0.09306
14 10.75 1.2185555 0.06999 1.6277724 0.07359 1.2170887 0.04998 1.6264578 0.07303
15 11.25 1.2085816 0.05546 1.8352726 0.08277 1.2571475 0.04639 1.8346778 0.08206
16 11.75 1.233578 0.05245 1.6999605 0.07609 1.2063253 0.03615 1.6988431 0.07615
17 12.25 1.1759247 0.05138 1.6992939 0.09868 1.1502501 0.03563 1.6987719 0.09669
18 12.75 1.0759718 0.07568 1.706594 0.05869 1.0600302 0.05183 1.7027107 0.05684
19 13.25 0.84901351 0.0455 1.6839466 0.06317 0.87174841 0.03125 1.6825479 0.06337
20 13.75 0.66870939 0.03431 1.9114411 0.09138 0.69923745 0.02909 1.909364 0.09125
21 14.25 nan nan nan nan nan nan nan nan
