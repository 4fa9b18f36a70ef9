# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.521287 order_error 0.611445 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.59162 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 14 down 3 up 11 confidence 0.012 mean_down_flux -0.0169788 error 0.00734427
# outer wall: free band_edge_r 12.5 rows 14 down 1 up 13 confidence 0 mean_down_flux -0.0496728 error 0.0100366
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.0345309 error 0.0112017 r 5.5 z 3.25 negative psi -0.0886034 error 0.0179372 r 12 z 6.25
# walls: e_iw 0.6 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 560733 tc_elastic_share 0.000210439 graze_share 0 dissipated 541205.8157 e_set 0.91 e_energy 0.9100219546 e_collision 0.9100189395
# contacts base: collisions 126769 tc_elastic_share 6.31069e-05 graze_share 0 dissipated 174458.4411 e_set 0.91 e_energy 0.9100057121 e_collision 0.9100056796
# contacts inner: collisions 42748 tc_elastic_share 4.67858e-05 graze_share 0 dissipated 125832.9911 e_set 0.6 e_energy 0.600002904 e_collision 0.6000187143
# contacts outer: collisions 136721 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.9464254 0.0202 3.06126 0.03373 1.9579395 0.01698 3.0607306 0.03352
2 4.75 2.163465 0.02469 3.0671024 0.03143 2.1683817 0.01789 3.0662429 0.03125
3 5.25 2.2691546 0.02098 3.0861951 0.03103 2.2596054 0.01595 3.0859323 0.03072
4 5.75 2.3918561 0.02316 3.0955529 0.02212 2.3768382 0.01687 3.0950883 0.02227
5 6.25 2.4457502 0.02331 3.0960793 0.02345 2.4435554 0.01823 3.0950702 0.02305
6 6.75 2.4906944 0.02526 3.1698819 0.03412 2.4907653 0.01814 3.1695178 0.03411
7 7.25 2.5407257 0.02955 3.1917666 0.03182 2.5416893 0.01978 3.1911573 0.03189
8 7.75 2.5794528 0.02781 3.2045873 0.02701 2.5647609 0.01902 3.2036781 0.02734
9 8.25 2.5837639 0.0245 3.235737 0.0282 2.5934471 0.0194 3.2355545 0.02838
10 8.75 2.6058905 0.02465 3.2751073 0.02397 2.6089874 0.01891 3.2750556 0.02366
11 9.25 2.6551433 0.02033 3.2936903 0.02297 2.648691 0.01608 3.293534 0.02288
12 9.75 2.6763959 0.01683 3.3261244 0.02466 2.6702954 0.01504 3.3258678 0.02473
13 10.25 2.6813236 0.02179 3.3466672 0.02795 2.6847592 0.01795 3.346498 0.0279
14 10.75 2.7101246 0.0192 3.3832445 0.02308 2.7179583 0.01592 3.3828764 0.023
15 11.25 2.7271282 0.01945 3.3766925 0.02333 2.7251499 0.01705 3.3763038 0.02344
16 11.75 2.7547947 0.01822 3.4007672 0.02663 2.7543168 0.01672 3.4007327 0.02655
17 12.25 2.7500993 0.0165 3.4033544 0.02465 2.7590919 0.0128 3.4032834 0.02456
18 12.75 2.7820296 0.01443 3.4138787 0.02685 2.7740909 0.0117 3.4137212 0.02676
19 13.25 2.8044528 0.0178 3.4834177 0.02683 2.8011781 0.01559 3.4828425 0.0268
20 13.75 2.808116 0.01883 3.5147244 0.03227 2.8094536 0.01617 3.5141538 0.03227
21 14.25 nan nan nan nan nan nan nan nan
