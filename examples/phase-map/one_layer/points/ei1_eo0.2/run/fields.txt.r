# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 1.05411 strength_error 0.0226671 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.32126 flux_threshold 0.143311
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.174766 error 0.00694616
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.716556 error 0.0167937
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 1.05411 error 0.0226671 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 10.0268 6.15119 edges 323 height_share 1 touches inner,outer,base
# extremes: positive psi 1.05411 error 0.0226671 r 11 z 6.25 negative psi 0.0226722 error 0.00515753 r 4.5 z 1.75
# walls: e_iw 1 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 610814 tc_elastic_share 0.00550577 graze_share 0 dissipated 394994.9703 e_set 0.91 e_energy 0.9101575533 e_collision 0.9104955191
# contacts base: collisions 141424 tc_elastic_share 0.00125863 graze_share 0 dissipated 154150.6387 e_set 0.91 e_energy 0.9100295897 e_collision 0.9101132764
# contacts inner: collisions 21958 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 4902139 tc_elastic_share 0.0913764 graze_share 0.934319 dissipated 379599.3818 e_set 0.2 e_energy 0.3029398867 e_collision 0.2731011007
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.1874068 0.02548 2.8380967 0.04062 2.1714218 0.01877 2.7914367 0.03694
2 4.75 2.163531 0.02498 2.7562601 0.03479 2.1602333 0.01724 2.7240383 0.03365
3 5.25 2.1533154 0.02035 2.7787689 0.03332 2.1556856 0.01747 2.7439973 0.0308
4 5.75 2.1280629 0.01832 2.7586623 0.04782 2.1454189 0.01602 2.7278249 0.04462
5 6.25 2.1272303 0.01783 2.6997875 0.03346 2.1323416 0.01359 2.6697171 0.03253
6 6.75 2.0864094 0.01735 2.6974408 0.02456 2.0950173 0.01843 2.6698062 0.02268
7 7.25 2.0529535 0.01929 2.7070615 0.02662 2.0512447 0.01478 2.6814519 0.02637
8 7.75 2.0366093 0.02239 2.703695 0.02589 2.0361233 0.01589 2.6768476 0.0246
9 8.25 1.9978696 0.017 2.7399577 0.02825 1.9965877 0.01459 2.7126996 0.02714
10 8.75 1.9675362 0.01902 2.655051 0.02494 1.9553902 0.01282 2.6405905 0.02422
11 9.25 1.8884138 0.0178 2.6185763 0.02427 1.8967082 0.0119 2.6093942 0.02354
12 9.75 1.8633899 0.01097 2.6138515 0.02792 1.8546447 0.008823 2.6050477 0.0274
13 10.25 1.7952803 0.01222 2.5643565 0.03215 1.7944786 0.01205 2.5605732 0.03109
14 10.75 1.7283724 0.01431 2.5079552 0.02201 1.7346419 0.0101 2.507555 0.02188
15 11.25 1.6787533 0.0116 2.4597717 0.02456 1.6696977 0.008001 2.4592958 0.02463
16 11.75 1.5749882 0.009922 2.3966806 0.01768 1.568882 0.007786 2.3953936 0.01787
17 12.25 1.4661804 0.008733 2.3147966 0.01608 1.4716441 0.007311 2.3095735 0.01649
18 12.75 1.3614173 0.01004 2.1681797 0.01404 1.3622979 0.007748 2.1569979 0.01396
19 13.25 1.2402709 0.008128 2.0131862 0.01288 1.2433277 0.007494 2.0009505 0.01296
20 13.75 0.96795809 0.005399 2.0500905 0.0102 0.96470524 0.004647 2.0401312 0.01034
21 14.25 nan nan nan nan nan nan nan nan
