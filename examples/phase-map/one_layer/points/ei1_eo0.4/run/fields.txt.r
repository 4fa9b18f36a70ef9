# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.753535 strength_error 0.0199201 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.33055 flux_threshold 0.0858709
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.147208 error 0.00720127
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.429355 error 0.0160739
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.753535 error 0.0199201 r 10.5 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.74144 6.12555 edges 320 height_share 1 touches inner,outer,base
# extremes: positive psi 0.753535 error 0.0199201 r 10.5 z 6.25 negative psi 0.0106863 error 0.00670686 r 4.5 z 1.75
# walls: e_iw 1 e_ow 0.4 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 590598 tc_elastic_share 0.00168135 graze_share 0 dissipated 396285.303 e_set 0.91 e_energy 0.9100572604 e_collision 0.9101513212
# contacts base: collisions 139669 tc_elastic_share 0.000100237 graze_share 0 dissipated 155932.3873 e_set 0.91 e_energy 0.9100113084 e_collision 0.9100090213
# contacts inner: collisions 24218 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 1687727 tc_elastic_share 0.0255849 graze_share 0.870983 dissipated 367865.7738 e_set 0.4 e_energy 0.4152558053 e_collision 0.4153509134
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.1696801 0.03223 2.8779007 0.03261 2.1900872 0.02553 2.8519452 0.03234
2 4.75 2.1783636 0.03412 2.874904 0.03291 2.1765785 0.02748 2.8503869 0.03218
3 5.25 2.1842163 0.02935 2.8089361 0.02692 2.1671868 0.02394 2.7873633 0.02586
4 5.75 2.1348165 0.01778 2.7609272 0.02584 2.1364076 0.01788 2.7458987 0.02522
5 6.25 2.1209818 0.0215 2.7915864 0.0296 2.1315052 0.01896 2.7635536 0.0271
6 6.75 2.0937983 0.01724 2.7521503 0.02543 2.1059412 0.01672 2.7332705 0.02536
7 7.25 2.0390858 0.02014 2.7144314 0.02436 2.0460726 0.01588 2.7001482 0.02411
8 7.75 2.0043565 0.0156 2.6784631 0.01382 2.0075306 0.01457 2.6724733 0.0143
9 8.25 1.9835318 0.01752 2.6483156 0.02634 1.9882814 0.01262 2.6414527 0.02568
10 8.75 1.937894 0.01775 2.6008214 0.02552 1.9394401 0.0143 2.5947446 0.02559
11 9.25 1.9028722 0.01532 2.6206769 0.02018 1.8979898 0.01087 2.6156539 0.02006
12 9.75 1.8574944 0.01336 2.5845265 0.01534 1.862588 0.0131 2.5822182 0.01495
13 10.25 1.8036336 0.009664 2.5584433 0.02473 1.7975331 0.008543 2.5579262 0.02442
14 10.75 1.7321932 0.01292 2.4477711 0.01554 1.723927 0.01096 2.44762 0.01531
15 11.25 1.6715948 0.01061 2.4195506 0.01592 1.6648408 0.008235 2.4183837 0.01601
16 11.75 1.58458 0.01004 2.3623276 0.01852 1.5860514 0.00812 2.3594099 0.01869
17 12.25 1.4926666 0.00976 2.3009931 0.01666 1.4960197 0.008176 2.2964283 0.01678
18 12.75 1.4035358 0.009232 2.1747575 0.01466 1.4021512 0.007041 2.1687409 0.01479
19 13.25 1.2977948 0.007449 2.1297742 0.01325 1.2847897 0.00652 2.1221016 0.01319
20 13.75 1.1535581 0.007554 2.2088609 0.01271 1.1510873 0.007482 2.2044444 0.01283
21 14.25 nan nan nan nan nan nan nan nan
