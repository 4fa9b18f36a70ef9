# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 1.01433 strength_error 0.0193944 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.30429 flux_threshold 0.136015
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.173948 error 0.0063192
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.680077 error 0.0131102
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 1.01433 error 0.0193944 r 11.5 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.99882 6.16956 edges 322 height_share 1 touches inner,outer,base
# extremes: positive psi 1.01433 error 0.0193944 r 11.5 z 6.25 negative psi 0.0139358 error 0.00691162 r 4.5 z 1.75
# walls: e_iw 0.8 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 606181 tc_elastic_share 0.0055561 graze_share 0 dissipated 388400.2116 e_set 0.91 e_energy 0.9101561255 e_collision 0.9105000487
# contacts base: collisions 141308 tc_elastic_share 0.000240609 graze_share 0 dissipated 153795.8338 e_set 0.91 e_energy 0.91002215 e_collision 0.9100216548
# contacts inner: collisions 22648 tc_elastic_share 8.8308e-05 graze_share 0 dissipated 28556.91812 e_set 0.8 e_energy 0.8000479445 e_collision 0.8000176616
# contacts outer: collisions 4882936 tc_elastic_share 0.091852 graze_share 0.93549 dissipated 362052.6456 e_set 0.2 e_energy 0.3039735521 e_collision 0.273481568
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.8779463 0.02163 2.7014751 0.03453 1.8728558 0.01678 2.6723508 0.03238
2 4.75 1.9252082 0.02355 2.6894891 0.03379 1.9256208 0.01804 2.6579546 0.03163
3 5.25 1.9418911 0.01934 2.6335209 0.02724 1.9380666 0.01537 2.5991881 0.02597
4 5.75 1.9612642 0.02424 2.6312156 0.03492 1.9587566 0.01654 2.6029378 0.03209
5 6.25 1.9506685 0.01801 2.721105 0.02839 1.9382954 0.01312 2.6856601 0.02669
6 6.75 1.9882947 0.01693 2.6698753 0.02251 1.9715828 0.01368 2.636022 0.02053
7 7.25 1.9718269 0.02024 2.689817 0.02444 1.961309 0.01407 2.6601251 0.024
8 7.75 1.9733903 0.01903 2.6192022 0.02696 1.9621535 0.01408 2.6007732 0.02735
9 8.25 1.9364329 0.02035 2.6507667 0.02406 1.9208957 0.01363 2.6343298 0.0231
10 8.75 1.8935342 0.01379 2.5726074 0.02856 1.892624 0.01123 2.562339 0.02735
11 9.25 1.8724587 0.01474 2.6060432 0.02233 1.8464787 0.01061 2.5999259 0.02223
12 9.75 1.8298349 0.01138 2.5677309 0.01902 1.798313 0.01198 2.564202 0.01865
13 10.25 1.7618302 0.01113 2.5720825 0.0254 1.7548674 0.01094 2.569097 0.0252
14 10.75 1.6897812 0.01203 2.5128341 0.01688 1.6828319 0.008079 2.5122231 0.01675
15 11.25 1.6489099 0.01245 2.4201513 0.01849 1.6378068 0.009213 2.4200019 0.01847
16 11.75 1.5560835 0.01001 2.3778368 0.01884 1.5508229 0.007496 2.3763903 0.01904
17 12.25 1.4607594 0.009 2.2926824 0.01574 1.4524456 0.005959 2.2861965 0.01581
18 12.75 1.3447555 0.008868 2.138035 0.01391 1.3368869 0.00686 2.1245832 0.01428
19 13.25 1.2247902 0.007149 2.0106287 0.01331 1.2310808 0.005103 1.9965176 0.01317
20 13.75 0.9551759 0.005964 2.0500177 0.01035 0.95673863 0.00493 2.0426855 0.01025
21 14.25 nan nan nan nan nan nan nan nan
