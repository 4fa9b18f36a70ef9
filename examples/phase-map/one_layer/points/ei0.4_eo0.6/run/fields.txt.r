# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.259066 strength_error 0.025452 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.36825 flux_threshold 0.0275414
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0699023 error 0.0081996
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.137707 error 0.0156369
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.259066 error 0.025452 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.4951 6.1807 edges 311 height_share 1 touches inner,outer,base
# extremes: positive psi 0.259066 error 0.025452 r 11 z 6.25 negative psi 0.012384 error 0.00689792 r 4.5 z 1.75
# walls: e_iw 0.4 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 572779 tc_elastic_share 0.000611056 graze_share 0 dissipated 396544.5398 e_set 0.91 e_energy 0.9100288713 e_collision 0.910054995
# contacts base: collisions 138200 tc_elastic_share 9.40666e-05 graze_share 0 dissipated 157723.7035 e_set 0.91 e_energy 0.9100067122 e_collision 0.910008466
# contacts inner: collisions 32514 tc_elastic_share 0.000215292 graze_share 0 dissipated 84444.31648 e_set 0.4 e_energy 0.4005004368 e_collision 0.4001291751
# contacts outer: collisions 759404 tc_elastic_share 0.00801654 graze_share 0.787279 dissipated 275063.828 e_set 0.6 e_energy 0.602732658 e_collision 0.6032066163
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.2550921 0.01585 2.4234275 0.03123 1.2588557 0.01361 2.4217751 0.03106
2 4.75 1.4829271 0.01573 2.379849 0.02035 1.4997175 0.01185 2.3778344 0.01984
3 5.25 1.6285724 0.01726 2.3788806 0.01945 1.6345387 0.01322 2.3776336 0.01942
4 5.75 1.7069763 0.01601 2.471649 0.02123 1.7177761 0.01302 2.4699643 0.02094
5 6.25 1.7671746 0.01523 2.5599971 0.02428 1.7839567 0.01223 2.5593336 0.02411
6 6.75 1.8209193 0.01777 2.5496835 0.01946 1.8280671 0.01443 2.5490745 0.01944
7 7.25 1.8439585 0.01357 2.5900985 0.02285 1.8523159 0.0107 2.5877204 0.02293
8 7.75 1.8657652 0.01241 2.6034407 0.02026 1.8783059 0.0126 2.6022068 0.02
9 8.25 1.8808522 0.01612 2.6264442 0.02049 1.8859137 0.01363 2.6255931 0.02055
10 8.75 1.8756014 0.01415 2.6732816 0.0266 1.8861844 0.01347 2.6723546 0.02625
11 9.25 1.8757197 0.01022 2.6368727 0.01965 1.8792127 0.01171 2.6362637 0.01943
12 9.75 1.849015 0.01005 2.6032059 0.02336 1.8568082 0.009249 2.6030679 0.0232
13 10.25 1.8160091 0.01032 2.591626 0.02222 1.8241382 0.0115 2.5914443 0.02208
14 10.75 1.7727588 0.01379 2.566836 0.02119 1.7913324 0.01075 2.5667396 0.02116
15 11.25 1.7448898 0.0106 2.5460155 0.02203 1.7546014 0.01018 2.5459579 0.02198
16 11.75 1.7133799 0.0132 2.489511 0.01893 1.7175487 0.01043 2.489073 0.01907
17 12.25 1.656061 0.01295 2.4294448 0.01632 1.6593766 0.00977 2.4276483 0.01637
18 12.75 1.6039482 0.009877 2.4038786 0.01511 1.6086882 0.007824 2.4022875 0.01543
19 13.25 1.5446507 0.01117 2.4279886 0.01741 1.5416426 0.008759 2.4270552 0.01746
20 13.75 1.4885307 0.01008 2.5674262 0.01671 1.4883714 0.009415 2.566793 0.01671
21 14.25 nan nan nan nan nan nan nan nan
