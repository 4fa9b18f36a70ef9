# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0.00412703 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.47613 flux_threshold 0.00273459
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.03208 error 0.00553693
# outer wall: undecided band_edge_r 12.5 rows 14 down 11 up 3 confidence 0.9555 mean_down_flux 0.013673 error 0.00645012
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.0647299 error 0.0117275 r 9.5 z 5.75 extent_r 4.5 13.5 extent_z 2.25 9.75 centre 8.2682 6.67251 edges 227 height_share 0.9286 touches inner,outer,base
# extremes: positive psi 0.0647299 error 0.0117275 r 9.5 z 5.75 negative psi -0.0109776 error 0.00597705 r 13.5 z 3.25
# walls: e_iw 0.6 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 2286404 tc_elastic_share 0.000241427 graze_share 0 dissipated 1804339.449 e_set 0.91 e_energy 0.9100232549 e_collision 0.9100217284
# contacts base: collisions 534936 tc_elastic_share 9.15997e-05 graze_share 0 dissipated 655428.8069 e_set 0.91 e_energy 0.9100089436 e_collision 0.910008244
# contacts inner: collisions 141641 tc_elastic_share 0.000134142 graze_share 0 dissipated 334272.4331 e_set 0.6 e_energy 0.6000697267 e_collision 0.6000536568
# contacts outer: collisions 1109039 tc_elastic_share 0.00141937 graze_share 0.482257 dissipated 740573.257 e_set 0.8 e_energy 0.8002233994 e_collision 0.8002838747
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.6598947 0.01196 2.7251226 0.02005 1.653705 0.01088 2.7229485 0.01971
2 4.75 1.816879 0.01133 2.6965826 0.01398 1.818102 0.01007 2.69617 0.01388
3 5.25 1.9203293 0.01041 2.649189 0.01549 1.9178414 0.009437 2.6491439 0.01561
4 5.75 1.9778026 0.007495 2.7164341 0.01658 1.9767703 0.006555 2.7163303 0.01646
5 6.25 2.0422259 0.007413 2.7510726 0.01643 2.0405364 0.007176 2.7509551 0.01639
6 6.75 2.0686125 0.009456 2.7652434 0.01688 2.0656991 0.009076 2.7651695 0.01689
7 7.25 2.0882638 0.008512 2.7910504 0.009569 2.085685 0.006472 2.7910382 0.00954
8 7.75 2.1077168 0.007305 2.7815702 0.01237 2.1058778 0.005423 2.7815321 0.01236
9 8.25 2.1225335 0.008488 2.8355437 0.01275 2.1281902 0.005901 2.8354698 0.01268
10 8.75 2.1181213 0.007192 2.8395776 0.01175 2.1324607 0.005797 2.8395222 0.01176
11 9.25 2.1304329 0.009503 2.8420494 0.01266 2.1331806 0.007039 2.8419792 0.01264
12 9.75 2.133362 0.008445 2.8289193 0.009623 2.1335211 0.006259 2.8288928 0.00964
13 10.25 2.110945 0.009754 2.8285032 0.009737 2.1172211 0.00752 2.8284873 0.009751
14 10.75 2.1103421 0.007732 2.8193401 0.01315 2.1071795 0.005074 2.8193113 0.01315
15 11.25 2.1010153 0.008807 2.8006141 0.01001 2.0971686 0.006377 2.8004788 0.01003
16 11.75 2.0768788 0.009037 2.7983518 0.01029 2.0733018 0.006643 2.7982358 0.01028
17 12.25 2.0502374 0.006744 2.7821351 0.008867 2.0517579 0.006022 2.7820233 0.008857
18 12.75 2.0262465 0.007584 2.7883263 0.01039 2.0262654 0.006174 2.7882895 0.01037
19 13.25 2.0060835 0.007725 2.8376226 0.01015 2.0033881 0.005577 2.8375525 0.01011
20 13.75 1.9850301 0.006868 2.9638778 0.009963 1.9823435 0.006796 2.9638585 0.009958
21 14.25 nan nan nan nan nan nan nan nan
