# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.733172 strength_error 0.0175081 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.31108 flux_threshold 0.0811731
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.156732 error 0.00737752
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.405865 error 0.0155265
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.733172 error 0.0175081 r 10.5 z 5.75 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.6863 6.1513 edges 323 height_share 1 touches inner,outer,base
# extremes: positive psi 0.733172 error 0.0175081 r 10.5 z 5.75 negative psi 0.0228663 error 0.00672991 r 4.5 z 1.75
# walls: e_iw 0.8 e_ow 0.4 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 589307 tc_elastic_share 0.00161546 graze_share 0 dissipated 387949.8752 e_set 0.91 e_energy 0.9100514036 e_collision 0.9101453911
# contacts base: collisions 140053 tc_elastic_share 0.000128523 graze_share 0 dissipated 155361.862 e_set 0.91 e_energy 0.9100119485 e_collision 0.910011567
# contacts inner: collisions 25163 tc_elastic_share 7.94818e-05 graze_share 0 dissipated 31809.45666 e_set 0.8 e_energy 0.8000510145 e_collision 0.8000158964
# contacts outer: collisions 1684588 tc_elastic_share 0.0263408 graze_share 0.873393 dissipated 351677.1979 e_set 0.4 e_energy 0.4158014546 e_collision 0.415804502
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.861453 0.02012 2.7578754 0.03852 1.8311647 0.01741 2.7285196 0.03585
2 4.75 1.9105463 0.01907 2.6458003 0.03634 1.8997021 0.01588 2.6282192 0.03427
3 5.25 1.9253107 0.01907 2.6630015 0.03056 1.9348395 0.01243 2.6448951 0.02978
4 5.75 1.9342467 0.02233 2.6482532 0.0315 1.9554437 0.01841 2.6310225 0.0303
5 6.25 1.9482926 0.01657 2.6662389 0.02649 1.9591528 0.01317 2.6553336 0.02522
6 6.75 1.9499205 0.01844 2.6125112 0.02761 1.942243 0.01294 2.6004204 0.02615
7 7.25 1.9411594 0.02016 2.59425 0.02153 1.9473608 0.01336 2.5856651 0.02141
8 7.75 1.917326 0.01987 2.6448499 0.02378 1.91407 0.01459 2.6320251 0.02301
9 8.25 1.9157429 0.0171 2.6324596 0.02167 1.9248191 0.011 2.624474 0.02093
10 8.75 1.8675535 0.01847 2.5992756 0.02703 1.8694681 0.01152 2.595154 0.02689
11 9.25 1.8397865 0.017 2.5526186 0.01542 1.8455952 0.0135 2.5489735 0.01526
12 9.75 1.8056541 0.01119 2.5342555 0.02424 1.8098738 0.0113 2.5326899 0.02391
13 10.25 1.7538821 0.0144 2.5050281 0.01952 1.7447473 0.0111 2.504944 0.01933
14 10.75 1.703977 0.01197 2.478625 0.02244 1.6957393 0.01059 2.4784989 0.02262
15 11.25 1.6209465 0.01202 2.401827 0.01788 1.6260875 0.00985 2.4014152 0.01795
16 11.75 1.559085 0.009461 2.3564758 0.01415 1.5530064 0.008427 2.3540152 0.01432
17 12.25 1.4726903 0.009474 2.2786354 0.01811 1.4785168 0.008784 2.2735079 0.0183
18 12.75 1.3878693 0.009547 2.174206 0.01381 1.3926018 0.006828 2.1679626 0.01392
19 13.25 1.2699033 0.007348 2.08565 0.01389 1.2691491 0.006204 2.0772767 0.01369
20 13.75 1.1474477 0.006745 2.2065801 0.0109 1.144025 0.005129 2.203261 0.01089
21 14.25 nan nan nan nan nan nan nan nan
