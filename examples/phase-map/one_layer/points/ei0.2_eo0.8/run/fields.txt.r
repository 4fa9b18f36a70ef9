# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: counterclockwise code 2 strength -0.19547 strength_error 0.0236372 order 0.991363 order_error 0.0126158 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.44578 flux_threshold 0.018
# inner wall: carries band_edge_r 5.5 rows 14 down 13 up 1 confidence 1 mean_down_flux 0.0900002 error 0.0127964
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0630685 error 0.0164204
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: counterclockwise roll psi -0.19547 error 0.0236372 r 8 z 5.75 extent_r 4.5 13 extent_z 1.75 9.75 centre 8.65702 6.20162 edges 258 height_share 1 touches inner,outer,base
# extremes: positive psi 0.0256358 error 0.0177245 r 13 z 1.75 negative psi -0.19547 error 0.0236372 r 8 z 5.75
# walls: e_iw 0.2 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 573029 tc_elastic_share 0.00022861 graze_share 0 dissipated 436745.7991 e_set 0.91 e_energy 0.910020269 e_collision 0.9100205749
# contacts base: collisions 135071 tc_elastic_share 9.62457e-05 graze_share 0 dissipated 162013.5806 e_set 0.91 e_energy 0.9100067418 e_collision 0.9100086621
# contacts inner: collisions 42938 tc_elastic_share 0.000326052 graze_share 0 dissipated 119976.4096 e_set 0.2 e_energy 0.2008442713 e_collision 0.2002608412
# contacts outer: collisions 260203 tc_elastic_share 0.00144879 graze_share 0.474772 dissipated 173111.0845 e_set 0.8 e_energy 0.8002162851 e_collision 0.8002897575
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.0315718 0.01114 2.2520616 0.02364 1.0418287 0.01008 2.2497384 0.0241
2 4.75 1.4843034 0.01347 2.2976214 0.02331 1.4896772 0.01403 2.2921822 0.02346
3 5.25 1.6480622 0.01697 2.3879805 0.0311 1.6464828 0.01374 2.384404 0.03121
4 5.75 1.7885254 0.01526 2.538607 0.02855 1.7887483 0.01265 2.5372234 0.02916
5 6.25 1.8877532 0.01698 2.5990006 0.02686 1.8822471 0.01309 2.5981434 0.02715
6 6.75 1.9561974 0.01888 2.6666342 0.02285 1.9465996 0.01668 2.6664567 0.02298
7 7.25 1.9713348 0.01673 2.6881295 0.02583 1.9786278 0.01306 2.687393 0.02569
8 7.75 2.0116794 0.01763 2.742587 0.01919 2.0129311 0.01249 2.7423615 0.01916
9 8.25 2.0585255 0.01975 2.7447287 0.01736 2.0577727 0.01502 2.7442451 0.01735
10 8.75 2.065285 0.01629 2.8107655 0.02575 2.0648553 0.01471 2.8105805 0.0258
11 9.25 2.0957432 0.01659 2.8050149 0.02492 2.0968326 0.01454 2.8048992 0.02486
12 9.75 2.088312 0.01484 2.7650471 0.0194 2.0871923 0.01309 2.7647734 0.01933
13 10.25 2.0990154 0.01205 2.7877151 0.01946 2.088417 0.01138 2.7872281 0.01927
14 10.75 2.1066362 0.01485 2.7898934 0.02238 2.0902269 0.01196 2.7892355 0.02236
15 11.25 2.0938053 0.01466 2.7897686 0.02479 2.0757529 0.01088 2.7889582 0.0247
16 11.75 2.0598039 0.01251 2.7985916 0.01978 2.0554797 0.01232 2.7982567 0.01971
17 12.25 2.0352589 0.01453 2.7899842 0.0198 2.0399334 0.01071 2.7897697 0.01985
18 12.75 2.0185884 0.01337 2.7669126 0.02208 2.0087075 0.01024 2.7667218 0.02184
19 13.25 1.9951238 0.01604 2.8288421 0.01919 1.9926571 0.01132 2.8282654 0.01909
20 13.75 1.9768991 0.01411 2.9399783 0.01819 1.9843763 0.01167 2.9395804 0.01812
21 14.25 nan nan nan nan nan nan nan nan
