# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 1.00462 strength_error 0.0201188 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.30135 flux_threshold 0.13277
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.17995 error 0.00576962
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.663849 error 0.0146545
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 1.00462 error 0.0201188 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.98148 6.16764 edges 322 height_share 1 touches inner,outer,base
# extremes: positive psi 1.00462 error 0.0201188 r 11 z 6.25 negative psi 0.0187462 error 0.00872432 r 4.5 z 1.75
# walls: e_iw 0.6 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 597339 tc_elastic_share 0.0055764 graze_share 0 dissipated 380823.4104 e_set 0.91 e_energy 0.9101573937 e_collision 0.9105018758
# contacts base: collisions 141428 tc_elastic_share 0.000325254 graze_share 0 dissipated 153507.9787 e_set 0.91 e_energy 0.9100231626 e_collision 0.9100292728
# contacts inner: collisions 23689 tc_elastic_share 8.44274e-05 graze_share 0 dissipated 50672.25606 e_set 0.6 e_energy 0.6000327284 e_collision 0.6000337709
# contacts outer: collisions 4949718 tc_elastic_share 0.0939109 graze_share 0.937365 dissipated 349212.7363 e_set 0.2 e_energy 0.306902141 e_collision 0.2751286981
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.542864 0.02097 2.5942521 0.03882 1.5514894 0.01538 2.558331 0.03512
2 4.75 1.679418 0.02066 2.5358517 0.02218 1.6836311 0.016 2.5158528 0.02232
3 5.25 1.7626808 0.02326 2.5774105 0.02494 1.7596411 0.01694 2.5542729 0.02344
4 5.75 1.8328862 0.02353 2.6507198 0.02419 1.8258533 0.01812 2.6238874 0.02246
5 6.25 1.8589158 0.01729 2.6149687 0.02374 1.8742859 0.01483 2.5898994 0.02252
6 6.75 1.8900527 0.01516 2.6280908 0.0321 1.8877788 0.01193 2.6023482 0.03059
7 7.25 1.9006248 0.01591 2.6387884 0.02778 1.8710121 0.008726 2.6219016 0.02645
8 7.75 1.8899663 0.01735 2.6292217 0.02706 1.8632219 0.01183 2.6111623 0.02552
9 8.25 1.8846883 0.01506 2.6012453 0.02325 1.8743115 0.00941 2.5891977 0.02239
10 8.75 1.8414579 0.0163 2.595412 0.02856 1.8344837 0.01261 2.5840568 0.02833
11 9.25 1.8316939 0.01446 2.5798893 0.02063 1.8339906 0.01136 2.5678037 0.02048
12 9.75 1.8071346 0.01329 2.573029 0.01979 1.7992633 0.01163 2.5650122 0.01973
13 10.25 1.7427457 0.01276 2.5282797 0.02483 1.7414159 0.01084 2.5259615 0.02446
14 10.75 1.6843474 0.009426 2.4969993 0.02315 1.685102 0.008619 2.496791 0.02295
15 11.25 1.6306298 0.01212 2.4572552 0.02124 1.6177954 0.007364 2.4569724 0.02135
16 11.75 1.5574938 0.0106 2.3823588 0.01752 1.5523652 0.007885 2.3795957 0.01772
17 12.25 1.4640413 0.009893 2.3207409 0.01751 1.4629485 0.009042 2.3144343 0.01812
18 12.75 1.3617441 0.01125 2.2112863 0.01375 1.3576056 0.0079 2.1999942 0.01395
19 13.25 1.2436125 0.00862 2.0207665 0.01234 1.2379482 0.00674 2.0070515 0.01218
20 13.75 0.96728381 0.005083 2.0744776 0.0104 0.96829966 0.005051 2.0672369 0.01058
21 14.25 nan nan nan nan nan nan nan nan
