# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 11 nz 10 ntheta 16 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0 upflow_r 5
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.224 bulk_rows 7 bulk_z 1.5 7.5 bulk_top 7.71389 flux_threshold 0.00480365
# inner wall: free band_edge_r 5.5 rows 7 down 0 up 7 confidence 0 mean_down_flux -0.0399768 error 0.00708417
# outer wall: undecided band_edge_r 12.5 rows 7 down 5 up 2 confidence 0.96375 mean_down_flux 0.0240182 error 0.0115196
# cells: 1 roll 0 eddy 0 cell 1
# cell 1: clockwise cell psi 0.11184 error 0.0202488 r 10.5 z 5.5 extent_r 4.5 12.5 extent_z 2.5 9.5 centre 8.75417 5.85333 edges 58 height_share 0.8571 touches inner,outer,base
# extremes: positive psi 0.11184 error 0.0202488 r 10.5 z 5.5 negative psi -0.0501747 error 0.0134541 r 13.5 z 2.5
# walls: e_iw 0.79 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.94931
# contacts grains: collisions 697691 tc_elastic_share 0.000220728 graze_share 0 dissipated 352749.097 e_set 0.91 e_energy 0.9100230523 e_collision 0.9100198655
# contacts base: collisions 173505 tc_elastic_share 0.00949252 graze_share 0 dissipated 128421.1549 e_set 0.91 e_energy 0.9100109952 e_collision 0.910854327
# contacts inner: collisions 30465 tc_elastic_share 9.84737e-05 graze_share 0 dissipated 29202.20366 e_set 0.79 e_energy 0.7900135503 e_collision 0.7900206795
# contacts outer: collisions 164856 tc_elastic_share 0.000681482 graze_share 0.225609 dissipated 113970.2617 e_set 0.79 e_energy 0.7901069703 e_collision 0.7901431112
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 4 1.2438279 0.01367 1.7083343 0.01801 1.2422345 0.01046 1.7070183 0.01831
1 5 1.3072879 0.01117 1.650907 0.01136 1.3136069 0.009783 1.6500527 0.01116
2 6 1.3279598 0.01032 1.640739 0.01186 1.3325012 0.01057 1.6405065 0.01166
3 7 1.3585474 0.008633 1.6667667 0.01064 1.3540028 0.00781 1.6666729 0.0107
4 8 1.3595181 0.009168 1.6662476 0.01214 1.3583217 0.008064 1.6661584 0.0121
5 9 1.3451114 0.008953 1.6626487 0.01144 1.3464055 0.007119 1.6626296 0.01138
6 10 1.3270235 0.007233 1.6476634 0.007933 1.3275921 0.006747 1.6476338 0.007924
7 11 1.2969876 0.007092 1.635268 0.009095 1.3050789 0.006862 1.6352227 0.009089
8 12 1.2699045 0.006379 1.6080728 0.007813 1.2703418 0.006397 1.607695 0.00777
9 13 1.2235311 0.005505 1.6033224 0.007299 1.2247825 0.005109 1.6030824 0.007331
10 14 1.1825579 0.006337 1.6920447 0.01008 1.1813847 0.006066 1.6918193 0.01008
