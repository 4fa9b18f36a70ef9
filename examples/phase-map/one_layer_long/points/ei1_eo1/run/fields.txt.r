# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: unclear code 0 strength 0 strength_error 0 order 0.810331 order_error 0.259289 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.66428 flux_threshold 0.000488311
# inner wall: undecided band_edge_r 5.5 rows 14 down 9 up 5 confidence 0.68475 mean_down_flux 0.00244155 error 0.00448435
# outer wall: free band_edge_r 12.5 rows 14 down 1 up 13 confidence 0 mean_down_flux -0.0216439 error 0.00652972
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: counterclockwise cell psi -0.0276743 error 0.00480141 r 13.5 z 4.25 extent_r 12.5 13.5 extent_z 3.75 4.75 centre 13.1498 4.43975 edges 6 height_share 0.2143 touches outer
# extremes: positive psi 0.0102888 error 0.00816244 r 12.5 z 1.75 negative psi -0.0402493 error 0.00869711 r 12.5 z 8.75
# walls: e_iw 1 e_ow 1 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 2152299 tc_elastic_share 0.000163546 graze_share 0 dissipated 2462132.809 e_set 0.91 e_energy 0.9100185395 e_collision 0.9100147191
# contacts base: collisions 483033 tc_elastic_share 0.00380512 graze_share 0 dissipated 740115.648 e_set 0.91 e_energy 0.9100076255 e_collision 0.9103424611
# contacts inner: collisions 173479 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 611983 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 3.1759493 0.01814 3.9290576 0.02855 3.170807 0.01453 3.9289712 0.0286
2 4.75 3.1796759 0.01448 3.8984934 0.01941 3.1779671 0.01142 3.8984062 0.01951
3 5.25 3.1816123 0.01635 3.8298346 0.02417 3.1789846 0.01338 3.8297006 0.02426
4 5.75 3.1910002 0.01212 3.817226 0.02029 3.1779945 0.01118 3.8172082 0.02027
5 6.25 3.1833537 0.01124 3.8341194 0.01922 3.1785928 0.01192 3.8340914 0.01914
6 6.75 3.191477 0.0115 3.8051088 0.01733 3.1774052 0.01046 3.8049926 0.01732
7 7.25 3.1853062 0.01454 3.8298514 0.01675 3.1736993 0.01314 3.8297833 0.01652
8 7.75 3.1780444 0.0121 3.821893 0.0202 3.1682374 0.01137 3.8218605 0.02029
9 8.25 3.1671617 0.0107 3.8145984 0.02244 3.1686821 0.009711 3.8145294 0.02239
10 8.75 3.192366 0.0114 3.844594 0.01737 3.1879793 0.01033 3.8445159 0.0174
11 9.25 3.1831167 0.01016 3.8300082 0.0173 3.1825591 0.009251 3.829949 0.01738
12 9.75 3.1896433 0.01088 3.8347743 0.01899 3.186319 0.009366 3.8347303 0.01913
13 10.25 3.1816184 0.01131 3.835746 0.02046 3.1880878 0.01087 3.8357166 0.02041
14 10.75 3.194305 0.01086 3.8088634 0.01763 3.1912981 0.01021 3.80884 0.01761
15 11.25 3.190227 0.01136 3.8408541 0.01605 3.1919612 0.009714 3.8408101 0.01604
16 11.75 3.1888987 0.01217 3.8580832 0.01509 3.1969853 0.009795 3.8580483 0.01507
17 12.25 3.1964409 0.01085 3.8513855 0.0147 3.200301 0.008986 3.8512983 0.01471
18 12.75 3.20246 0.01226 3.8736315 0.01277 3.2044612 0.01094 3.8736101 0.01283
19 13.25 3.2216457 0.01046 3.9232339 0.01507 3.2198795 0.00897 3.9232066 0.01506
20 13.75 3.2299719 0.01057 3.9848673 0.01484 3.2202215 0.008984 3.984565 0.01484
21 14.25 nan nan nan nan nan nan nan nan
