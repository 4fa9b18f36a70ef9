# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.590959 strength_error 0.0214388 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.30001 flux_threshold 0.0686329
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.154362 error 0.00714967
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.343165 error 0.0166753
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.590959 error 0.0214388 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.6056 6.11882 edges 322 height_share 1 touches inner,outer,base
# extremes: positive psi 0.590959 error 0.0214388 r 11 z 6.25 negative psi 0.0202054 error 0.00679245 r 4.5 z 1.75
# walls: e_iw 0.4 e_ow 0.4 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 583388 tc_elastic_share 0.00150157 graze_share 0 dissipated 375196.5696 e_set 0.91 e_energy 0.9100499661 e_collision 0.9101351416
# contacts base: collisions 141009 tc_elastic_share 0.000148927 graze_share 0 dissipated 154008.8663 e_set 0.91 e_energy 0.9100118013 e_collision 0.9100134034
# contacts inner: collisions 28231 tc_elastic_share 0.00017711 graze_share 0 dissipated 72414.71356 e_set 0.4 e_energy 0.4000735002 e_collision 0.4001062662
# contacts outer: collisions 1733921 tc_elastic_share 0.026926 graze_share 0.88196 dissipated 326873.5188 e_set 0.4 e_energy 0.4162895239 e_collision 0.4161556051
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.2328318 0.01521 2.33929 0.02881 1.2375343 0.0127 2.3209041 0.02846
2 4.75 1.4516084 0.01533 2.3440791 0.02498 1.4604048 0.01313 2.3344223 0.02403
3 5.25 1.61486 0.01746 2.3429255 0.02791 1.5970538 0.01548 2.3336324 0.02697
4 5.75 1.6857461 0.01641 2.396576 0.02506 1.6743615 0.01351 2.3908948 0.02428
5 6.25 1.7655107 0.01666 2.4613582 0.02504 1.752449 0.01384 2.4533875 0.02482
6 6.75 1.8220566 0.01993 2.5222248 0.02051 1.8097667 0.01573 2.5164795 0.02024
7 7.25 1.8335138 0.01311 2.5281493 0.02154 1.8246178 0.009412 2.5221056 0.02016
8 7.75 1.8226215 0.01733 2.5376226 0.02811 1.8077311 0.0149 2.5335031 0.02789
9 8.25 1.7842805 0.01649 2.5635195 0.01639 1.798595 0.01163 2.5582177 0.01663
10 8.75 1.8097288 0.01609 2.5495809 0.02343 1.8062474 0.01363 2.5463891 0.02298
11 9.25 1.7875574 0.0116 2.5407738 0.02096 1.7836981 0.01076 2.5388354 0.02096
12 9.75 1.7788416 0.01298 2.4909736 0.02253 1.7648355 0.009836 2.4897627 0.02226
13 10.25 1.7175437 0.01235 2.4754981 0.02536 1.7108244 0.008445 2.4753525 0.02541
14 10.75 1.6594983 0.01569 2.4296617 0.02069 1.6534847 0.01139 2.4295459 0.0207
15 11.25 1.6038046 0.01399 2.3763463 0.02193 1.6044553 0.01099 2.3758991 0.02204
16 11.75 1.5417329 0.01195 2.3351475 0.01939 1.5380108 0.01009 2.3338996 0.01936
17 12.25 1.4552803 0.008669 2.2655708 0.01495 1.4538724 0.007133 2.2627777 0.01489
18 12.75 1.3724244 0.007415 2.1843978 0.01257 1.3684023 0.005818 2.1806885 0.01237
19 13.25 1.2476228 0.007035 2.1014111 0.01095 1.2565797 0.006076 2.0952536 0.01134
20 13.75 1.138423 0.006325 2.1919794 0.01396 1.1425742 0.006412 2.1891533 0.01397
21 14.25 nan nan nan nan nan nan nan nan
