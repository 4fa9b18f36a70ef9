# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.518903 strength_error 0.0164598 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.3146 flux_threshold 0.0652117
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0930137 error 0.0104595
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.326058 error 0.014421
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.518903 error 0.0164598 r 11 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.87723 6.10934 edges 321 height_share 1 touches inner,outer,base
# extremes: positive psi 0.518903 error 0.0164598 r 11 z 6.25 negative psi 0.0183388 error 0.00808184 r 4.5 z 1.75
# walls: e_iw 0.2 e_ow 0.4 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 575456 tc_elastic_share 0.00164913 graze_share 0 dissipated 370362.1835 e_set 0.91 e_energy 0.9100563614 e_collision 0.9101484214
# contacts base: collisions 140586 tc_elastic_share 0.000177827 graze_share 0 dissipated 154490.0923 e_set 0.91 e_energy 0.9100170614 e_collision 0.9100160044
# contacts inner: collisions 31621 tc_elastic_share 0.000221372 graze_share 0 dissipated 82413.58062 e_set 0.2 e_energy 0.2005465394 e_collision 0.2001770975
# contacts outer: collisions 1748466 tc_elastic_share 0.0281235 graze_share 0.884184 dissipated 322416.5954 e_set 0.4 e_energy 0.4168233074 e_collision 0.4168740741
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.0084011 0.01279 2.2284934 0.0244 0.99417969 0.01023 2.222578 0.02349
2 4.75 1.4267245 0.01459 2.2438988 0.02378 1.4072607 0.01284 2.2426324 0.02367
3 5.25 1.6188255 0.01969 2.3270656 0.02402 1.5977458 0.01439 2.3246634 0.02371
4 5.75 1.7212711 0.01645 2.4274022 0.02118 1.6877009 0.01155 2.4235115 0.02108
5 6.25 1.7445226 0.02083 2.5038765 0.02796 1.7428516 0.01337 2.5011402 0.02738
6 6.75 1.7995427 0.01812 2.5686823 0.0239 1.7811401 0.01023 2.5619486 0.02336
7 7.25 1.797334 0.01555 2.5959989 0.02462 1.7893473 0.00983 2.5900296 0.02396
8 7.75 1.820278 0.01597 2.5839358 0.02692 1.8047156 0.01053 2.5791816 0.02682
9 8.25 1.82097 0.01434 2.5976753 0.02139 1.8005283 0.01176 2.5947524 0.02123
10 8.75 1.7937282 0.01442 2.6050555 0.02336 1.7804693 0.01306 2.6022855 0.02297
11 9.25 1.794859 0.01409 2.6010138 0.02454 1.7853131 0.01045 2.5983904 0.0247
12 9.75 1.7621432 0.0119 2.5796424 0.02 1.7486784 0.00846 2.5778465 0.01956
13 10.25 1.7112651 0.01122 2.5263648 0.01859 1.7091733 0.007867 2.5256281 0.01826
14 10.75 1.6996233 0.009507 2.4930058 0.02012 1.6892597 0.007468 2.4927541 0.02009
15 11.25 1.6292746 0.01065 2.452167 0.02054 1.6125204 0.008959 2.4521097 0.02041
16 11.75 1.5591345 0.01131 2.3899712 0.0163 1.5534653 0.008908 2.3892617 0.01623
17 12.25 1.474577 0.01189 2.2860112 0.01854 1.4681148 0.008181 2.2842176 0.01875
18 12.75 1.3747896 0.008542 2.2034827 0.01539 1.3732267 0.005919 2.19954 0.01561
19 13.25 1.2574731 0.006546 2.1445352 0.01465 1.2626 0.00674 2.1393051 0.01485
20 13.75 1.1521488 0.007172 2.2478287 0.01303 1.1558568 0.004837 2.2448436 0.01299
21 14.25 nan nan nan nan nan nan nan nan
