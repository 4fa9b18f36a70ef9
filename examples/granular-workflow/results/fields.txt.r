# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: LAMMPS fix annulus/ave
# time: 1.6
# grid (box units): nr 11 nz 6 ntheta 1 r 0.0175 0.0725 z 0 0.03 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 5000 blocks: 50 samples_per_block: 100 weighting: centre min_weight: 10
# window (time units): start 0.6 block_duration 0.02
# rolls: unclear code 0 strength 0 strength_error 0 order 0.931219 order_error 1.43551 upflow_r 4
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.224 bulk_rows 4 bulk_z 1.5 4.5 bulk_top 4.90643 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 4 down 1 up 3 confidence 0.2135 mean_down_flux -0.0544279 error 0.0534215
# outer wall: undecided band_edge_r 12.5 rows 4 down 1 up 3 confidence 0.5395 mean_down_flux -0.0181047 error 0.0742819
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.10839 error 0.0697834 r 5.5 z 3.5 negative psi -0.0778227 error 0.0669907 r 13.5 z 3.5
# walls: e_iw 0.79 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.94931
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 4 1.0366219 0.02949 1.3153701 0.04873 1.0188314 0.02426 1.3147463 0.04901
1 5 1.0624246 0.02598 1.3421876 0.03864 1.0646607 0.02313 1.3400671 0.03655
2 6 1.1089998 0.02727 1.3242681 0.03056 1.0989175 0.01901 1.3202573 0.03078
3 7 1.1353576 0.02214 1.3710401 0.03176 1.1479179 0.01785 1.3710207 0.03016
4 8 1.1192435 0.02499 1.3354441 0.02891 1.149059 0.01747 1.3352797 0.02828
5 9 1.1179921 0.01847 1.2475703 0.02768 1.1126362 0.01251 1.2473423 0.02761
6 10 1.1188408 0.02227 1.2498037 0.02651 1.1125671 0.01692 1.249198 0.02554
7 11 1.1093646 0.01998 1.266531 0.02431 1.0828422 0.01217 1.2665124 0.02393
8 12 1.0583827 0.01699 1.2246161 0.02226 1.0434565 0.01201 1.2242586 0.02192
9 13 1.0013507 0.01605 1.2269116 0.02284 0.99936964 0.01133 1.2268552 0.02346
10 14 0.92557199 0.01774 1.3237701 0.02961 0.94520561 0.01408 1.3234872 0.02902
