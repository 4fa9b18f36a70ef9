# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.716604 strength_error 0.0227066 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.31614 flux_threshold 0.0794444
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.157925 error 0.00990684
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.397222 error 0.0148299
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.716604 error 0.0227066 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.6554 6.13176 edges 322 height_share 1 touches inner,outer,base
# extremes: positive psi 0.716604 error 0.0227066 r 11 z 6.25 negative psi 0.0190066 error 0.00745771 r 4.5 z 1.75
# walls: e_iw 0.6 e_ow 0.4 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 585995 tc_elastic_share 0.00167237 graze_share 0 dissipated 380155.7587 e_set 0.91 e_energy 0.9100578793 e_collision 0.9101505132
# contacts base: collisions 140792 tc_elastic_share 0.000134951 graze_share 0 dissipated 154412.7615 e_set 0.91 e_energy 0.9100094989 e_collision 0.9100121456
# contacts inner: collisions 26172 tc_elastic_share 0.000114626 graze_share 0 dissipated 56053.10163 e_set 0.6 e_energy 0.6000490558 e_collision 0.6000458505
# contacts outer: collisions 1714494 tc_elastic_share 0.0265275 graze_share 0.877598 dissipated 337341.9853 e_set 0.4 e_energy 0.4165891055 e_collision 0.4159164769
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.5397365 0.01608 2.4781733 0.03057 1.519768 0.01106 2.458233 0.02907
2 4.75 1.670861 0.02129 2.4836777 0.03344 1.6695712 0.0159 2.4712433 0.03204
3 5.25 1.7441368 0.0211 2.4756302 0.02849 1.7604121 0.0143 2.4620447 0.02773
4 5.75 1.8168168 0.01695 2.4942897 0.02418 1.8136319 0.01255 2.4812289 0.02261
5 6.25 1.8472381 0.01716 2.5321533 0.02817 1.8451813 0.01196 2.5187176 0.02815
6 6.75 1.8824259 0.01699 2.610372 0.02485 1.8628448 0.01412 2.5970084 0.02374
7 7.25 1.8704032 0.02032 2.5500954 0.02247 1.8676742 0.01264 2.5385791 0.02235
8 7.75 1.8700401 0.01743 2.5429188 0.02711 1.866488 0.01267 2.5344447 0.02588
9 8.25 1.8593406 0.02064 2.5436558 0.02794 1.8597674 0.01503 2.538802 0.0277
10 8.75 1.8409892 0.01477 2.5944064 0.02502 1.839793 0.01165 2.5915353 0.02493
11 9.25 1.8079261 0.01141 2.5524417 0.02172 1.8048866 0.00983 2.5502787 0.0212
12 9.75 1.7646078 0.01405 2.5452505 0.02235 1.7732863 0.01146 2.5435531 0.02237
13 10.25 1.7481589 0.01232 2.5207781 0.02536 1.753478 0.01104 2.5205521 0.02556
14 10.75 1.6820395 0.01205 2.4691447 0.01787 1.6818015 0.00911 2.4689371 0.01791
15 11.25 1.6273838 0.01146 2.4197724 0.01924 1.6169977 0.009698 2.4190953 0.01927
16 11.75 1.5456214 0.01021 2.3408528 0.01516 1.5430237 0.006727 2.33881 0.01553
17 12.25 1.46796 0.01037 2.2625662 0.01282 1.4586561 0.008447 2.2575305 0.01307
18 12.75 1.3845962 0.005863 2.1566242 0.01249 1.3766258 0.00588 2.1501928 0.01271
19 13.25 1.2628284 0.007092 2.0929303 0.01614 1.2552701 0.005443 2.085692 0.01632
20 13.75 1.1418949 0.006895 2.2030715 0.01571 1.1377885 0.00543 2.1993289 0.01584
21 14.25 nan nan nan nan nan nan nan nan
