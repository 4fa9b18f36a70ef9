# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: unclear code 0 strength 0 strength_error 0 order 1 order_error 0 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.58934 flux_threshold 0.00135838
# inner wall: undecided band_edge_r 5.5 rows 14 down 14 up 0 confidence 0.7945 mean_down_flux 0.00679189 error 0.00559174
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0538175 error 0.00500929
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: counterclockwise cell psi -0.0922277 error 0.00956655 r 11 z 7.25 extent_r 5.5 13.5 extent_z 2.25 9.75 centre 10.165 6.48917 edges 224 height_share 0.9286 touches inner,outer,base
# extremes: positive psi 0.00741207 error 0.0046202 r 4.5 z 2.75 negative psi -0.0922277 error 0.00956655 r 11 z 7.25
# walls: e_iw 0.6 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 2237810 tc_elastic_share 0.00017964 graze_share 0 dissipated 2160272.403 e_set 0.91 e_energy 0.9100202022 e_collision 0.9100161676
# contacts base: collisions 506932 tc_elastic_share 8.67967e-05 graze_share 0 dissipated 698027.4813 e_set 0.91 e_energy 0.9100059909 e_collision 0.9100078117
# contacts inner: collisions 171172 tc_elastic_share 9.34732e-05 graze_share 0 dissipated 500924.3866 e_set 0.6 e_energy 0.6000900231 e_collision 0.6000373893
# contacts outer: collisions 547028 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.9455475 0.01105 3.0805512 0.01341 1.9501538 0.01039 3.0803961 0.01341
2 4.75 2.1477506 0.01272 3.0363934 0.01592 2.1486296 0.009745 3.0362772 0.01594
3 5.25 2.2797868 0.01071 3.0577226 0.01706 2.2654349 0.008633 3.0574927 0.01711
4 5.75 2.3651723 0.009655 3.101483 0.01589 2.3642608 0.008928 3.1012116 0.0159
5 6.25 2.4237269 0.009971 3.138504 0.01808 2.4307637 0.01024 3.1380795 0.01813
6 6.75 2.4822051 0.01069 3.1716125 0.01773 2.484775 0.008708 3.17113 0.01779
7 7.25 2.526882 0.01096 3.2119462 0.01384 2.5320363 0.008628 3.2118464 0.01382
8 7.75 2.5592689 0.0109 3.2341651 0.01413 2.5629801 0.008402 3.2338766 0.01415
9 8.25 2.5970832 0.01001 3.2665105 0.01379 2.5998069 0.007489 3.2664617 0.01383
10 8.75 2.6277611 0.009538 3.279778 0.01292 2.6238319 0.007562 3.2796665 0.01291
11 9.25 2.6491483 0.01059 3.2971021 0.01089 2.65175 0.007778 3.2970479 0.01091
12 9.75 2.6793509 0.009739 3.3209702 0.01051 2.6783939 0.007051 3.3209252 0.01054
13 10.25 2.6912064 0.01215 3.348389 0.01368 2.6911661 0.008943 3.3483419 0.01369
14 10.75 2.7220305 0.01126 3.3842994 0.01364 2.7237704 0.009732 3.3842593 0.01362
15 11.25 2.7367163 0.009218 3.3844134 0.01124 2.7333034 0.007194 3.3843922 0.01121
16 11.75 2.7609519 0.009348 3.3954031 0.01416 2.7552833 0.00727 3.3953284 0.01413
17 12.25 2.751356 0.008858 3.402815 0.01144 2.7550412 0.007716 3.4027813 0.01143
18 12.75 2.771231 0.007669 3.4398182 0.01152 2.7775156 0.006782 3.4397687 0.01152
19 13.25 2.7885411 0.01115 3.5004425 0.0147 2.7933456 0.008857 3.5000808 0.01469
20 13.75 2.8011587 0.01271 3.5635665 0.01877 2.8006766 0.01003 3.5627076 0.01853
21 14.25 nan nan nan nan nan nan nan nan
