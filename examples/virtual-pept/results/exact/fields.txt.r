# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 1802
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 900000 blocks: 60 samples_per_block: 15000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 30
# rolls: clockwise code 1 strength 0.0684823 strength_error 0.00246904 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.248 bulk_rows 15 bulk_z 1.25 8.25 bulk_top 8.26184 flux_threshold 0.00216549
# inner wall: free band_edge_r 5.5 rows 15 down 0 up 15 confidence 0 mean_down_flux -0.035222 error 0.00118954
# outer wall: carries band_edge_r 12.5 rows 15 down 15 up 0 confidence 1 mean_down_flux 0.0108274 error 0.00172747
# cells: 3 roll 1 eddy 2 cell 0
# cell 1: clockwise roll psi 0.0684823 error 0.00246904 r 8.5 z 6.25 extent_r 4.5 13.5 extent_z 1.25 9.75 centre 8.48067 6.16111 edges 310 height_share 1 touches inner,outer,base
# cell 2: counterclockwise eddy psi -0.0138238 error 0.00181247 r 13.5 z 2.75 extent_r 13.5 13.5 extent_z 1.75 4.75 centre 13.5 3.11965 edges 7 height_share 0.4667 touches outer,base
# cell 3: clockwise eddy psi 0.0110561 error 0.00186061 r 13 z 1.25 extent_r 13 13 extent_z 1.25 1.25 centre 13 1.25 edges 1 height_share 0.06667 touches outer,base
# extremes: positive psi 0.0684823 error 0.00246904 r 8.5 z 6.25 negative psi -0.0138238 error 0.00181247 r 13.5 z 2.75
# walls: e_iw 0.62 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.908276
# contacts grains: collisions 36275274 tc_elastic_share 0.000254719 graze_share 0 dissipated 25120861.4 e_set 0.91 e_energy 0.9100223849 e_collision 0.9100229247
# contacts base: collisions 10589064 tc_elastic_share 0.1577 graze_share 0.00223721 dissipated 9126854.574 e_set 0.91 e_energy 0.9100112527 e_collision 0.9241930215
# contacts inner: collisions 2042570 tc_elastic_share 0.000113093 graze_share 0 dissipated 4138875.429 e_set 0.62 e_energy 0.6200698227 e_collision 0.6200429753
# contacts outer: collisions 15436302 tc_elastic_share 0.00139484 graze_share 0.459712 dissipated 9973130.062 e_set 0.79 e_energy 0.7902424883 e_collision 0.7902929158
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.4581258 0.002518 2.3063953 0.003516 1.458172 0.001777 2.3046036 0.003477
2 4.75 1.5949061 0.002115 2.2582093 0.004056 1.5936754 0.001752 2.2578089 0.004038
3 5.25 1.6753371 0.002083 2.2570234 0.003142 1.6745503 0.001804 2.2568953 0.003134
4 5.75 1.7272699 0.002098 2.2934429 0.002995 1.7277119 0.001782 2.2933939 0.002989
5 6.25 1.7678661 0.00229 2.3183294 0.003357 1.7679239 0.001954 2.3182952 0.003345
6 6.75 1.7955063 0.002198 2.3414633 0.003006 1.7936229 0.001786 2.3414284 0.002999
7 7.25 1.8151221 0.001931 2.363475 0.003088 1.813973 0.001713 2.3634407 0.003078
8 7.75 1.8321244 0.00213 2.3759933 0.003071 1.8309868 0.001825 2.3759762 0.003062
9 8.25 1.8387213 0.001773 2.3848069 0.002584 1.8379853 0.001402 2.3848004 0.002583
10 8.75 1.8423687 0.001927 2.3871118 0.002727 1.839978 0.001481 2.3871028 0.00273
11 9.25 1.8397951 0.001649 2.3881986 0.002479 1.8389331 0.001257 2.3881979 0.002476
12 9.75 1.8366389 0.001554 2.3887376 0.002387 1.8350302 0.001336 2.3887347 0.002388
13 10.25 1.8254 0.001417 2.3845842 0.00247 1.824525 0.001175 2.3845543 0.00247
14 10.75 1.8143819 0.001338 2.3778935 0.002482 1.8151228 0.001213 2.3778547 0.002485
15 11.25 1.7982966 0.001412 2.3692647 0.002369 1.7994273 0.001201 2.3691888 0.002371
16 11.75 1.7774304 0.001159 2.3500923 0.002097 1.7787556 0.001093 2.3499526 0.002099
17 12.25 1.7544406 0.001216 2.3368355 0.002222 1.7555801 0.00107 2.3366707 0.002221
18 12.75 1.7328163 0.001354 2.3327697 0.002274 1.7338763 0.001304 2.3326293 0.002274
19 13.25 1.7092046 0.001395 2.3775093 0.00246 1.7101042 0.001111 2.3774873 0.00246
20 13.75 1.6884482 0.001329 2.4917058 0.002674 1.6885291 0.00114 2.4916668 0.002677
21 14.25 nan nan nan nan nan nan nan nan
