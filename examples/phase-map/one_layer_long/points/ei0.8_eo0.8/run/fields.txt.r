# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: clockwise code 1 strength 0.102879 strength_error 0.0132946 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.4965 flux_threshold 0.0059235
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0404439 error 0.00489864
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 0.99875 mean_down_flux 0.0296175 error 0.00809171
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.102879 error 0.0132946 r 10 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 8.75979 6.17534 edges 280 height_share 1 touches inner,outer,base
# extremes: positive psi 0.102879 error 0.0132946 r 10 z 6.25 negative psi -0.00736168 error 0.00712269 r 13.5 z 3.25
# walls: e_iw 0.8 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.951724
# contacts grains: collisions 2280325 tc_elastic_share 0.000242509 graze_share 0 dissipated 1862218.74 e_set 0.91 e_energy 0.9100203157 e_collision 0.9100218258
# contacts base: collisions 533600 tc_elastic_share 0.0060907 graze_share 0 dissipated 662680.4095 e_set 0.91 e_energy 0.9100093994 e_collision 0.9105481634
# contacts inner: collisions 136129 tc_elastic_share 7.34597e-05 graze_share 0 dissipated 195259.8187 e_set 0.8 e_energy 0.8000145308 e_collision 0.8000146919
# contacts outer: collisions 1155853 tc_elastic_share 0.00142037 graze_share 0.487738 dissipated 790696.8716 e_set 0.8 e_energy 0.8002304673 e_collision 0.8002840736
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.0510622 0.01289 3.0048223 0.01948 2.0495815 0.01028 3.001463 0.0191
2 4.75 2.115694 0.01337 2.9129685 0.01753 2.1188982 0.009401 2.9122358 0.01744
3 5.25 2.1629479 0.01131 2.8673446 0.01339 2.1564867 0.008905 2.8671637 0.01344
4 5.75 2.1885791 0.009978 2.853971 0.01531 2.1831492 0.008687 2.8538134 0.01532
5 6.25 2.1978364 0.008566 2.8710619 0.0141 2.1968533 0.007241 2.8708556 0.01404
6 6.75 2.2139316 0.01078 2.8757361 0.01213 2.211455 0.007581 2.8754474 0.01216
7 7.25 2.2332658 0.01081 2.9008872 0.01396 2.2302966 0.007979 2.900696 0.0139
8 7.75 2.2322531 0.01025 2.8921512 0.01131 2.2256238 0.007322 2.8920212 0.01111
9 8.25 2.2234345 0.01009 2.8885043 0.0108 2.2233124 0.007146 2.8884892 0.01071
10 8.75 2.2137815 0.009355 2.9189938 0.01296 2.2116652 0.0061 2.9189273 0.01295
11 9.25 2.2068559 0.01057 2.8997219 0.01156 2.2033094 0.007176 2.8996169 0.01152
12 9.75 2.1970668 0.011 2.8845003 0.01244 2.1953638 0.007008 2.8844682 0.01236
13 10.25 2.1861722 0.005997 2.8839885 0.01251 2.1868238 0.005392 2.8839743 0.01253
14 10.75 2.1614973 0.007747 2.8764417 0.01139 2.1674273 0.006094 2.8764116 0.01136
15 11.25 2.1506554 0.008716 2.8554879 0.01177 2.1519795 0.006262 2.8553867 0.01182
16 11.75 2.1320636 0.007492 2.8376031 0.01158 2.1282091 0.006303 2.8371251 0.01162
17 12.25 2.0995719 0.007053 2.8283253 0.01009 2.0917828 0.006515 2.8279044 0.01012
18 12.75 2.0730558 0.00736 2.8210375 0.008548 2.0695033 0.005838 2.8207472 0.008579
19 13.25 2.0513385 0.00648 2.8824617 0.00857 2.045789 0.005469 2.8822877 0.00856
20 13.75 2.0346288 0.00744 3.0135795 0.01068 2.0283215 0.00645 3.0135631 0.01067
21 14.25 nan nan nan nan nan nan nan nan
