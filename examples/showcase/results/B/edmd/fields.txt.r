# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 55
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 25000 blocks: 50 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 5 block_duration 1
# rolls: clockwise code 1 strength 1.52771 strength_error 0.0247459 order 0.0478125 order_error 0.011433 upflow_r 8.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 12 bulk_z 1.75 7.25 bulk_top 7.33583 flux_threshold 0.113542
# inner wall: free band_edge_r 5.5 rows 12 down 0 up 12 confidence 0 mean_down_flux 0.0156848 error 0.0120953
# outer wall: carries band_edge_r 12.5 rows 12 down 12 up 0 confidence 1 mean_down_flux 0.56771 error 0.01608
# cells: 3 roll 1 eddy 0 cell 2
# cell 1: clockwise roll psi 1.52771 error 0.0247459 r 10.5 z 5.25 extent_r 4.5 13.5 extent_z 1.75 14.75 centre 10.3105 5.2149 edges 324 height_share 1 touches inner,outer,base
# cell 2: counterclockwise cell psi -0.135928 error 0.0130364 r 13.5 z 3.25 extent_r 13.5 13.5 extent_z 1.75 5.25 centre 13.5 3.31255 edges 8 height_share 0.6667 touches outer,base
# cell 3: counterclockwise cell psi -0.0784848 error 0.00923959 r 5.5 z 7.25 extent_r 4.5 6.5 extent_z 5.75 10.25 centre 5.5521 7.61558 edges 37 height_share 0.3333 touches inner
# extremes: positive psi 1.52771 error 0.0247459 r 10.5 z 5.25 negative psi -0.135928 error 0.0130364 r 13.5 z 3.25
# walls: e_iw 0.2 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 23820515 tc_elastic_share 0.00161172 graze_share 0 dissipated 4674886.674 e_set 0.91 e_energy 0.9101231804 e_collision 0.9101450548
# contacts base: collisions 1231020 tc_elastic_share 0.000920375 graze_share 0 dissipated 779669.2948 e_set 0.91 e_energy 0.9100446159 e_collision 0.9100828337
# contacts inner: collisions 501495 tc_elastic_share 0.00199204 graze_share 0 dissipated 356875.7612 e_set 0.2 e_energy 0.2064917094 e_collision 0.201593635
# contacts outer: collisions 4255672 tc_elastic_share 0.0213072 graze_share 0.203057 dissipated 1350958.992 e_set 0.2 e_energy 0.2444510545 e_collision 0.2170457581
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.27183707 0.0009609 0.45928626 0.001546 0.27136151 0.0008546 0.45925662 0.001539
2 4.75 0.37026222 0.001068 0.44371155 0.001515 0.36901137 0.0009945 0.44369799 0.001523
3 5.25 0.41488925 0.001398 0.4931107 0.001736 0.41595883 0.00124 0.4931075 0.001759
4 5.75 0.45626608 0.001107 0.5258865 0.00174 0.45635927 0.0008492 0.52563571 0.001724
5 6.25 0.48798525 0.001687 0.55873155 0.001904 0.48710077 0.001211 0.5579793 0.00185
6 6.75 0.50952842 0.001435 0.57870712 0.002176 0.5086977 0.001161 0.5770646 0.002112
7 7.25 0.51983257 0.001715 0.59603958 0.001859 0.52067701 0.001605 0.59356763 0.001761
8 7.75 0.52751358 0.001573 0.60020477 0.002297 0.52773932 0.001284 0.59655486 0.002222
9 8.25 0.52991835 0.001497 0.59951341 0.001856 0.52966534 0.001107 0.5958077 0.00174
10 8.75 0.52649228 0.0014 0.59655633 0.001822 0.52619216 0.001032 0.59316319 0.001719
11 9.25 0.51724526 0.001378 0.58417837 0.00194 0.51605839 0.001095 0.58190229 0.001879
12 9.75 0.50105189 0.001323 0.57243173 0.001858 0.50138503 0.001 0.57135622 0.001796
13 10.25 0.48017007 0.001072 0.55309767 0.001551 0.48033304 0.0009049 0.55293953 0.001536
14 10.75 0.45786552 0.001017 0.52874254 0.001241 0.45720865 0.0009774 0.52868669 0.001238
15 11.25 0.42559235 0.0009833 0.49975073 0.001266 0.42547706 0.0008737 0.49900978 0.001288
16 11.75 0.3935878 0.001054 0.46938278 0.001195 0.3928921 0.0008212 0.46692357 0.001231
17 12.25 0.34996089 0.0007347 0.42712264 0.0009548 0.35003678 0.0007024 0.42400171 0.0009853
18 12.75 0.31065865 0.0006652 0.38861792 0.001025 0.31016234 0.0006103 0.38469428 0.001048
19 13.25 0.25915816 0.000569 0.34153933 0.0007913 0.25949296 0.000486 0.33956572 0.0008107
20 13.75 0.19273609 0.0003492 0.38501644 0.000726 0.19300684 0.0002921 0.3849469 0.0007204
21 14.25 nan nan nan nan nan nan nan nan
