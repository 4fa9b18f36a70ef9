# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: counterclockwise code 2 strength -0.199077 strength_error 0.0107168 order 1 order_error 0 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.56325 flux_threshold 0.00966543
# inner wall: carries band_edge_r 5.5 rows 14 down 13 up 1 confidence 1 mean_down_flux 0.0483272 error 0.00510177
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0867755 error 0.00592579
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: counterclockwise roll psi -0.199077 error 0.0107168 r 10 z 6.75 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.42479 6.25796 edges 294 height_share 1 touches inner,outer,base
# extremes: positive psi -0.00063026 error 0.00435828 r 4.5 z 2.25 negative psi -0.199077 error 0.0107168 r 10 z 6.75
# walls: e_iw 0.4 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 2248555 tc_elastic_share 0.000158769 graze_share 0 dissipated 2083302.46 e_set 0.91 e_energy 0.910016605 e_collision 0.9100142892
# contacts base: collisions 513764 tc_elastic_share 0.00187635 graze_share 0 dissipated 689474.4634 e_set 0.91 e_energy 0.9100056143 e_collision 0.9101688713
# contacts inner: collisions 181390 tc_elastic_share 0.000137825 graze_share 0 dissipated 622540.3043 e_set 0.4 e_energy 0.4000846213 e_collision 0.4000826947
# contacts outer: collisions 527031 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.5407749 0.009037 2.7859545 0.01847 1.5384995 0.007572 2.7858589 0.01854
2 4.75 1.8586195 0.0114 2.7506403 0.01401 1.8524718 0.005525 2.7477573 0.01403
3 5.25 2.0266921 0.01208 2.7947204 0.01354 2.0227088 0.01003 2.792585 0.01357
4 5.75 2.1640471 0.01246 2.8955774 0.01385 2.1662812 0.01104 2.8936219 0.01409
5 6.25 2.2629811 0.01127 2.9782665 0.01464 2.2622181 0.0104 2.9769509 0.01494
6 6.75 2.3350085 0.01048 3.0583518 0.01447 2.3390053 0.008289 3.0575836 0.01461
7 7.25 2.4225129 0.009542 3.1000319 0.01476 2.4191432 0.007981 3.0995849 0.0148
8 7.75 2.4652069 0.00772 3.1261807 0.01465 2.4640187 0.007263 3.1259879 0.01458
9 8.25 2.4892999 0.009251 3.1628413 0.01424 2.4941746 0.007407 3.1627506 0.01427
10 8.75 2.5347656 0.009323 3.2051389 0.01581 2.5299464 0.006886 3.2050408 0.01584
11 9.25 2.570467 0.009042 3.2386423 0.01315 2.5713185 0.006559 3.2385988 0.0132
12 9.75 2.5979995 0.01034 3.2461038 0.01196 2.5961567 0.007039 3.2460603 0.01196
13 10.25 2.6219795 0.01022 3.2523776 0.0139 2.6235955 0.007708 3.2522778 0.01387
14 10.75 2.6342921 0.007801 3.3125335 0.01337 2.6336591 0.006404 3.3124028 0.01335
15 11.25 2.6569387 0.007326 3.320179 0.0139 2.6523527 0.007562 3.3200093 0.01391
16 11.75 2.6789305 0.007705 3.3330144 0.01235 2.6758542 0.008858 3.3326325 0.01232
17 12.25 2.7011639 0.008069 3.3477216 0.01191 2.6992714 0.008121 3.3474726 0.01183
18 12.75 2.7049003 0.01036 3.3909256 0.01274 2.713294 0.009815 3.3904901 0.01273
19 13.25 2.7252673 0.01095 3.4624402 0.01312 2.7256006 0.00974 3.4618336 0.01311
20 13.75 2.7512677 0.01261 3.5414109 0.01299 2.74832 0.01035 3.5399575 0.01283
21 14.25 nan nan nan nan nan nan nan nan
