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
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 20 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00261348 theta 0.00256453 z 0.00289485 x 0.00259513
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.77910583 0.09246 1.2455123 0.1026 0.65123581 0.2068 1.1836956 0.5459
1 4.25 0.6348667 0.05278 1.3137932 0.09436 0.59049958 0.03562 1.3133348 0.09381
2 4.75 0.71565458 0.04289 1.2493022 0.07577 0.68605068 0.02862 1.2422829 0.07558
3 5.25 0.79674936 0.04879 1.2291179 0.06592 0.77117534 0.03513 1.2162027 0.06476
4 5.75 0.87031014 0.04308 1.2730236 0.06023 0.8645524 0.02903 1.2726442 0.05734
5 6.25 0.95780353 0.04326 1.2336503 0.05214 0.95204961 0.02845 1.233436 0.04966
6 6.75 0.99659635 0.04167 1.2121291 0.04866 1.0101938 0.02339 1.2108751 0.04928
7 7.25 1.0769982 0.04628 1.2017078 0.04586 1.0549659 0.03478 1.1988792 0.04408
8 7.75 1.1463741 0.05593 1.2274505 0.03725 1.1103596 0.0456 1.223817 0.03493
9 8.25 1.1112905 0.05076 1.2530294 0.0402 1.1312794 0.03518 1.2507638 0.03988
10 8.75 1.0925907 0.04911 1.2512511 0.04149 1.1163336 0.03571 1.250976 0.0439
11 9.25 1.0880601 0.04725 1.2673664 0.0436 1.0762888 0.02992 1.2660447 0.04496
12 9.75 1.0982422 0.04907 1.349765 0.03895 1.0874961 0.03301 1.3494911 0.03797
13 10.25 1.0377668 0.04834 1.2849515 0.04119 1.0607703 0.03413 1.2841845 0.04153
14 10.75 1.0336081 0.05056 1.2296477 0.04101 1.0377365 0.03339 1.2287692 0.04015
15 11.25 0.98288954 0.04189 1.2837108 0.03657 0.99560282 0.03288 1.2830885 0.0351
16 11.75 0.95415109 0.03684 1.2238063 0.03476 0.93392465 0.02787 1.2225717 0.03464
17 12.25 0.84041151 0.03443 1.1872628 0.02987 0.82133941 0.02159 1.1859727 0.02765
18 12.75 0.70116675 0.02445 1.2056083 0.0266 0.69995772 0.018 1.2014756 0.02617
19 13.25 0.57730422 0.0234 1.2597686 0.02966 0.59719279 0.01916 1.2589368 0.02999
20 13.75 0.503322 0.02135 1.3272035 0.04179 0.51308807 0.01655 1.3259106 0.04122
21 14.25 0.40753189 0.02192 1.3973059 0.07337 0.40074975 0.1031 1.1417723 0.4716
