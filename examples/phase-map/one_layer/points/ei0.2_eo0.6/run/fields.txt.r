# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.0036962 order_error 0.0227195 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.36183 flux_threshold 0.0155333
# inner wall: undecided band_edge_r 5.5 rows 14 down 0 up 14 confidence 0.00475 mean_down_flux -0.0156625 error 0.0122243
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.0776666 error 0.0129056
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.13115 error 0.0177865 r 11 z 7.25 extent_r 4.5 13.5 extent_z 2.75 9.75 centre 10.622 6.89359 edges 169 height_share 0.8571 touches inner,outer,base
# extremes: positive psi 0.13115 error 0.0177865 r 11 z 7.25 negative psi -0.00923414 error 0.0151882 r 7.5 z 2.25
# walls: e_iw 0.2 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 575908 tc_elastic_share 0.000654618 graze_share 0 dissipated 394891.3691 e_set 0.91 e_energy 0.9100307322 e_collision 0.9100589157
# contacts base: collisions 138643 tc_elastic_share 7.93405e-05 graze_share 0 dissipated 157059.512 e_set 0.91 e_energy 0.9100037699 e_collision 0.9100071406
# contacts inner: collisions 36431 tc_elastic_share 0.00032939 graze_share 0 dissipated 95826.74645 e_set 0.2 e_energy 0.2008670842 e_collision 0.2002635118
# contacts outer: collisions 779639 tc_elastic_share 0.00852973 graze_share 0.795041 dissipated 268254.1461 e_set 0.6 e_energy 0.6029329082 e_collision 0.6034118928
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.0165302 0.01076 2.2371272 0.02484 1.0182834 0.008023 2.2359166 0.02432
2 4.75 1.3999214 0.01545 2.2004928 0.02527 1.4089754 0.01135 2.200318 0.02515
3 5.25 1.5421568 0.01692 2.2459999 0.02387 1.5562934 0.01574 2.2452142 0.02412
4 5.75 1.6560779 0.01896 2.3930019 0.02562 1.6662502 0.01469 2.392205 0.02566
5 6.25 1.748231 0.01673 2.4909845 0.02206 1.7587622 0.01162 2.4908895 0.02143
6 6.75 1.7866474 0.01615 2.5413918 0.02145 1.8040106 0.01682 2.5412863 0.02106
7 7.25 1.8447801 0.01464 2.5779612 0.02784 1.8436516 0.01239 2.5772681 0.028
8 7.75 1.8645917 0.01227 2.5745071 0.02585 1.8597484 0.01074 2.5741327 0.02556
9 8.25 1.8705346 0.01256 2.5930421 0.02058 1.8684666 0.0125 2.5928856 0.02053
10 8.75 1.8638891 0.01277 2.5850854 0.021 1.8681566 0.013 2.5848622 0.02075
11 9.25 1.8598429 0.01705 2.5933887 0.02849 1.8694396 0.01145 2.5928658 0.02835
12 9.75 1.8331677 0.0155 2.589391 0.02429 1.8473021 0.01022 2.5883979 0.0241
13 10.25 1.8322692 0.01208 2.5681359 0.0202 1.8496724 0.0109 2.567354 0.0197
14 10.75 1.8102717 0.01267 2.5677 0.01851 1.8116402 0.01145 2.567142 0.01839
15 11.25 1.7707313 0.01566 2.5176844 0.01891 1.773036 0.01202 2.5176466 0.01888
16 11.75 1.7104451 0.01161 2.4926769 0.0196 1.7221763 0.009673 2.4925674 0.01968
17 12.25 1.64271 0.01024 2.4423164 0.01871 1.6535281 0.009528 2.4416811 0.01863
18 12.75 1.5725356 0.008462 2.3613671 0.01784 1.5813518 0.006117 2.3606447 0.01796
19 13.25 1.5325279 0.007373 2.3820518 0.01266 1.5345385 0.007881 2.3812543 0.01259
20 13.75 1.4856743 0.01114 2.5555611 0.01234 1.4915045 0.00878 2.5554211 0.01229
21 14.25 nan nan nan nan nan nan nan nan
