# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 22
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 10000 blocks: 20 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0.00130828 order_error 0.0275991 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.224 bulk_rows 13 bulk_z 1.25 7.25 bulk_top 7.67754 flux_threshold 0.00424971
# inner wall: free band_edge_r 5.5 rows 13 down 0 up 13 confidence 0 mean_down_flux -0.0399674 error 0.00951323
# outer wall: undecided band_edge_r 12.5 rows 13 down 10 up 3 confidence 0.899 mean_down_flux 0.0212486 error 0.015916
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.103772 error 0.0261443 r 7.5 z 4.75 negative psi -0.0444319 error 0.0184867 r 13.5 z 2.25
# walls: e_iw 0.79 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.94931
# contacts grains: collisions 465790 tc_elastic_share 0.000223277 graze_share 0 dissipated 234481.3994 e_set 0.91 e_energy 0.9100231887 e_collision 0.9100200949
# contacts base: collisions 114877 tc_elastic_share 0.000130574 graze_share 0 dissipated 85342.39636 e_set 0.91 e_energy 0.9100098168 e_collision 0.9100117517
# contacts inner: collisions 20292 tc_elastic_share 0.000147842 graze_share 0 dissipated 19364.0536 e_set 0.79 e_energy 0.790020434 e_collision 0.7900310467
# contacts outer: collisions 107206 tc_elastic_share 0.00068204 graze_share 0.20677 dissipated 75679.75795 e_set 0.79 e_energy 0.7901177006 e_collision 0.7901432284
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.2101537 0.01817 1.6355167 0.01769 1.2117671 0.01259 1.6341528 0.01781
2 4.75 1.286965 0.01978 1.5969862 0.02283 1.2851018 0.01366 1.5950709 0.02268
3 5.25 1.2909702 0.01685 1.6117334 0.01889 1.2966928 0.0159 1.6105321 0.01841
4 5.75 1.2808297 0.01578 1.5781176 0.01932 1.2913137 0.01612 1.577996 0.01906
5 6.25 1.2998855 0.01543 1.5878186 0.01733 1.3018717 0.01482 1.5870601 0.01713
6 6.75 1.3201626 0.01315 1.6104132 0.01999 1.3086334 0.012 1.6101366 0.02018
7 7.25 1.3317253 0.01505 1.6056728 0.01654 1.324162 0.0115 1.6056 0.01661
8 7.75 1.3226362 0.01551 1.6057371 0.01647 1.3231788 0.01157 1.6054057 0.01638
9 8.25 1.3237755 0.01335 1.5959535 0.01803 1.3230166 0.01134 1.5958801 0.01808
10 8.75 1.3197908 0.01181 1.6129266 0.01579 1.3167325 0.009449 1.6128181 0.01554
11 9.25 1.3266319 0.01471 1.605357 0.01823 1.3189174 0.01211 1.6052096 0.01834
12 9.75 1.3112174 0.01281 1.5981195 0.01466 1.3030196 0.01066 1.5980791 0.01453
13 10.25 1.2975137 0.009162 1.5633071 0.01403 1.2929251 0.00864 1.563273 0.01404
14 10.75 1.2814806 0.01169 1.5989945 0.01609 1.2845149 0.00908 1.5989486 0.01598
15 11.25 1.2523714 0.01076 1.5749546 0.01468 1.2645709 0.008571 1.5746323 0.01459
16 11.75 1.2512028 0.01221 1.5607082 0.01334 1.2512095 0.01162 1.560337 0.01327
17 12.25 1.2390417 0.007952 1.5579369 0.009317 1.2383229 0.008066 1.5577703 0.009296
18 12.75 1.2098848 0.01005 1.5472376 0.01189 1.2071256 0.006415 1.546932 0.01193
19 13.25 1.1913359 0.008456 1.5603458 0.0148 1.1852237 0.007361 1.5601733 0.0148
20 13.75 1.1510281 0.00822 1.6297408 0.01064 1.1527592 0.007999 1.6296503 0.0107
21 14.25 nan nan nan nan nan nan nan nan
