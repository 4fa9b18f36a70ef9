# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 1 order_error 0.0153504 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.62269 flux_threshold 0.00140401
# inner wall: undecided band_edge_r 5.5 rows 14 down 10 up 4 confidence 0.85775 mean_down_flux 0.00702004 error 0.00727884
# outer wall: undecided band_edge_r 12.5 rows 14 down 0 up 14 confidence 0.00775 mean_down_flux -0.029292 error 0.0115602
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.0192926 error 0.0178924 r 10 z 2.75 negative psi -0.0683239 error 0.0167792 r 11.5 z 8.75
# walls: e_iw 0.8 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 549939 tc_elastic_share 0.000167291 graze_share 0 dissipated 568466.9945 e_set 0.91 e_energy 0.9100188915 e_collision 0.9100150562
# contacts base: collisions 123977 tc_elastic_share 8.87261e-05 graze_share 0 dissipated 179019.7337 e_set 0.91 e_energy 0.9100080097 e_collision 0.9100079854
# contacts inner: collisions 42251 tc_elastic_share 2.36681e-05 graze_share 0 dissipated 78359.75462 e_set 0.8 e_energy 0.8000007554 e_collision 0.8000047336
# contacts outer: collisions 143361 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.4723539 0.02819 3.4870495 0.04012 2.4746289 0.02286 3.4869248 0.04043
2 4.75 2.6175066 0.03878 3.3987343 0.03908 2.5920902 0.02697 3.3985203 0.03873
3 5.25 2.6850458 0.03025 3.3500497 0.03454 2.6682155 0.02798 3.3498484 0.03448
4 5.75 2.7256385 0.02519 3.3570418 0.03476 2.7002218 0.02249 3.3562939 0.03525
5 6.25 2.7261551 0.02427 3.4249175 0.03617 2.7291723 0.01873 3.424426 0.03608
6 6.75 2.7837743 0.02503 3.4457266 0.03193 2.7673225 0.01657 3.4450232 0.0321
7 7.25 2.8145826 0.02405 3.4968415 0.02961 2.7977713 0.01881 3.4964462 0.0295
8 7.75 2.8225693 0.02393 3.5055151 0.03388 2.8236189 0.02331 3.5053039 0.03408
9 8.25 2.8461534 0.02317 3.5427338 0.03238 2.8470455 0.02136 3.5425071 0.03219
10 8.75 2.852508 0.02563 3.5362986 0.02709 2.8503694 0.02054 3.5358346 0.02682
11 9.25 2.8872889 0.02376 3.4957621 0.0273 2.8739248 0.01889 3.4955832 0.02745
12 9.75 2.8723855 0.02544 3.5117434 0.03003 2.8729044 0.01835 3.5116039 0.02991
13 10.25 2.8856263 0.02411 3.5179148 0.02763 2.8896951 0.01638 3.5172021 0.02773
14 10.75 2.8844054 0.02236 3.5653803 0.0309 2.8911444 0.02052 3.5652412 0.0306
15 11.25 2.8986449 0.02104 3.566701 0.02956 2.8953429 0.01741 3.5664737 0.02946
16 11.75 2.8994766 0.0207 3.590066 0.02792 2.9088447 0.01917 3.5898478 0.02782
17 12.25 2.9334427 0.02234 3.5807757 0.02943 2.9328707 0.01806 3.5804269 0.02936
18 12.75 2.917915 0.0231 3.6276685 0.02621 2.9150641 0.0197 3.6274202 0.02613
19 13.25 2.9589835 0.02659 3.6689705 0.02911 2.9588506 0.02138 3.6688907 0.02886
20 13.75 2.9577132 0.02435 3.7497618 0.03083 2.9534096 0.02047 3.7493202 0.03084
21 14.25 nan nan nan nan nan nan nan nan
