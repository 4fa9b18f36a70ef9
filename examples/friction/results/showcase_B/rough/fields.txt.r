# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 155
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 75000 blocks: 150 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 5 block_duration 1
# rolls: double code 3 strength 0.0926336 strength_error 0.00523703 order 0.282477 order_error 0.0119973 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 8 bulk_z 1.75 5.25 bulk_top 5.65687 flux_threshold 0.0335108
# inner wall: carries band_edge_r 5.5 rows 8 down 8 up 0 confidence 1 mean_down_flux 0.0659632 error 0.00348786
# outer wall: carries band_edge_r 12.5 rows 8 down 8 up 0 confidence 1 mean_down_flux 0.167554 error 0.00492872
# cells: 4 roll 2 eddy 0 cell 2
# cell 1: clockwise roll psi 0.542099 error 0.00808538 r 11 z 3.75 extent_r 8 13 extent_z 1.75 9.75 centre 10.579 3.90243 edges 154 height_share 1 touches outer,base
# cell 2: counterclockwise cell psi -0.171868 error 0.00351199 r 13.5 z 5.25 extent_r 13 13.5 extent_z 1.75 8.25 centre 13.4579 4.63514 edges 18 height_share 1 touches outer,base
# cell 3: counterclockwise roll psi -0.0926336 error 0.00523703 r 6 z 4.25 extent_r 4.5 7.5 extent_z 1.75 7.75 centre 6.03821 4.02723 edges 68 height_share 1 touches inner,base
# cell 4: clockwise cell psi 0.00956024 error 0.00183054 r 4.5 z 6.25 extent_r 4.5 4.5 extent_z 5.75 7.75 centre 4.5 6.47395 edges 5 height_share 0 touches inner
# extremes: positive psi 0.542099 error 0.00808538 r 11 z 3.75 negative psi -0.171868 error 0.00351199 r 13.5 z 5.25
# walls: e_iw 0.2 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 85932755 tc_elastic_share 0.00163037 graze_share 0 dissipated 17715774.8 e_set 0.91 e_energy 0.9101473339 e_collision 0.9101467331
# contacts base: collisions 4296475 tc_elastic_share 0.00296708 graze_share 0 dissipated 2937103.839 e_set 0.91 e_energy 0.9100377996 e_collision 0.9102670375
# contacts inner: collisions 1696503 tc_elastic_share 0.00282581 graze_share 0 dissipated 601602.6745 e_set 0.2 e_energy 0.2097656843 e_collision 0.2022606503
# contacts outer: collisions 11115721 tc_elastic_share 0.0126832 graze_share 0.0951084 dissipated 2437790.472 e_set 0.2 e_energy 0.2372490468 e_collision 0.2101465394
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.083564418 0.0001432 0.17644104 0.0003052 0.083443536 0.0001256 0.17643523 0.0003053
2 4.75 0.11175072 0.0001887 0.16555662 0.0003251 0.11181447 0.0001582 0.16543327 0.0003292
3 5.25 0.12823609 0.0002695 0.18111505 0.0004196 0.12814999 0.0002209 0.18097263 0.0004222
4 5.75 0.13670012 0.0002244 0.18881547 0.0003129 0.13668348 0.0001712 0.18879234 0.0003132
5 6.25 0.14569457 0.0002361 0.19727025 0.0003684 0.1454998 0.0001891 0.19726649 0.0003669
6 6.75 0.1497604 0.0002162 0.20153338 0.0003453 0.14973188 0.0001742 0.20143757 0.0003412
7 7.25 0.15337431 0.000246 0.20500025 0.0003401 0.15328952 0.000199 0.20477027 0.0003352
8 7.75 0.1551609 0.0002126 0.20683569 0.0003738 0.15501919 0.0001922 0.20642928 0.0003671
9 8.25 0.1554983 0.0002107 0.20767214 0.0003472 0.15555435 0.0001791 0.20720405 0.0003382
10 8.75 0.15510489 0.0002343 0.20673975 0.0003296 0.15517399 0.0001973 0.20623807 0.000319
11 9.25 0.15376221 0.0002002 0.20564905 0.0003 0.15380403 0.0001621 0.20526846 0.0002959
12 9.75 0.15159856 0.0001997 0.20315539 0.0003117 0.15152639 0.0001611 0.20289566 0.0003055
13 10.25 0.14807688 0.0001903 0.20059631 0.0002881 0.14779568 0.0001671 0.20050989 0.0002852
14 10.75 0.14260583 0.0002074 0.19400511 0.0002999 0.14270111 0.0001642 0.19400118 0.0002994
15 11.25 0.13538871 0.0001497 0.18821596 0.0002767 0.13516163 0.0001358 0.18815336 0.0002786
16 11.75 0.12782896 0.0001603 0.17823379 0.0002583 0.127817 0.0001369 0.17794355 0.0002609
17 12.25 0.1151722 0.0001098 0.16778715 0.0002064 0.11513429 9.913e-05 0.16726659 0.0002091
18 12.75 0.10517786 0.0001506 0.15622793 0.0002337 0.10505545 0.0001238 0.15566453 0.0002371
19 13.25 0.087030204 8.337e-05 0.14247983 0.0001547 0.087029268 7.613e-05 0.14213078 0.0001557
20 13.75 0.065221568 8.037e-05 0.16700264 0.0001896 0.065207505 7.155e-05 0.16693716 0.0001888
21 14.25 nan nan nan nan nan nan nan nan
