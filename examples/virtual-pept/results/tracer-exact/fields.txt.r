# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-edmd, scene examples/scenes/monolayer.yaml
# time: 1802
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 3600000 blocks: 30 samples_per_block: 120000 weighting: occupancy min_weight: 100
# window (time units): start 2.0005 block_duration 59.99998333
# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan upflow_r nan
# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls
# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan significance nan cell_significance nan
# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan
# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan
# pept: 3600000 location events of 661 grains' tracer(s), 1 tracked segments (a gap over 20 median gaps ends one), median gap 0.0005 s; samples are location events, min_weight in events
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 + c tau^3 over lags 1 to 3 events, position error known, sx sy sz 0 0 0 m (removed)
# pept: position error from the MSD intercept over all bins (box units): r 2.84436e-05 theta 2.41148e-05 z 3.60325e-05 x 2.63079e-05
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.4430524 0.04923 2.2404523 0.08902 1.4001148 0.04085 2.236958 0.08938
2 4.75 1.5309984 0.04167 2.3006865 0.09925 1.5235603 0.03428 2.2927608 0.0934
3 5.25 1.6488995 0.04295 2.2412436 0.08926 1.6680804 0.03411 2.2356085 0.08909
4 5.75 1.7320399 0.04174 2.2765703 0.08849 1.7527507 0.03275 2.2751425 0.08909
5 6.25 1.7686938 0.05455 2.4169605 0.07055 1.7732786 0.03707 2.4162277 0.0701
6 6.75 1.8117158 0.05096 2.376092 0.05891 1.7845655 0.04256 2.3743977 0.06084
7 7.25 1.7487844 0.03865 2.3547891 0.06182 1.7489958 0.02983 2.3497061 0.06217
8 7.75 1.8283103 0.03644 2.3734315 0.07063 1.892652 0.02926 2.3690565 0.06434
9 8.25 1.8143072 0.03815 2.369493 0.05857 1.8601655 0.02881 2.3660629 0.0588
10 8.75 1.7719021 0.04141 2.4028223 0.05942 1.8266228 0.02548 2.4025914 0.05842
11 9.25 1.7617098 0.04061 2.5055217 0.06878 1.7945452 0.03049 2.5050428 0.06783
12 9.75 1.8072931 0.0355 2.4659906 0.05998 1.8241462 0.03006 2.4651351 0.06017
13 10.25 1.7661755 0.03607 2.3647248 0.0539 1.7833498 0.02665 2.3633678 0.05242
14 10.75 1.7886926 0.04317 2.3764877 0.04817 1.7896778 0.03453 2.372393 0.05079
15 11.25 1.8120144 0.03923 2.3951248 0.04694 1.7999713 0.02931 2.3948981 0.04599
16 11.75 1.7535771 0.03023 2.2755909 0.04224 1.7167313 0.02099 2.2741508 0.0425
17 12.25 1.747779 0.03498 2.2335024 0.05179 1.7197777 0.02127 2.2333068 0.05028
18 12.75 1.7301673 0.03323 2.3748525 0.04398 1.7074894 0.01948 2.3721722 0.04416
19 13.25 1.6775686 0.02705 2.3882105 0.04602 1.6826702 0.02272 2.386656 0.04605
20 13.75 1.6008133 0.02948 2.5143655 0.04726 1.637052 0.02462 2.5142891 0.04653
21 14.25 nan nan nan nan nan nan nan nan
