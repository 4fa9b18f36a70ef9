# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 602
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 300000 blocks: 20 samples_per_block: 15000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 30
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.248 bulk_rows 13 bulk_z 1.25 7.25 bulk_top 7.5798 flux_threshold 0
# inner wall: free band_edge_r 5.5 rows 13 down 0 up 13 confidence 0 mean_down_flux -0.037409 error 0.00155635
# outer wall: free band_edge_r 12.5 rows 13 down 1 up 12 confidence 0 mean_down_flux -0.0164014 error 0.00267123
# cells: 3 roll 0 eddy 1 cell 2
# cell 1: counterclockwise cell psi -0.0466818 error 0.00230637 r 13.5 z 3.75 extent_r 12.5 13.5 extent_z 1.75 8.75 centre 13.0795 4.80537 edges 39 height_share 0.9231 touches outer,base
# cell 2: clockwise cell psi 0.0608996 error 0.00368945 r 9 z 5.25 extent_r 4.5 11.5 extent_z 1.25 9.75 centre 7.87692 5.67373 edges 262 height_share 1 touches inner,base
# cell 3: clockwise eddy psi 0.0140394 error 0.00244756 r 13 z 1.25 extent_r 13 13 extent_z 1.25 1.25 centre 13 1.25 edges 1 height_share 0.07692 touches outer,base
# extremes: positive psi 0.0608996 error 0.00368945 r 9 z 5.25 negative psi -0.0466818 error 0.00230637 r 13.5 z 3.75
# walls: e_iw 0.62 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.908276
# contacts grains: collisions 13282778 tc_elastic_share 0.000231202 graze_share 0 dissipated 13268270.87 e_set 0.91 e_energy 0.9100231295 e_collision 0.9100208081
# contacts base: collisions 4202747 tc_elastic_share 0.188609 graze_share 0.00142026 dissipated 2631834.569 e_set 0.91 e_energy 0.9100117915 e_collision 0.9269748507
# contacts inner: collisions 582590 tc_elastic_share 0.00012187 graze_share 0 dissipated 678777.5377 e_set 0.62 e_energy 0.6200590234 e_collision 0.6200463104
# contacts outer: collisions 3065723 tc_elastic_share 0.000833619 graze_share 0.249895 dissipated 1605218.761 e_set 0.79 e_energy 0.7901422187 e_collision 0.7901750599
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.81916708 0.001773 1.5243674 0.003746 0.81880505 0.001675 1.5220309 0.003724
2 4.75 0.90440246 0.002356 1.4651867 0.003139 0.90433209 0.001957 1.4649848 0.00313
3 5.25 0.94448962 0.002538 1.4549743 0.003297 0.94467393 0.002024 1.4549596 0.003296
4 5.75 0.97447418 0.00271 1.4794091 0.003814 0.97577471 0.001607 1.4793955 0.00381
5 6.25 0.99879678 0.002397 1.5054436 0.002682 0.9978055 0.001897 1.5054295 0.002679
6 6.75 1.0149565 0.002317 1.5215243 0.003047 1.0149978 0.001956 1.521514 0.003047
7 7.25 1.0252708 0.002474 1.5275517 0.002907 1.0249661 0.001517 1.5275474 0.002906
8 7.75 1.0311563 0.00169 1.5384347 0.002774 1.0321843 0.001202 1.5384317 0.002774
9 8.25 1.0364071 0.001878 1.5413685 0.003474 1.0360784 0.001358 1.5413579 0.003483
10 8.75 1.0389653 0.001514 1.5448855 0.00281 1.0381115 0.001163 1.5448781 0.002811
11 9.25 1.0381058 0.00146 1.5470505 0.002999 1.0362187 0.001316 1.5470493 0.002995
12 9.75 1.0327552 0.0009464 1.5392267 0.002991 1.0322835 0.0008772 1.5392091 0.002993
13 10.25 1.0234692 0.001369 1.5351357 0.002315 1.0241402 0.001118 1.535087 0.002317
14 10.75 1.0179217 0.001283 1.5295151 0.002626 1.0187864 0.00133 1.5294267 0.002636
15 11.25 1.0073762 0.001434 1.5187112 0.002235 1.0079552 0.00137 1.5185318 0.00226
16 11.75 0.99728461 0.001433 1.5036722 0.002996 0.99713596 0.001024 1.5034478 0.002995
17 12.25 0.98392519 0.001636 1.4941274 0.003108 0.98300794 0.001402 1.4938696 0.003117
18 12.75 0.97044973 0.00161 1.4887028 0.003171 0.9701885 0.001235 1.4885557 0.003173
19 13.25 0.96087337 0.00134 1.5254103 0.002084 0.95960943 0.001278 1.5253876 0.002088
20 13.75 0.94429319 0.001363 1.6232973 0.003327 0.9439551 0.00115 1.6228769 0.003329
21 14.25 nan nan nan nan nan nan nan nan
