# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.399842 strength_error 0.018794 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.39317 flux_threshold 0.0341237
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0949997 error 0.00727669
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.170619 error 0.0148719
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.399842 error 0.018794 r 9.5 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.39281 6.20768 edges 317 height_share 1 touches inner,outer,base
# extremes: positive psi 0.399842 error 0.018794 r 9.5 z 6.25 negative psi 0.0124237 error 0.00572206 r 4.5 z 1.75
# walls: e_iw 0.8 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 581561 tc_elastic_share 0.000606987 graze_share 0 dissipated 413625.271 e_set 0.91 e_energy 0.910029042 e_collision 0.9100546288
# contacts base: collisions 137497 tc_elastic_share 8.00017e-05 graze_share 0 dissipated 158746.3318 e_set 0.91 e_energy 0.9100042562 e_collision 0.9100072002
# contacts inner: collisions 28976 tc_elastic_share 6.90226e-05 graze_share 0 dissipated 37376.99299 e_set 0.8 e_energy 0.8000216957 e_collision 0.8000138045
# contacts outer: collisions 708666 tc_elastic_share 0.00753828 graze_share 0.76208 dissipated 296999.5036 e_set 0.6 e_energy 0.6024857978 e_collision 0.6030153138
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.8931363 0.02245 2.7627583 0.03484 1.8847962 0.01554 2.7564341 0.03461
2 4.75 1.9637863 0.01704 2.7214107 0.02884 1.9570466 0.01471 2.7149393 0.02918
3 5.25 1.9864626 0.01667 2.7283829 0.0307 1.9878625 0.01391 2.7228484 0.02978
4 5.75 2.0033704 0.01651 2.67772 0.0311 1.9912865 0.0145 2.6730023 0.03078
5 6.25 2.004247 0.02344 2.6588794 0.02715 1.9962156 0.01745 2.6548579 0.02665
6 6.75 2.0319154 0.0196 2.6396291 0.02261 2.0272881 0.01412 2.6350062 0.02242
7 7.25 2.0079889 0.022 2.675563 0.02506 2.0203934 0.01667 2.673575 0.02513
8 7.75 2.0009855 0.01575 2.685757 0.02706 2.0005079 0.01292 2.6836315 0.02671
9 8.25 1.9793214 0.01803 2.6613068 0.02739 1.9826187 0.01494 2.6592365 0.02708
10 8.75 1.9673718 0.01476 2.6475191 0.03197 1.9546275 0.01238 2.6466531 0.03147
11 9.25 1.9390107 0.01333 2.6372663 0.0203 1.9340049 0.01113 2.6368351 0.02003
12 9.75 1.924235 0.01102 2.6008092 0.02172 1.9105671 0.01161 2.600776 0.02172
13 10.25 1.8853235 0.01388 2.5760274 0.02463 1.8727477 0.01148 2.5758331 0.0246
14 10.75 1.8469532 0.009364 2.5941362 0.01703 1.839416 0.009289 2.5939221 0.01712
15 11.25 1.7855893 0.01095 2.5501097 0.01831 1.7838541 0.008121 2.5491705 0.01824
16 11.75 1.7275626 0.012 2.4771747 0.01607 1.737881 0.008496 2.4758807 0.01601
17 12.25 1.6789373 0.01012 2.4419483 0.01407 1.6876498 0.008427 2.4407033 0.01419
18 12.75 1.6216874 0.01031 2.3826406 0.01974 1.6280873 0.007571 2.3804889 0.01989
19 13.25 1.5404331 0.009734 2.3809938 0.01574 1.5466026 0.008673 2.3792798 0.01578
20 13.75 1.4922356 0.009594 2.5153993 0.01976 1.4907648 0.008537 2.5146416 0.01966
21 14.25 nan nan nan nan nan nan nan nan
