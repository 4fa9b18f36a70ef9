# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 155
# grid (box units): nr 22 nz 40 ntheta 1 r 0.0175 0.0725 z 0 0.1 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 75000 blocks: 150 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 5 block_duration 1
# rolls: double code 3 strength 0.149316 strength_error 0.00631294 order 0.3213 order_error 0.0111729 upflow_r 8.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 8 bulk_z 1.75 5.25 bulk_top 5.68457 flux_threshold 0.0376487
# inner wall: carries band_edge_r 5.5 rows 8 down 8 up 0 confidence 1 mean_down_flux 0.0891155 error 0.00364099
# outer wall: carries band_edge_r 12.5 rows 8 down 8 up 0 confidence 1 mean_down_flux 0.188244 error 0.00504419
# cells: 4 roll 2 eddy 0 cell 2
# cell 1: clockwise roll psi 0.368458 error 0.00742464 r 11 z 3.75 extent_r 8.5 13.5 extent_z 1.75 8.75 centre 10.9919 3.72566 edges 123 height_share 1 touches outer,base
# cell 2: counterclockwise cell psi -0.119891 error 0.00339242 r 13.5 z 5.75 extent_r 13 13.5 extent_z 4.25 8.75 centre 13.3689 5.84563 edges 17 height_share 0.375 touches outer
# cell 3: counterclockwise roll psi -0.149316 error 0.00631294 r 6.5 z 3.75 extent_r 4.5 8 extent_z 1.75 8.25 centre 6.41131 3.9918 edges 92 height_share 1 touches inner,base
# cell 4: clockwise cell psi 0.00922557 error 0.00163479 r 4.5 z 6.25 extent_r 4.5 4.5 extent_z 6.25 8.75 centre 4.5 6.83168 edges 6 height_share 0 touches inner
# extremes: positive psi 0.368458 error 0.00742464 r 11 z 3.75 negative psi -0.149316 error 0.00631294 r 6.5 z 3.75
# walls: e_iw 0.2 e_ow 0.6 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 86228932 tc_elastic_share 0.00119587 graze_share 0 dissipated 18361975.45 e_set 0.91 e_energy 0.9101350307 e_collision 0.9101076287
# contacts base: collisions 4266929 tc_elastic_share 0.00278913 graze_share 0 dissipated 2993362.562 e_set 0.91 e_energy 0.9100364488 e_collision 0.9102510213
# contacts inner: collisions 1860448 tc_elastic_share 0.0031659 graze_share 0 dissipated 626424.3333 e_set 0.2 e_energy 0.2111893376 e_collision 0.2025327233
# contacts outer: collisions 5471243 tc_elastic_share 0.00117522 graze_share 0.00138817 dissipated 1674650.046 e_set 0.6 e_energy 0.6008927921 e_collision 0.6004700888
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 0.077927711 0.0001431 0.16706872 0.0003143 0.077822603 0.0001255 0.16705098 0.0003152
2 4.75 0.10436931 0.0001903 0.15607952 0.0002826 0.10420629 0.0001461 0.15588968 0.0002858
3 5.25 0.12035191 0.0002476 0.17001184 0.0003188 0.12018101 0.0001981 0.16981923 0.0003204
4 5.75 0.12798311 0.0002025 0.17745159 0.0003294 0.12788212 0.0001676 0.17736771 0.0003325
5 6.25 0.1360361 0.0002213 0.18551588 0.0003137 0.13607915 0.0001731 0.18550212 0.000313
6 6.75 0.14112779 0.0001969 0.19027776 0.0003331 0.14103212 0.0001828 0.19026914 0.0003309
7 7.25 0.14508148 0.0002277 0.19404358 0.0003349 0.14507387 0.0001922 0.19395678 0.0003321
8 7.75 0.14707876 0.0002093 0.19628369 0.0003115 0.14689511 0.0001753 0.19612008 0.0003073
9 8.25 0.14829862 0.000208 0.19792709 0.0003118 0.14809949 0.0001737 0.19764951 0.0003061
10 8.75 0.14866972 0.0002129 0.19794154 0.0003002 0.14853108 0.0001653 0.1976231 0.0002948
11 9.25 0.1477584 0.0002 0.19795354 0.0003197 0.1479228 0.0001695 0.19766252 0.0003108
12 9.75 0.1469005 0.0001945 0.19645155 0.0002761 0.14666697 0.0001631 0.19624477 0.0002701
13 10.25 0.14455161 0.0001768 0.1938191 0.0002871 0.14452639 0.0001528 0.19373422 0.0002832
14 10.75 0.14139311 0.0001951 0.19084209 0.0002677 0.14127356 0.000162 0.19081845 0.0002665
15 11.25 0.13679299 0.0001525 0.18662131 0.0001968 0.13680086 0.0001259 0.1866158 0.0001972
16 11.75 0.13204515 0.000166 0.18215287 0.000242 0.13210384 0.0001335 0.18207789 0.0002441
17 12.25 0.12506031 0.0001196 0.17467709 0.0002028 0.12482839 9.984e-05 0.17452361 0.0002054
18 12.75 0.11726261 0.0001354 0.16998686 0.0002168 0.1172209 0.0001162 0.16973844 0.0002192
19 13.25 0.1088108 0.0001093 0.1606018 0.0001881 0.10876666 8.54e-05 0.16045073 0.0001905
20 13.75 0.096217469 9.952e-05 0.18069822 0.0001746 0.096218434 8.27e-05 0.18068838 0.0001744
21 14.25 nan nan nan nan nan nan nan nan
