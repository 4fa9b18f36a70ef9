# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.002 s random (exponential gaps), position_error 0.002 0.002 0.002 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
# time: 1801.998721
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 902108 blocks: 30 samples_per_block: 30070 weighting: occupancy min_weight: 100
# window (time units): start 2.002646058 block_duration 59.99986915
# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan upflow_r nan
# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls
# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan significance nan cell_significance nan
# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan
# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan
# pept: 902108 location events of 661 grains' tracer(s), 2 tracked segments (a gap over 20 median gaps ends one), median gap 0.00138522 s; samples are location events, min_weight in events
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 10 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00234577 theta 0.00230102 z 0.00251897 x 0.00232157
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.67691952 0.08603 1.488119 0.1211 0.65107625 0.1256 1.4737006 0.2742
1 4.25 0.64312128 0.04791 1.3843064 0.07662 0.61732393 0.03827 1.3789791 0.08207
2 4.75 0.82498142 0.05447 1.45644 0.07754 0.73362245 0.03247 1.4539474 0.07913
3 5.25 0.86585359 0.05731 1.4660301 0.0939 0.85911504 0.03663 1.4575216 0.09268
4 5.75 0.91309947 0.03725 1.446054 0.07723 0.94761843 0.0335 1.4455533 0.07621
5 6.25 1.0286134 0.05122 1.513739 0.07674 1.0905459 0.04657 1.5133588 0.07448
6 6.75 1.0684326 0.06293 1.5085598 0.07845 1.1510447 0.04785 1.5069433 0.07776
7 7.25 1.0936393 0.05261 1.5556022 0.06899 1.1313816 0.04658 1.5508692 0.07034
8 7.75 1.0956955 0.07576 1.5172136 0.05863 1.1299102 0.05448 1.5161641 0.05584
9 8.25 1.1991981 0.07424 1.6299029 0.08701 1.2046766 0.05253 1.6297798 0.08721
10 8.75 1.2384495 0.06429 1.4796965 0.05854 1.2582255 0.04116 1.4787824 0.05833
11 9.25 1.1838376 0.05585 1.5519923 0.06656 1.2176347 0.04351 1.5501254 0.0626
12 9.75 1.1713276 0.04206 1.5212848 0.05325 1.2279819 0.03901 1.5208784 0.05169
13 10.25 1.1612789 0.05365 1.4339806 0.05638 1.1973881 0.04055 1.4336709 0.05528
14 10.75 1.1886021 0.05034 1.466489 0.05941 1.1894054 0.03874 1.4641648 0.05792
15 11.25 1.201762 0.04991 1.4556498 0.04813 1.1185575 0.03472 1.4551344 0.046
16 11.75 1.091965 0.04346 1.4543937 0.04063 1.033721 0.02699 1.4538685 0.03977
17 12.25 1.0015017 0.0472 1.4237439 0.0622 0.97246587 0.02849 1.4229092 0.0617
18 12.75 0.86056777 0.03403 1.4471495 0.05353 0.87655062 0.02709 1.443947 0.05338
19 13.25 0.67159396 0.03077 1.5772384 0.04151 0.70103271 0.02779 1.5768383 0.04145
20 13.75 0.54314862 0.0354 1.591237 0.0579 0.57521445 0.02806 1.5903995 0.05659
21 14.25 0.46175121 0.04016 1.6303533 0.08649 0.46669658 0.1325 1.5849541 0.4354
