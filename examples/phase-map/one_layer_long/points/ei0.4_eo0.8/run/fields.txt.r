# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: unclear code 0 strength 0 strength_error 0 order 1 order_error 0.010422 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.45706 flux_threshold 0.000927509
# inner wall: undecided band_edge_r 5.5 rows 14 down 10 up 4 confidence 0.9035 mean_down_flux 0.00463755 error 0.00428606
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0.00025 mean_down_flux -0.0293624 error 0.00614293
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.0219809 error 0.00404794 r 5.5 z 9.75 extent_r 4.5 5.5 extent_z 7.25 9.75 centre 4.93064 8.89832 edges 13 height_share 0.2143 touches inner
# extremes: positive psi 0.0219809 error 0.00404794 r 5.5 z 9.75 negative psi -0.0580474 error 0.0119539 r 12 z 6.25
# walls: e_iw 0.4 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 2285679 tc_elastic_share 0.000237566 graze_share 0 dissipated 1768073.548 e_set 0.91 e_energy 0.9100212391 e_collision 0.910021381
# contacts base: collisions 537757 tc_elastic_share 9.29788e-05 graze_share 0 dissipated 651599.064 e_set 0.91 e_energy 0.9100088539 e_collision 0.9100083681
# contacts inner: collisions 152104 tc_elastic_share 0.000157787 graze_share 0 dissipated 427813.4212 e_set 0.4 e_energy 0.4002258628 e_collision 0.4000946721
# contacts outer: collisions 1080511 tc_elastic_share 0.00145129 graze_share 0.481551 dissipated 712160.9466 e_set 0.8 e_energy 0.8002309782 e_collision 0.8002902587
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.3198934 0.008815 2.4823515 0.01548 1.3230756 0.00706 2.4823236 0.01558
2 4.75 1.5993098 0.009457 2.4472727 0.01564 1.5971378 0.007059 2.4470243 0.01571
3 5.25 1.7428686 0.01013 2.502008 0.01188 1.7449746 0.007919 2.5016226 0.0119
4 5.75 1.85094 0.00998 2.554807 0.01322 1.8430442 0.00686 2.5544953 0.01331
5 6.25 1.9137026 0.01034 2.6174116 0.0175 1.907718 0.00851 2.6172114 0.01753
6 6.75 1.9734537 0.008891 2.6878267 0.01434 1.9695129 0.007525 2.6877635 0.01439
7 7.25 2.030669 0.009532 2.71602 0.01454 2.0246014 0.007354 2.7159775 0.01458
8 7.75 2.0628385 0.009429 2.747359 0.01265 2.0586951 0.007894 2.7473027 0.01267
9 8.25 2.0736271 0.008538 2.7741696 0.01435 2.0699388 0.005126 2.7741595 0.01437
10 8.75 2.1002816 0.00735 2.7944616 0.0109 2.0948373 0.005582 2.7943706 0.01091
11 9.25 2.1044725 0.007197 2.8115619 0.009884 2.098489 0.006343 2.8115522 0.009852
12 9.75 2.105485 0.007382 2.7971504 0.01146 2.1065287 0.005389 2.797143 0.01148
13 10.25 2.1058265 0.006461 2.800594 0.01206 2.1038485 0.005357 2.8005444 0.01202
14 10.75 2.0872898 0.005983 2.7985074 0.01026 2.0862531 0.005064 2.7984863 0.01017
15 11.25 2.0783328 0.007922 2.7949391 0.009871 2.0773102 0.006778 2.7949149 0.009882
16 11.75 2.0471281 0.007166 2.7810937 0.007015 2.0512494 0.006162 2.7810793 0.007028
17 12.25 2.0414137 0.007899 2.7874371 0.01342 2.0416279 0.006411 2.7871993 0.01335
18 12.75 2.0214154 0.006493 2.7644782 0.0129 2.0241279 0.005368 2.7644226 0.01286
19 13.25 1.9874935 0.007116 2.8361889 0.01462 1.992157 0.005683 2.83608 0.01457
20 13.75 1.9719477 0.007744 2.9517886 0.01127 1.9746549 0.006948 2.9517233 0.01127
21 14.25 nan nan nan nan nan nan nan nan
