# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: unclear code 0 strength 0 strength_error 0 order 1 order_error 0 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.6222 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 14 down 5 up 9 confidence 0.4585 mean_down_flux -0.00127254 error 0.00467543
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0357543 error 0.00551713
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: counterclockwise cell psi -0.0640576 error 0.0116509 r 11.5 z 5.75 extent_r 7.5 13.5 extent_z 2.75 9.75 centre 11.0834 6.94305 edges 134 height_share 0.8571 touches outer,base
# extremes: positive psi 0.00878662 error 0.00601786 r 5.5 z 3.25 negative psi -0.0640576 error 0.0116509 r 11.5 z 5.75
# walls: e_iw 0.8 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 2200355 tc_elastic_share 0.0001677 graze_share 0 dissipated 2271659.706 e_set 0.91 e_energy 0.9100182767 e_collision 0.910015093
# contacts base: collisions 499812 tc_elastic_share 0.00732275 graze_share 0 dissipated 714924.4988 e_set 0.91 e_energy 0.9100088479 e_collision 0.9106590478
# contacts inner: collisions 168041 tc_elastic_share 2.97546e-05 graze_share 0 dissipated 311925.8627 e_set 0.8 e_energy 0.8000118656 e_collision 0.8000059509
# contacts outer: collisions 574290 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.4979711 0.01409 3.4814138 0.01963 2.4897783 0.01034 3.481367 0.01968
2 4.75 2.5960803 0.01782 3.4132214 0.02034 2.5906887 0.01346 3.4131728 0.02016
3 5.25 2.643898 0.01492 3.3902696 0.01506 2.6407942 0.01156 3.3901192 0.01502
4 5.75 2.6955584 0.01361 3.4042882 0.01934 2.6913757 0.01238 3.4041149 0.01935
5 6.25 2.7317758 0.01498 3.4327119 0.0221 2.7285564 0.01349 3.4325569 0.02206
6 6.75 2.7585743 0.01193 3.4414713 0.01896 2.7554807 0.01112 3.441408 0.01882
7 7.25 2.7954988 0.0118 3.4355471 0.01529 2.7842973 0.0104 3.4355277 0.01521
8 7.75 2.7998363 0.01211 3.4791265 0.01313 2.7994495 0.01167 3.4790973 0.01326
9 8.25 2.823978 0.01241 3.5026829 0.014 2.8204521 0.01293 3.5026652 0.01394
10 8.75 2.8411491 0.01186 3.5002438 0.01533 2.8397285 0.01132 3.5001772 0.01526
11 9.25 2.8467793 0.01232 3.4974145 0.01488 2.8428498 0.01053 3.4972986 0.01488
12 9.75 2.8620318 0.01201 3.5339235 0.0147 2.8590401 0.009258 3.5336835 0.01459
13 10.25 2.8687118 0.01012 3.5290994 0.01507 2.8711059 0.007839 3.529007 0.01511
14 10.75 2.8800157 0.009636 3.5467985 0.01309 2.8830393 0.009684 3.5467411 0.01304
15 11.25 2.8950229 0.008439 3.540734 0.01223 2.8911218 0.008305 3.5407024 0.01221
16 11.75 2.8983754 0.008931 3.5632048 0.01468 2.8981529 0.007375 3.563007 0.01474
17 12.25 2.9239776 0.01075 3.5743898 0.01644 2.9191261 0.008054 3.5742567 0.01641
18 12.75 2.9395118 0.01037 3.6146379 0.01335 2.9249716 0.009872 3.6146049 0.01337
19 13.25 2.9474559 0.01122 3.6635053 0.01332 2.9417282 0.009638 3.6634668 0.01333
20 13.75 2.9353285 0.0118 3.741613 0.01429 2.9406661 0.01036 3.7409642 0.01433
21 14.25 nan nan nan nan nan nan nan nan
