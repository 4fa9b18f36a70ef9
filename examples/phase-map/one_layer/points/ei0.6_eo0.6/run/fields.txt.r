# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.304294 strength_error 0.0198292 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.37523 flux_threshold 0.0248766
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.105555 error 0.0100145
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.124383 error 0.0145775
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.304294 error 0.0198292 r 10 z 6.75 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.13083 6.25836 edges 306 height_share 1 touches inner,outer,base
# extremes: positive psi 0.304294 error 0.0198292 r 10 z 6.75 negative psi 0.010086 error 0.00715988 r 4.5 z 1.75
# walls: e_iw 0.6 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 577549 tc_elastic_share 0.000581769 graze_share 0 dissipated 405500.6738 e_set 0.91 e_energy 0.9100326552 e_collision 0.9100523592
# contacts base: collisions 137636 tc_elastic_share 0.000123514 graze_share 0 dissipated 158286.6003 e_set 0.91 e_energy 0.9100125478 e_collision 0.9100111163
# contacts inner: collisions 30148 tc_elastic_share 0.000132679 graze_share 0 dissipated 65503.73883 e_set 0.6 e_energy 0.6001184814 e_collision 0.6000530715
# contacts outer: collisions 727986 tc_elastic_share 0.00807428 graze_share 0.773051 dissipated 284543.7816 e_set 0.6 e_energy 0.6027544544 e_collision 0.6032297114
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.5578605 0.01773 2.5422363 0.02863 1.5645045 0.01587 2.5337715 0.02835
2 4.75 1.7036681 0.02232 2.5556771 0.02582 1.7173395 0.01764 2.5495252 0.02503
3 5.25 1.8124623 0.01664 2.5394223 0.02172 1.8182259 0.0109 2.5339027 0.0212
4 5.75 1.8550962 0.02428 2.5629685 0.02943 1.8443101 0.0175 2.5580895 0.02894
5 6.25 1.9266474 0.01614 2.5780762 0.02078 1.8987943 0.009511 2.5751876 0.02027
6 6.75 1.9110948 0.01527 2.5955826 0.02126 1.9022659 0.01135 2.5926112 0.02078
7 7.25 1.9085483 0.01397 2.5903284 0.01983 1.9047437 0.01122 2.5899797 0.01942
8 7.75 1.9424945 0.01407 2.6176928 0.01674 1.9345567 0.0101 2.6170769 0.01704
9 8.25 1.9229497 0.01201 2.5899363 0.0158 1.9310978 0.01052 2.5892528 0.01561
10 8.75 1.9163443 0.01547 2.6209631 0.01814 1.9171041 0.01048 2.6208099 0.01811
11 9.25 1.8776022 0.01573 2.6290972 0.02158 1.8849739 0.01408 2.6289741 0.02143
12 9.75 1.8690675 0.01578 2.5961584 0.02262 1.8698877 0.01053 2.5958493 0.02267
13 10.25 1.8503626 0.01219 2.5622087 0.0214 1.8489826 0.01065 2.5619857 0.02148
14 10.75 1.8044232 0.01102 2.5518131 0.01656 1.7968797 0.007346 2.5517231 0.01665
15 11.25 1.7759072 0.01114 2.4999738 0.01772 1.7764024 0.008735 2.4997307 0.01775
16 11.75 1.7244868 0.01055 2.5021317 0.01737 1.7275039 0.008797 2.5012391 0.01737
17 12.25 1.6846504 0.0111 2.4319476 0.01596 1.677432 0.00877 2.4308262 0.01608
18 12.75 1.6264667 0.009504 2.404342 0.01947 1.6165022 0.008921 2.4038612 0.01953
19 13.25 1.559106 0.008395 2.4062794 0.01982 1.5571296 0.007058 2.4049924 0.01981
20 13.75 1.4914689 0.009874 2.5534227 0.01344 1.4958448 0.00918 2.5530656 0.01335
21 14.25 nan nan nan nan nan nan nan nan
