# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order nan order_error nan upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.45155 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 14 down 0 up 14 confidence 0.16625 mean_down_flux -0.00979074 error 0.00787551
# outer wall: undecided band_edge_r 12.5 rows 14 down 0 up 14 confidence 0.12375 mean_down_flux -0.0205449 error 0.0155454
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.0276713 error 0.00814972 r 5 z 6.25 negative psi -0.0528954 error 0.0212424 r 9 z 3.75
# walls: e_iw 0.4 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 572760 tc_elastic_share 0.000207766 graze_share 0 dissipated 440942.3673 e_set 0.91 e_energy 0.9100183816 e_collision 0.9100186989
# contacts base: collisions 134796 tc_elastic_share 7.41862e-05 graze_share 0 dissipated 162390.966 e_set 0.91 e_energy 0.9100111343 e_collision 0.9100066768
# contacts inner: collisions 37647 tc_elastic_share 0.000185938 graze_share 0 dissipated 106190.9658 e_set 0.4 e_energy 0.4002903769 e_collision 0.4001115627
# contacts outer: collisions 270896 tc_elastic_share 0.00152462 graze_share 0.484278 dissipated 177228.7804 e_set 0.8 e_energy 0.8002116761 e_collision 0.8003049239
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.339991 0.01081 2.5199737 0.02696 1.3439617 0.01072 2.5192493 0.02664
2 4.75 1.5960743 0.02243 2.4702426 0.03269 1.5982974 0.01619 2.4700723 0.03258
3 5.25 1.7385399 0.01467 2.4783123 0.02177 1.74159 0.01263 2.4778887 0.02165
4 5.75 1.8511114 0.02042 2.5196928 0.03293 1.8539692 0.01568 2.5188731 0.03295
5 6.25 1.9118765 0.0153 2.6131799 0.02902 1.9143203 0.01234 2.6126547 0.02912
6 6.75 1.9654842 0.01731 2.6890428 0.02091 1.9545188 0.01294 2.6888098 0.02107
7 7.25 2.0228486 0.01402 2.7072329 0.02627 2.0160797 0.01037 2.7070012 0.02629
8 7.75 2.0581652 0.01491 2.7548955 0.02173 2.0558021 0.01167 2.7547086 0.02175
9 8.25 2.0545502 0.01638 2.7330689 0.02348 2.0653387 0.01047 2.7329249 0.0235
10 8.75 2.0808899 0.01663 2.7771604 0.02512 2.0807137 0.01042 2.7768797 0.02494
11 9.25 2.0745523 0.01702 2.8369766 0.02485 2.0689047 0.01194 2.8368583 0.02471
12 9.75 2.0876393 0.01707 2.7981156 0.02361 2.0883925 0.01512 2.7980955 0.02373
13 10.25 2.104447 0.01504 2.7862412 0.01979 2.0943344 0.01119 2.7857794 0.01971
14 10.75 2.0632683 0.01625 2.7690487 0.01919 2.071408 0.01229 2.7688923 0.01906
15 11.25 2.0439328 0.0161 2.8009969 0.02078 2.0466271 0.01176 2.8008496 0.02055
16 11.75 2.0232665 0.01544 2.7815502 0.01411 2.0324686 0.0122 2.7814657 0.01415
17 12.25 1.9944139 0.012 2.7468928 0.02262 2.0080366 0.009749 2.7467824 0.02273
18 12.75 1.9871322 0.01062 2.7535775 0.01963 2.0030823 0.009372 2.753491 0.01966
19 13.25 1.9575727 0.01064 2.8084261 0.02007 1.9719749 0.009357 2.8081938 0.01989
20 13.75 1.956028 0.0157 2.9364841 0.01874 1.9521394 0.01324 2.936466 0.01866
21 14.25 nan nan nan nan nan nan nan nan
