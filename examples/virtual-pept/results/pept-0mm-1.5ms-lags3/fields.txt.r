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
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 + c tau^3 over lags 1 to 3 events, position error known, sx sy sz 0 0 0 m (removed)
# pept: position error from the MSD intercept over all bins (box units): r 0.000308815 theta 0.000275761 z 0.000373839 x 0.000292667
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 -4.1947037 nan 9.4980509 nan -3.8953359 nan 9.3957634 nan
1 4.25 1.259099 0.1325 2.1802078 0.2813 1.2778787 0.09759 2.1791093 0.2781
2 4.75 1.6026949 0.1836 1.8908256 0.3293 1.6950554 0.1085 1.8843355 0.3268
3 5.25 1.6297076 0.1562 2.0105671 0.3973 1.8068404 0.1057 2.0009794 0.3988
4 5.75 1.694261 0.1262 1.0724874 0.3789 1.8754713 0.1246 1.0722281 0.3798
5 6.25 1.7193215 0.2286 1.5606767 0.262 1.82192 0.141 1.5602207 0.2608
6 6.75 1.7458144 0.1387 2.5713229 0.3371 1.7681184 0.1063 2.5705482 0.3356
7 7.25 1.8810096 0.1632 2.7315064 0.2179 1.9010358 0.1074 2.7285805 0.2179
8 7.75 2.1441159 0.2192 2.6716688 0.3324 2.1412077 0.1152 2.6688567 0.3311
9 8.25 1.9962324 0.1843 2.6555249 0.2145 1.8312678 0.1325 2.6540681 0.2142
10 8.75 1.9158542 0.1667 2.1840352 0.229 2.0221663 0.1033 2.1835076 0.2297
11 9.25 2.017668 0.1303 2.8259208 0.2356 1.8960795 0.09429 2.8249211 0.2344
12 9.75 1.7362506 0.16 1.7278577 0.3622 1.8222471 0.09663 1.7273421 0.3635
13 10.25 1.8403605 0.1852 2.2251924 0.3802 1.7331961 0.1172 2.224444 0.3796
14 10.75 1.851857 0.1166 1.9432574 0.1918 1.811839 0.09457 1.9419372 0.1913
15 11.25 1.6836154 0.1357 1.6590313 0.2916 1.8062085 0.1107 1.6584398 0.291
16 11.75 1.795347 0.1275 2.3013286 0.2131 1.8256388 0.07853 2.300205 0.2133
17 12.25 1.8786321 0.1156 2.2761581 0.2025 1.8274989 0.07428 2.2756369 0.2032
18 12.75 1.6619443 0.1349 2.3248217 0.2044 1.7024857 0.0932 2.3209262 0.2047
19 13.25 1.6708034 0.1222 2.3961025 0.1585 1.7259787 0.0989 2.394702 0.158
20 13.75 1.3512327 0.07435 2.5434247 0.1702 1.3819218 0.05467 2.5413563 0.1697
21 14.25 nan nan nan nan nan nan nan nan
