# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 122
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 60000 blocks: 30 samples_per_block: 2000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 4
# rolls: clockwise code 1 strength 0.103591 strength_error 0.0109942 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.52617 flux_threshold 0.00644838
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0280823 error 0.00453593
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 0.99975 mean_down_flux 0.0322419 error 0.00708173
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.103591 error 0.0109942 r 9.5 z 5.75 extent_r 4.5 13.5 extent_z 2.25 9.75 centre 9.02974 6.60581 edges 255 height_share 0.9286 touches inner,outer,base
# extremes: positive psi 0.103591 error 0.0109942 r 9.5 z 5.75 negative psi -0.00711335 error 0.00710662 r 13.5 z 2.75
# walls: e_iw 1 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 1
# contacts grains: collisions 2267901 tc_elastic_share 0.000253097 graze_share 0 dissipated 1935509.823 e_set 0.91 e_energy 0.9100212811 e_collision 0.9100227788
# contacts base: collisions 524049 tc_elastic_share 9.92274e-05 graze_share 0 dissipated 671424.7016 e_set 0.91 e_energy 0.9100078474 e_collision 0.9100089305
# contacts inner: collisions 134174 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# contacts outer: collisions 1199954 tc_elastic_share 0.0013931 graze_share 0.490923 dissipated 862128.9482 e_set 0.8 e_energy 0.8002111418 e_collision 0.8002786195
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 2.4457805 0.01392 3.2244551 0.02063 2.457668 0.01289 3.2235937 0.02037
2 4.75 2.4413096 0.01417 3.1817038 0.01738 2.4567236 0.01254 3.1806263 0.01726
3 5.25 2.4518702 0.01387 3.1177647 0.01627 2.4591446 0.01086 3.1170907 0.0163
4 5.75 2.4216874 0.01248 3.0823422 0.01412 2.4299335 0.0103 3.0816805 0.01406
5 6.25 2.3961014 0.01101 3.0913653 0.01535 2.4078969 0.009089 3.0908899 0.01535
6 6.75 2.393831 0.01076 3.0752585 0.01391 2.4091914 0.008831 3.0749382 0.0138
7 7.25 2.3879963 0.007441 3.0651788 0.01706 2.3928811 0.007805 3.0649824 0.01705
8 7.75 2.3827712 0.01222 3.0643916 0.01463 2.3854732 0.009244 3.0642668 0.01449
9 8.25 2.3614731 0.01071 3.0372937 0.01427 2.3687631 0.008222 3.0371437 0.01428
10 8.75 2.3450592 0.009377 3.0312091 0.01315 2.3482921 0.007508 3.0311301 0.01315
11 9.25 2.3306751 0.008645 3.0122887 0.01548 2.3280097 0.006958 3.0122755 0.01555
12 9.75 2.2952371 0.009789 2.9794067 0.01072 2.2982836 0.00674 2.979387 0.01074
13 10.25 2.2901673 0.009943 2.9694055 0.01078 2.290769 0.007024 2.9693802 0.01078
14 10.75 2.2666813 0.006571 2.9524802 0.0111 2.2686752 0.00559 2.9523758 0.01111
15 11.25 2.2454407 0.006785 2.9472344 0.01099 2.2361832 0.004551 2.9471917 0.01099
16 11.75 2.2060002 0.005917 2.9237658 0.01121 2.2047298 0.005615 2.9235555 0.0112
17 12.25 2.17101 0.006425 2.9117023 0.0113 2.1754973 0.00618 2.9115121 0.01129
18 12.75 2.1488833 0.006945 2.9029106 0.01099 2.1525597 0.007253 2.9027764 0.01099
19 13.25 2.1291573 0.006116 2.96187 0.008775 2.1305323 0.005632 2.9617923 0.008754
20 13.75 2.1108851 0.00716 3.0706526 0.01199 2.1131863 0.006174 3.0706256 0.01197
21 14.25 nan nan nan nan nan nan nan nan
