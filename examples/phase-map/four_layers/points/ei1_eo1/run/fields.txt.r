# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.553316 order_error 0.0961347 upflow_r 12.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 13 bulk_z 1.75 7.75 bulk_top 8.16636 flux_threshold 0.0161972
# inner wall: carries band_edge_r 5.5 rows 13 down 11 up 2 confidence 1 mean_down_flux 0.0809861 error 0.0129042
# outer wall: undecided band_edge_r 12.5 rows 13 down 7 up 6 confidence 0.54925 mean_down_flux 0.00113008 error 0.0341314
# cells: 2 roll 1 eddy 0 cell 1
# cell 1: counterclockwise roll psi -0.273084 error 0.0327589 r 10 z 7.25 extent_r 4.5 13.5 extent_z 1.75 13.25 centre 9.28004 6.28151 edges 261 height_share 1 touches inner,outer,base
# cell 2: clockwise cell psi 0.187304 error 0.0333731 r 13 z 3.25 extent_r 12 13.5 extent_z 1.75 4.75 centre 12.9735 2.80419 edges 19 height_share 0.5385 touches outer,base
# extremes: positive psi 0.187304 error 0.0333731 r 13 z 3.25 negative psi -0.273084 error 0.0327589 r 10 z 7.25
# walls: e_iw 1 e_ow 1 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 13849844 tc_elastic_share 0.000854306 graze_share 0 dissipated 3569530.115 e_set 0.91 e_energy 0.9100969032 e_collision 0.9100768875
# contacts base: collisions 697772 tc_elastic_share 0.000422774 graze_share 0 dissipated 501593.6256 e_set 0.91 e_energy 0.9100402957 e_collision 0.9100380497
# contacts inner: collisions 192473 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 704325 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.60458371 0.002836 0.6942396 0.003936 0.6035104 0.00247 0.69336295 0.003977
2 4.75 0.59102597 0.003193 0.66812201 0.0038 0.59751856 0.002353 0.6680029 0.003809
3 5.25 0.58941668 0.001819 0.65635789 0.003008 0.58989723 0.001841 0.65626322 0.003027
4 5.75 0.58773315 0.002572 0.65789543 0.002981 0.58724411 0.00219 0.65789109 0.002979
5 6.25 0.581541 0.00253 0.65098942 0.002565 0.58196485 0.002042 0.65097423 0.002564
6 6.75 0.5787051 0.002281 0.64647512 0.002273 0.57890212 0.002025 0.6464562 0.002305
7 7.25 0.58097423 0.001975 0.64608656 0.002548 0.58022712 0.001568 0.64604875 0.002563
8 7.75 0.5813475 0.001599 0.64412716 0.002671 0.58058328 0.001352 0.64410662 0.002689
9 8.25 0.58173604 0.001583 0.64681949 0.002692 0.58122605 0.001203 0.64679553 0.002706
10 8.75 0.58204283 0.002 0.64550748 0.002165 0.58133483 0.001893 0.64549497 0.002176
11 9.25 0.5809098 0.002134 0.65130042 0.00211 0.5818691 0.001402 0.65128752 0.002104
12 9.75 0.58299666 0.001617 0.6507498 0.002102 0.58348097 0.001413 0.65072598 0.002092
13 10.25 0.5852294 0.001471 0.65542045 0.002128 0.58611295 0.001419 0.65537093 0.002115
14 10.75 0.58919408 0.001496 0.65431418 0.002116 0.58943992 0.001325 0.6541872 0.002086
15 11.25 0.59272317 0.001811 0.66085516 0.001907 0.59327342 0.001475 0.66069035 0.00188
16 11.75 0.59719235 0.001389 0.66113841 0.002208 0.59720437 0.001226 0.66094274 0.002174
17 12.25 0.60537422 0.002089 0.66896463 0.001783 0.60704063 0.001846 0.66879696 0.001753
18 12.75 0.6091816 0.001668 0.67606587 0.002557 0.60968569 0.001561 0.67604327 0.002546
19 13.25 0.62543792 0.001749 0.69636645 0.002162 0.62611346 0.001701 0.69634486 0.002156
20 13.75 0.63336222 0.001909 0.72201516 0.002348 0.63412802 0.001453 0.72176043 0.002384
21 14.25 nan nan nan nan nan nan nan nan
