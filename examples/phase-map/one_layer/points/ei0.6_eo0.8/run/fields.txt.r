# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.47292 flux_threshold 0.00447851
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0550018 error 0.00993756
# outer wall: undecided band_edge_r 12.5 rows 14 down 14 up 0 confidence 0.92225 mean_down_flux 0.0223925 error 0.0135631
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.0991495 error 0.021496 r 8.5 z 4.75 negative psi -0.0119466 error 0.0115635 r 13.5 z 4.25
# walls: e_iw 0.6 e_ow 0.8 equal-dissipation e_ow (Eq. 5) 0.903448
# contacts grains: collisions 572840 tc_elastic_share 0.000230431 graze_share 0 dissipated 452317.1393 e_set 0.91 e_energy 0.9100185153 e_collision 0.9100207388
# contacts base: collisions 133958 tc_elastic_share 0.000111975 graze_share 0 dissipated 163695.5825 e_set 0.91 e_energy 0.9100125268 e_collision 0.9100100778
# contacts inner: collisions 35331 tc_elastic_share 8.49113e-05 graze_share 0 dissipated 83320.07289 e_set 0.6 e_energy 0.6000518434 e_collision 0.6000339645
# contacts outer: collisions 275510 tc_elastic_share 0.00139799 graze_share 0.478139 dissipated 185682.487 e_set 0.8 e_energy 0.800221374 e_collision 0.8002795977
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.6656686 0.01758 2.7288891 0.02432 1.666934 0.01586 2.7248797 0.02418
2 4.75 1.8099766 0.01799 2.7141166 0.02789 1.8118656 0.0185 2.7129196 0.02723
3 5.25 1.9294778 0.01962 2.6391247 0.02993 1.9183531 0.01465 2.6372537 0.02973
4 5.75 1.9964809 0.01565 2.7079606 0.0273 1.9910264 0.01238 2.7076547 0.02682
5 6.25 2.058177 0.01852 2.7754287 0.02393 2.0451349 0.01264 2.7752435 0.02395
6 6.75 2.0707288 0.01881 2.7358271 0.02402 2.0683222 0.01319 2.7355199 0.02403
7 7.25 2.0648366 0.01507 2.8117228 0.02587 2.0766298 0.01304 2.8115424 0.02565
8 7.75 2.0968147 0.01708 2.7653445 0.02322 2.1031856 0.01229 2.7650287 0.02308
9 8.25 2.1161852 0.01643 2.8112672 0.02402 2.1171205 0.01474 2.8110332 0.02399
10 8.75 2.1021398 0.01149 2.8153934 0.01762 2.1175369 0.009472 2.8152505 0.01805
11 9.25 2.125508 0.01395 2.8218517 0.02205 2.1371602 0.01088 2.821398 0.02187
12 9.75 2.1254175 0.01387 2.8029374 0.01681 2.1412752 0.01138 2.8026122 0.01722
13 10.25 2.0935406 0.01679 2.8399004 0.01981 2.1043474 0.01468 2.8397809 0.01989
14 10.75 2.1108747 0.01462 2.8158424 0.02456 2.1104235 0.01223 2.8157167 0.02471
15 11.25 2.1124043 0.01306 2.8008759 0.02073 2.1112464 0.01093 2.8007779 0.02057
16 11.75 2.0737863 0.01532 2.7881152 0.02432 2.0772683 0.01112 2.7878639 0.02429
17 12.25 2.0589906 0.01413 2.7733595 0.02356 2.066726 0.01202 2.7733059 0.0235
18 12.75 2.0235133 0.01205 2.7774849 0.01698 2.035767 0.01164 2.7773419 0.01704
19 13.25 1.9992806 0.01681 2.8130665 0.0193 2.004233 0.01214 2.8129633 0.01939
20 13.75 1.976352 0.01195 2.957358 0.02417 1.9744729 0.01149 2.9573437 0.02422
21 14.25 nan nan nan nan nan nan nan nan
