# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: counterclockwise code 2 strength -1.0049 strength_error 0.0479952 order 0.982174 order_error 0.0169588 upflow_r 11.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 13 bulk_z 1.75 7.75 bulk_top 8.08355 flux_threshold 0.0755012
# inner wall: carries band_edge_r 5.5 rows 13 down 13 up 0 confidence 1 mean_down_flux 0.377506 error 0.0192767
# outer wall: free band_edge_r 12.5 rows 13 down 0 up 13 confidence 0 mean_down_flux -0.208761 error 0.03104
# cells: 2 roll 1 eddy 1 cell 0
# cell 1: counterclockwise roll psi -1.0049 error 0.0479952 r 9 z 5.25 extent_r 4.5 13.5 extent_z 1.75 13.75 centre 8.83719 5.64531 edges 399 height_share 1 touches inner,outer,base
# cell 2: clockwise eddy psi 0.133144 error 0.0230556 r 13.5 z 2.75 extent_r 13 13.5 extent_z 1.75 3.75 centre 13.326 2.54125 edges 8 height_share 0.3846 touches outer,base
# extremes: positive psi 0.133144 error 0.0230556 r 13.5 z 2.75 negative psi -1.0049 error 0.0479952 r 9 z 5.25
# walls: e_iw 0.8 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 13919139 tc_elastic_share 0.000866146 graze_share 0 dissipated 3501152.445 e_set 0.91 e_energy 0.9101005694 e_collision 0.9100779531
# contacts base: collisions 710804 tc_elastic_share 0.0132399 graze_share 0 dissipated 498170.779 e_set 0.91 e_energy 0.910043948 e_collision 0.9111915943
# contacts inner: collisions 225112 tc_elastic_share 0.00045755 graze_share 0 dissipated 93078.66187 e_set 0.8 e_energy 0.8001558279 e_collision 0.80009151
# contacts outer: collisions 687985 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.45854436 0.002341 0.585525 0.002157 0.45899498 0.001772 0.58104824 0.002323
2 4.75 0.49230366 0.001955 0.56848373 0.001947 0.49284283 0.001795 0.56584095 0.001976
3 5.25 0.4965337 0.001766 0.57420532 0.001808 0.49697352 0.00145 0.5712932 0.001972
4 5.75 0.51487584 0.002159 0.5870764 0.002465 0.51250911 0.001846 0.58519282 0.002582
5 6.25 0.52374874 0.002023 0.59923434 0.00252 0.52391457 0.001457 0.59815368 0.002523
6 6.75 0.53571903 0.002182 0.60662527 0.002502 0.53505608 0.001915 0.60593471 0.002559
7 7.25 0.53912316 0.001644 0.60958994 0.002243 0.53960422 0.001462 0.60930073 0.002244
8 7.75 0.54913255 0.001543 0.62085068 0.002824 0.54932949 0.001607 0.62068533 0.002836
9 8.25 0.55892067 0.00173 0.62884844 0.002576 0.55922841 0.001618 0.62876004 0.002571
10 8.75 0.56554211 0.00172 0.63219975 0.002175 0.56534752 0.001755 0.63219249 0.002174
11 9.25 0.56939574 0.001508 0.63751972 0.002305 0.56974346 0.001583 0.63748462 0.002287
12 9.75 0.57574564 0.001719 0.64136404 0.00238 0.5754864 0.001522 0.64116153 0.002342
13 10.25 0.58353705 0.001558 0.65016592 0.001924 0.5825448 0.00157 0.64965591 0.001893
14 10.75 0.58966572 0.001823 0.65537652 0.002373 0.58841245 0.001551 0.65472122 0.002323
15 11.25 0.59486932 0.001578 0.66187911 0.00253 0.59327877 0.001213 0.66090733 0.002494
16 11.75 0.60092731 0.001803 0.66280169 0.002396 0.60077951 0.001646 0.66176968 0.002352
17 12.25 0.60802584 0.001666 0.6747351 0.002363 0.60887375 0.001198 0.67385782 0.002314
18 12.75 0.61360956 0.001684 0.67938463 0.001582 0.61323487 0.001327 0.67898268 0.001547
19 13.25 0.62842699 0.00206 0.69518022 0.00255 0.62884085 0.001736 0.69493877 0.002526
20 13.75 0.63942847 0.002447 0.72531022 0.002244 0.63891271 0.002054 0.72522061 0.002256
21 14.25 nan nan nan nan nan nan nan nan
