# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 11 nz 10 ntheta 16 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0 upflow_r 4
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.224 bulk_rows 7 bulk_z 1.5 7.5 bulk_top 7.7171 flux_threshold 0.00249865
# inner wall: free band_edge_r 5.5 rows 7 down 0 up 7 confidence 0 mean_down_flux -0.0412575 error 0.00895437
# outer wall: undecided band_edge_r 12.5 rows 7 down 6 up 1 confidence 0.8445 mean_down_flux 0.0124932 error 0.0103612
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.111606 error 0.0159981 r 9.5 z 6.5 extent_r 4.5 11.5 extent_z 1.5 9.5 centre 7.95975 6.44924 edges 47 height_share 1 touches inner,base
# extremes: positive psi 0.111606 error 0.0159981 r 9.5 z 6.5 negative psi -0.032429 error 0.00830094 r 13.5 z 2.5
# walls: e_iw 0.79 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.94931
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 4 1.2221264 0.01203 1.6958964 0.01939 1.218531 0.0105 1.6939108 0.01887
1 5 1.2975379 0.01174 1.650288 0.01233 1.2936938 0.009071 1.64998 0.01217
2 6 1.3291727 0.008796 1.6612039 0.01094 1.3277082 0.006155 1.6610521 0.01085
3 7 1.3372856 0.009155 1.6525721 0.009478 1.348017 0.007044 1.6524769 0.009476
4 8 1.3615803 0.007118 1.6801219 0.00798 1.3593231 0.007984 1.6801119 0.007913
5 9 1.3544747 0.008867 1.6874357 0.00947 1.3552878 0.007167 1.6873666 0.009518
6 10 1.3360784 0.007816 1.6723764 0.0126 1.3381507 0.0067 1.6723206 0.01255
7 11 1.3078278 0.008617 1.6508106 0.009728 1.3100422 0.007409 1.6507882 0.009718
8 12 1.2647201 0.00703 1.6343479 0.01031 1.2655933 0.005779 1.6341409 0.01036
9 13 1.235662 0.005828 1.6236214 0.008606 1.2359243 0.005217 1.62345 0.008622
10 14 1.2024636 0.007876 1.711762 0.01118 1.2066087 0.006329 1.7116173 0.0112
