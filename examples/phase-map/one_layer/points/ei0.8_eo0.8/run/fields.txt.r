# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0.0410883 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.49701 flux_threshold 0.00247605
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0.00025 mean_down_flux -0.0231033 error 0.00677544
# outer wall: undecided band_edge_r 12.5 rows 14 down 10 up 4 confidence 0.82325 mean_down_flux 0.0123802 error 0.0119737
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.109945 error 0.0190075 r 9.5 z 4.25 extent_r 5 11.5 extent_z 3.75 9.75 centre 8.122 6.81008 edges 113 height_share 0.7143 touches inner
# extremes: positive psi 0.109945 error 0.0190075 r 9.5 z 4.25 negative psi -0.0222584 error 0.0124052 r 13.5 z 3.75
# walls: e_iw 0.8 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 570821 tc_elastic_share 0.000240005 graze_share 0 dissipated 467726.2021 e_set 0.91 e_energy 0.9100203206 e_collision 0.9100216005
# contacts base: collisions 135683 tc_elastic_share 0.0236212 graze_share 0 dissipated 165755.3969 e_set 0.91 e_energy 0.9100057957 e_collision 0.9121259111
# contacts inner: collisions 34058 tc_elastic_share 2.93617e-05 graze_share 0 dissipated 48929.42985 e_set 0.8 e_energy 0.8000027548 e_collision 0.8000058723
# contacts outer: collisions 287844 tc_elastic_share 0.00140285 graze_share 0.484895 dissipated 198790.5677 e_set 0.8 e_energy 0.8001841168 e_collision 0.8002805692
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.0461861 0.02475 3.0070356 0.03768 2.0420788 0.02161 3.0060122 0.03778
2 4.75 2.1319914 0.02432 2.9277198 0.03597 2.1273959 0.02062 2.9272113 0.03558
3 5.25 2.1766403 0.01967 2.8589169 0.02416 2.1629571 0.01696 2.8588536 0.02378
4 5.75 2.2030372 0.02018 2.8396032 0.0225 2.196228 0.01785 2.8394974 0.02224
5 6.25 2.1986095 0.01472 2.8854669 0.02534 2.2044221 0.01383 2.8842868 0.02477
6 6.75 2.2202247 0.01759 2.892303 0.02625 2.223742 0.01547 2.8910766 0.02524
7 7.25 2.2485303 0.02352 2.924772 0.02842 2.2370095 0.01713 2.9244835 0.0287
8 7.75 2.2545295 0.02479 2.8993877 0.02295 2.2453442 0.02017 2.8993348 0.02299
9 8.25 2.2313693 0.02012 2.9005871 0.02383 2.2395466 0.01755 2.9004501 0.02354
10 8.75 2.2347095 0.01775 2.9342789 0.02432 2.2298512 0.01451 2.9340992 0.02425
11 9.25 2.2305344 0.01697 2.8954748 0.02679 2.2257 0.01417 2.895146 0.02667
12 9.75 2.2170949 0.01843 2.8657381 0.02486 2.1974886 0.01342 2.8655642 0.02461
13 10.25 2.195612 0.01377 2.865678 0.02132 2.1831442 0.01059 2.865417 0.02148
14 10.75 2.1690678 0.01506 2.9053816 0.01802 2.1666875 0.01123 2.9050797 0.01806
15 11.25 2.1805984 0.01333 2.8439338 0.01943 2.1799875 0.008931 2.8437209 0.01953
16 11.75 2.1636191 0.01113 2.8254256 0.01555 2.151576 0.01135 2.8251908 0.01568
17 12.25 2.1194475 0.01405 2.834942 0.02137 2.1152672 0.009916 2.8348681 0.02121
18 12.75 2.0991178 0.01489 2.8271454 0.01987 2.0909044 0.01064 2.8269959 0.01982
19 13.25 2.076468 0.011 2.8875727 0.01805 2.0684594 0.01054 2.8870482 0.018
20 13.75 2.0538101 0.01549 3.0360176 0.01542 2.0568748 0.01304 3.0359543 0.01536
21 14.25 nan nan nan nan nan nan nan nan
