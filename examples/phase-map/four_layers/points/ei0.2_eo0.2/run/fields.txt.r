# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 1.50823 strength_error 0.0342142 order 0.0531329 order_error 0.0160548 upflow_r 8.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 12 bulk_z 1.75 7.25 bulk_top 7.33755 flux_threshold 0.113653
# inner wall: free band_edge_r 5.5 rows 12 down 0 up 12 confidence 0 mean_down_flux 0.0178202 error 0.0183289
# outer wall: carries band_edge_r 12.5 rows 12 down 12 up 0 confidence 1 mean_down_flux 0.568265 error 0.0235842
# cells: 3 roll 1 eddy 0 cell 2
# cell 1: clockwise roll psi 1.50823 error 0.0342142 r 11 z 5.25 extent_r 6 13.5 extent_z 1.75 13.75 centre 10.3573 5.20389 edges 294 height_share 1 touches outer,base
# cell 2: counterclockwise cell psi -0.144282 error 0.0169573 r 13.5 z 3.25 extent_r 13.5 13.5 extent_z 1.75 5.25 centre 13.5 3.29002 edges 8 height_share 0.6667 touches outer,base
# cell 3: counterclockwise cell psi -0.0926024 error 0.0145326 r 5.5 z 6.75 extent_r 4.5 6.5 extent_z 6.25 9.75 centre 5.47122 7.60434 edges 31 height_share 0.25 touches inner
# extremes: positive psi 1.50823 error 0.0342142 r 11 z 5.25 negative psi -0.144282 error 0.0169573 r 13.5 z 3.25
# walls: e_iw 0.2 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 14291780 tc_elastic_share 0.00161484 graze_share 0 dissipated 2805355.904 e_set 0.91 e_energy 0.9101240212 e_collision 0.910145336
# contacts base: collisions 738224 tc_elastic_share 0.000509331 graze_share 0 dissipated 467933.3312 e_set 0.91 e_energy 0.9100430258 e_collision 0.9100458397
# contacts inner: collisions 300649 tc_elastic_share 0.00199568 graze_share 0 dissipated 214513.9072 e_set 0.2 e_energy 0.2070509728 e_collision 0.2015965461
# contacts outer: collisions 2555509 tc_elastic_share 0.0213069 graze_share 0.202737 dissipated 809958.3339 e_set 0.2 e_energy 0.2445019521 e_collision 0.2170455293
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.27111138 0.001223 0.45866033 0.002268 0.270727 0.001065 0.45863299 0.002263
2 4.75 0.36944006 0.001359 0.44244228 0.001789 0.36830915 0.001302 0.44243251 0.001796
3 5.25 0.412512 0.001709 0.49094673 0.002215 0.41372903 0.001581 0.49094365 0.00224
4 5.75 0.45649283 0.001281 0.52462602 0.002089 0.45597303 0.001051 0.52440605 0.002082
5 6.25 0.48608824 0.001992 0.55703421 0.00261 0.48479655 0.001615 0.55646266 0.002557
6 6.75 0.50828904 0.001535 0.57742278 0.002734 0.50671099 0.001455 0.5759189 0.002632
7 7.25 0.51748803 0.002099 0.59574497 0.001859 0.5184513 0.001787 0.5933425 0.001768
8 7.75 0.52719821 0.001781 0.59888159 0.003205 0.52772382 0.001586 0.59550562 0.003121
9 8.25 0.52984813 0.001963 0.59879884 0.002409 0.52972228 0.001621 0.59522499 0.00224
10 8.75 0.52697631 0.001709 0.60016948 0.002478 0.52703325 0.001233 0.59659628 0.00237
11 9.25 0.51796167 0.001822 0.58987938 0.002357 0.51781455 0.001393 0.58733944 0.002308
12 9.75 0.5013297 0.001514 0.57596142 0.002484 0.50292125 0.001342 0.57481595 0.00242
13 10.25 0.48173845 0.001598 0.55419433 0.002181 0.48158141 0.001329 0.55399237 0.002142
14 10.75 0.4592199 0.001299 0.53121704 0.001603 0.45882771 0.001094 0.53117558 0.001605
15 11.25 0.42574495 0.001321 0.50068523 0.001613 0.42641846 0.001051 0.50006294 0.001626
16 11.75 0.39408938 0.001316 0.47141765 0.001534 0.3927766 0.001092 0.4688047 0.001571
17 12.25 0.35080896 0.0008281 0.42725298 0.001261 0.35069689 0.000803 0.4239958 0.001314
18 12.75 0.31060551 0.0009058 0.38982632 0.00141 0.31014057 0.0008178 0.38576036 0.00147
19 13.25 0.25973609 0.0008123 0.34234772 0.0009574 0.25979212 0.0007278 0.34039309 0.0009948
20 13.75 0.19356192 0.0004337 0.38572406 0.0009891 0.19371989 0.0003668 0.38564752 0.0009809
21 14.25 nan nan nan nan nan nan nan nan
