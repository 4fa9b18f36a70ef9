# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.375358 strength_error 0.0182839 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.41832 flux_threshold 0.032924
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.101134 error 0.00778897
# outer wall: carries band_edge_r 12.5 rows 14 down 13 up 1 confidence 1 mean_down_flux 0.16462 error 0.0136563
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.375358 error 0.0182839 r 9.5 z 6.75 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.35171 6.1645 edges 313 height_share 1 touches inner,outer,base
# extremes: positive psi 0.375358 error 0.0182839 r 9.5 z 6.75 negative psi 0.0139436 error 0.00749311 r 4.5 z 1.75
# walls: e_iw 1 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 577722 tc_elastic_share 0.000578133 graze_share 0 dissipated 424015.1882 e_set 0.91 e_energy 0.9100332229 e_collision 0.9100520319
# contacts base: collisions 136414 tc_elastic_share 0.000102629 graze_share 0 dissipated 160277.6635 e_set 0.91 e_energy 0.910011576 e_collision 0.9100092366
# contacts inner: collisions 28162 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 686938 tc_elastic_share 0.0075451 graze_share 0.748216 dissipated 315349.6142 e_set 0.6 e_energy 0.6023386649 e_collision 0.6030180389
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.1964931 0.01904 3.003612 0.039 2.1886709 0.01831 2.9912489 0.03797
2 4.75 2.1837634 0.02053 2.9082594 0.03881 2.1890985 0.01851 2.8987451 0.03737
3 5.25 2.1831612 0.0212 2.8863459 0.0253 2.1944784 0.01863 2.8752423 0.02392
4 5.75 2.1721122 0.02035 2.8558625 0.0266 2.1668944 0.01669 2.8490023 0.02675
5 6.25 2.1726769 0.01949 2.8657274 0.02866 2.1734655 0.01481 2.859282 0.02786
6 6.75 2.1683288 0.02314 2.8252454 0.02912 2.1565837 0.0172 2.8219738 0.02909
7 7.25 2.1327822 0.01771 2.796393 0.0289 2.1347311 0.01565 2.7938381 0.02856
8 7.75 2.114821 0.02112 2.8167133 0.02681 2.1110294 0.01367 2.8144078 0.02685
9 8.25 2.0755944 0.01682 2.7988396 0.02386 2.0753748 0.01376 2.7981731 0.02344
10 8.75 2.0665337 0.01476 2.7549945 0.01874 2.0501214 0.009654 2.7547322 0.01877
11 9.25 2.0241602 0.01088 2.7523003 0.02384 2.0125047 0.009048 2.7521837 0.02393
12 9.75 1.9824317 0.01391 2.6694328 0.01759 1.9686015 0.01211 2.6693961 0.01773
13 10.25 1.9579764 0.0133 2.6556587 0.01874 1.9447293 0.01034 2.6555236 0.01868
14 10.75 1.9057542 0.01283 2.6473733 0.0214 1.9048526 0.009047 2.6472871 0.02122
15 11.25 1.8720429 0.009575 2.611199 0.01856 1.8691684 0.00886 2.6110342 0.01849
16 11.75 1.8023317 0.01036 2.5594763 0.02303 1.7982817 0.009507 2.5585477 0.02323
17 12.25 1.7313679 0.009569 2.4897556 0.01719 1.7232956 0.008047 2.4879524 0.01744
18 12.75 1.6604785 0.01022 2.4283127 0.01644 1.6561072 0.007107 2.4252115 0.01655
19 13.25 1.5846015 0.009571 2.4605797 0.01562 1.5819367 0.007463 2.4586895 0.0158
20 13.75 1.5151566 0.008618 2.5685354 0.01344 1.5185356 0.007444 2.5679818 0.01348
21 14.25 nan nan nan nan nan nan nan nan
