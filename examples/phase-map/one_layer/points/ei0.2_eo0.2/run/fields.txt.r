# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.835977 strength_error 0.0153546 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.30601 flux_threshold 0.115886
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.13858 error 0.0112111
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.579429 error 0.0136505
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.835977 error 0.0153546 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 10.0847 6.13877 edges 323 height_share 1 touches inner,outer,base
# extremes: positive psi 0.835977 error 0.0153546 r 11 z 6.25 negative psi 0.0314713 error 0.00895705 r 4.5 z 1.75
# walls: e_iw 0.2 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 592919 tc_elastic_share 0.00542907 graze_share 0 dissipated 372965.2484 e_set 0.91 e_energy 0.9101536891 e_collision 0.9104886165
# contacts base: collisions 141998 tc_elastic_share 0.000323948 graze_share 0 dissipated 152763.7389 e_set 0.91 e_energy 0.9100286421 e_collision 0.9100291553
# contacts inner: collisions 28503 tc_elastic_share 0.000280672 graze_share 0 dissipated 75952.1163 e_set 0.2 e_energy 0.2004602926 e_collision 0.2002245378
# contacts outer: collisions 4936881 tc_elastic_share 0.094407 graze_share 0.939175 dissipated 333451.7348 e_set 0.2 e_energy 0.3087376574 e_collision 0.275525584
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.0191373 0.01714 2.26432 0.029 1.0163202 0.01238 2.2526563 0.02693
2 4.75 1.3934038 0.01875 2.2722417 0.02753 1.3967266 0.01429 2.2664988 0.02684
3 5.25 1.5684874 0.02006 2.3838555 0.02278 1.5741007 0.0139 2.3736006 0.02199
4 5.75 1.6704005 0.01631 2.4939242 0.03162 1.6609627 0.01401 2.4806599 0.03117
5 6.25 1.7292043 0.01684 2.5478266 0.02349 1.7188402 0.01224 2.5369352 0.0228
6 6.75 1.7847181 0.01399 2.5934825 0.02999 1.7811397 0.01072 2.5788462 0.02878
7 7.25 1.8126107 0.0186 2.5551972 0.02637 1.8200599 0.01139 2.5462579 0.02578
8 7.75 1.8307094 0.01311 2.6025717 0.02576 1.8198938 0.01135 2.5921655 0.02455
9 8.25 1.8515662 0.0143 2.6150109 0.02745 1.8413911 0.01053 2.6017871 0.02684
10 8.75 1.8275983 0.0146 2.5701992 0.01928 1.8214331 0.01129 2.5623628 0.01935
11 9.25 1.7810658 0.01306 2.5776514 0.02662 1.7924102 0.01097 2.5725115 0.02592
12 9.75 1.7778485 0.01248 2.5876097 0.02187 1.7738853 0.0101 2.5796495 0.02118
13 10.25 1.7475105 0.01073 2.5977587 0.01747 1.7404309 0.009001 2.5929843 0.01657
14 10.75 1.694998 0.01294 2.5119252 0.01363 1.6900335 0.00989 2.5110148 0.01352
15 11.25 1.6378449 0.009212 2.4634535 0.02158 1.6428707 0.009055 2.4634221 0.02149
16 11.75 1.5770896 0.01043 2.4354007 0.01972 1.5692643 0.00747 2.4347858 0.01973
17 12.25 1.4864518 0.01137 2.302127 0.01868 1.4761395 0.008069 2.2981147 0.01911
18 12.75 1.3613806 0.009721 2.1817319 0.01225 1.3543574 0.007541 2.175058 0.01226
19 13.25 1.2499591 0.00985 2.0242671 0.01167 1.2421463 0.007991 2.0130304 0.01224
20 13.75 0.96028026 0.004996 2.061133 0.01132 0.96053304 0.004514 2.0545162 0.01129
21 14.25 nan nan nan nan nan nan nan nan
