# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.715033 order_error 0.596245 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.66814 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 14 down 3 up 11 confidence 0.283 mean_down_flux -0.00488584 error 0.00668237
# outer wall: undecided band_edge_r 12.5 rows 14 down 1 up 13 confidence 0.01125 mean_down_flux -0.0320933 error 0.0136123
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.0223873 error 0.0105922 r 5.5 z 5.75 negative psi -0.0715201 error 0.0183196 r 12 z 8.75
# walls: e_iw 1 e_ow 1 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 538405 tc_elastic_share 0.000172732 graze_share 0 dissipated 616802.9645 e_set 0.91 e_energy 0.9100170014 e_collision 0.9100155459
# contacts base: collisions 120291 tc_elastic_share 8.31317e-05 graze_share 0 dissipated 184793.276 e_set 0.91 e_energy 0.9100086082 e_collision 0.9100074819
# contacts inner: collisions 43681 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 153211 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 3.2155245 0.03829 3.962083 0.04207 3.1988772 0.02908 3.9619483 0.04209
2 4.75 3.1882819 0.03196 3.9215817 0.03986 3.1731996 0.02764 3.9212275 0.03953
3 5.25 3.1694889 0.03162 3.8585833 0.0366 3.1505529 0.03024 3.8584772 0.03655
4 5.75 3.1980364 0.03271 3.8604756 0.04149 3.1894328 0.02964 3.860275 0.04198
5 6.25 3.2033229 0.02851 3.8628665 0.04244 3.1827332 0.02969 3.8627794 0.04289
6 6.75 3.2097819 0.0284 3.8450182 0.03516 3.1833679 0.02787 3.8444283 0.03504
7 7.25 3.1872697 0.03026 3.8674578 0.04104 3.1653852 0.02544 3.8671655 0.04021
8 7.75 3.1923514 0.02832 3.8138832 0.03457 3.1760803 0.02414 3.8138606 0.03429
9 8.25 3.1812276 0.02824 3.7853043 0.03913 3.1692581 0.02467 3.7846891 0.03884
10 8.75 3.2043148 0.02797 3.8650069 0.04275 3.1804005 0.02535 3.8645662 0.04287
11 9.25 3.1845095 0.02749 3.8070708 0.03775 3.1700677 0.02266 3.8060926 0.03793
12 9.75 3.1610195 0.02342 3.7819976 0.03009 3.1576485 0.02303 3.7816992 0.03035
13 10.25 3.1863126 0.03108 3.8570096 0.03467 3.193254 0.0258 3.8567387 0.03462
14 10.75 3.1912043 0.02449 3.8249493 0.02818 3.1913839 0.02098 3.8246823 0.02814
15 11.25 3.1844983 0.0225 3.8322109 0.02962 3.180814 0.01816 3.8317495 0.02969
16 11.75 3.1845998 0.02037 3.8405613 0.02789 3.1862183 0.02198 3.8403219 0.02788
17 12.25 3.1932041 0.02099 3.8224362 0.02837 3.1963837 0.02147 3.8222448 0.02833
18 12.75 3.2073403 0.02255 3.8420069 0.02509 3.198024 0.02218 3.8418491 0.02508
19 13.25 3.2373693 0.02009 3.9364632 0.03357 3.2263313 0.01895 3.9363256 0.03335
20 13.75 3.2503275 0.02334 4.009718 0.03057 3.2372132 0.02144 4.0093337 0.03075
21 14.25 nan nan nan nan nan nan nan nan
