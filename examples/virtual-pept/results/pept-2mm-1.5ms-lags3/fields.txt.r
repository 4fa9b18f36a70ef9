# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.0015 s random (exponential gaps), position_error 0.002 0.002 0.002 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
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
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 3 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00202188 theta 0.00201901 z 0.00203675 x 0.00202102
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.62797784 0.168 1.8019011 0.2055 0.67184703 0.2305 1.7398812 0.6187
1 4.25 1.0744603 0.1138 2.3980374 0.2078 1.0014282 0.07155 2.3975833 0.2095
2 4.75 1.1413116 0.07622 2.3155789 0.2193 1.1097889 0.06374 2.3084232 0.2222
3 5.25 1.1526924 0.08988 2.0156899 0.2152 1.1942429 0.07163 2.0028209 0.2135
4 5.75 1.5589434 0.1008 2.0835267 0.2632 1.4940865 0.08037 2.083148 0.2622
5 6.25 1.5310207 0.1137 2.1634023 0.219 1.480801 0.08732 2.1631857 0.2168
6 6.75 1.6184679 0.1424 1.7582253 0.1807 1.5582495 0.09579 1.7569817 0.1804
7 7.25 1.4416187 0.1335 1.7089285 0.1165 1.3759163 0.08389 1.7061155 0.1151
8 7.75 1.5287805 0.09625 2.0420531 0.1602 1.5209569 0.0668 2.0383942 0.1581
9 8.25 1.5778753 0.1203 1.9656768 0.124 1.5633564 0.08709 1.9634323 0.1229
10 8.75 1.5829562 0.1078 1.9308402 0.1562 1.5450403 0.06947 1.9305624 0.1569
11 9.25 1.5511876 0.09726 2.1836349 0.1741 1.4845402 0.0792 2.1823306 0.1743
12 9.75 1.4453054 0.09723 2.1420099 0.1828 1.4910383 0.08917 2.141737 0.1834
13 10.25 1.4311904 0.1248 2.1304159 0.1841 1.5205353 0.09442 2.1296422 0.1843
14 10.75 1.3718544 0.07867 2.0864545 0.114 1.4717215 0.07182 2.0855672 0.1126
15 11.25 1.5162089 0.09532 2.0172706 0.1139 1.5153692 0.06443 2.0166609 0.1132
16 11.75 1.4762292 0.08154 2.1467168 0.1847 1.4431442 0.04897 2.1454789 0.1839
17 12.25 1.326632 0.0804 2.1698479 0.08688 1.3091968 0.05243 2.1685606 0.08534
18 12.75 1.3915235 0.1081 1.9065984 0.07456 1.3843154 0.06378 1.9024673 0.0749
19 13.25 1.2974765 0.08133 1.97472 0.1136 1.3155796 0.05819 1.973887 0.1133
20 13.75 0.96493868 0.07403 2.1896843 0.09992 0.97426135 0.05432 2.1883723 0.09946
21 14.25 0.90221466 0.08862 2.2356302 0.1698 0.89555033 0.1081 1.9784802 0.4853
