# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.00122455 order_error 0.0246712 upflow_r 6.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.51874 flux_threshold 0.00513726
# inner wall: undecided band_edge_r 5.5 rows 14 down 0 up 14 confidence 0.01825 mean_down_flux -0.0173124 error 0.00968207
# outer wall: undecided band_edge_r 12.5 rows 14 down 13 up 1 confidence 0.97375 mean_down_flux 0.0256863 error 0.0109198
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.103527 error 0.020027 r 9 z 6.75 extent_r 4.5 12.5 extent_z 2.75 9.75 centre 8.72208 7.02394 edges 127 height_share 0.8571 touches inner,outer,base
# extremes: positive psi 0.103527 error 0.020027 r 9 z 6.75 negative psi -0.0316445 error 0.0124426 r 13 z 3.25
# walls: e_iw 1 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 569184 tc_elastic_share 0.000247723 graze_share 0 dissipated 484016.3929 e_set 0.91 e_energy 0.9100198868 e_collision 0.9100222951
# contacts base: collisions 131192 tc_elastic_share 9.1469e-05 graze_share 0 dissipated 167288.1498 e_set 0.91 e_energy 0.9100081688 e_collision 0.9100082322
# contacts inner: collisions 33522 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 293086 tc_elastic_share 0.00128269 graze_share 0.481299 dissipated 214158.3359 e_set 0.8 e_energy 0.8002129606 e_collision 0.8002565384
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.4139983 0.02842 3.1446711 0.0349 2.4099713 0.02307 3.1445765 0.03502
2 4.75 2.4011291 0.02683 3.1254893 0.03081 2.4199276 0.02329 3.1251467 0.03107
3 5.25 2.436942 0.03035 3.0743285 0.02972 2.4422914 0.02375 3.0740007 0.03018
4 5.75 2.3908061 0.02489 3.0723017 0.03188 2.4059991 0.01752 3.0707204 0.03133
5 6.25 2.3493029 0.02248 3.0588247 0.02696 2.3737702 0.02078 3.0581766 0.02704
6 6.75 2.3652603 0.0241 3.0570138 0.02806 2.3818288 0.02117 3.0564425 0.02753
7 7.25 2.3656291 0.02045 3.0882958 0.02995 2.3831566 0.01931 3.0877292 0.0298
8 7.75 2.3652054 0.02434 3.0785044 0.03142 2.3668425 0.01724 3.0783512 0.03133
9 8.25 2.3598676 0.01892 3.0204178 0.02678 2.3698803 0.01399 3.0200499 0.0267
10 8.75 2.3382239 0.01424 2.9867216 0.02173 2.3396772 0.01122 2.9864138 0.02186
11 9.25 2.3118511 0.01801 2.9683145 0.023 2.3169672 0.01421 2.9681611 0.02313
12 9.75 2.283561 0.01718 2.9640896 0.02417 2.2954829 0.01414 2.9639234 0.02427
13 10.25 2.2971127 0.01769 2.9568677 0.02392 2.3008291 0.01323 2.956626 0.02418
14 10.75 2.2571835 0.0135 2.9429282 0.01736 2.2606296 0.0115 2.9427297 0.01734
15 11.25 2.238297 0.01598 2.9490155 0.02094 2.235007 0.01139 2.9489656 0.02089
16 11.75 2.206548 0.01207 2.9015682 0.01894 2.2016907 0.009106 2.9014402 0.01892
17 12.25 2.1682318 0.01085 2.8753994 0.02164 2.1731206 0.008719 2.8749786 0.0218
18 12.75 2.1411423 0.01044 2.8529402 0.01712 2.1417595 0.008408 2.8525444 0.01719
19 13.25 2.1174127 0.01221 2.9229388 0.0179 2.118878 0.00923 2.9228523 0.01782
20 13.75 2.1100846 0.01224 3.0432733 0.02059 2.1018442 0.01021 3.0432219 0.02045
21 14.25 nan nan nan nan nan nan nan nan
