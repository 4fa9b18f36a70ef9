# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: clockwise code 1 strength 0.872088 strength_error 0.0192021 order 0 order_error 0 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.28937 flux_threshold 0.120177
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.169979 error 0.00821396
# outer wall: carries band_edge_r 12.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.600885 error 0.0137603
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: clockwise roll psi 0.872088 error 0.0192021 r 11.5 z 5.75 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 9.9968 6.12079 edges 323 height_share 1 touches inner,outer,base
# extremes: positive psi 0.872088 error 0.0192021 r 11.5 z 5.75 negative psi 0.0239275 error 0.006184 r 4.5 z 1.75
# walls: e_iw 0.4 e_ow 0.2 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 596082 tc_elastic_share 0.00541368 graze_share 0 dissipated 374736.5084 e_set 0.91 e_energy 0.9101543697 e_collision 0.9104872316
# contacts base: collisions 142259 tc_elastic_share 0.000288207 graze_share 0 dissipated 152734.7977 e_set 0.91 e_energy 0.9100251049 e_collision 0.9100259386
# contacts inner: collisions 25390 tc_elastic_share 0.000236314 graze_share 0 dissipated 66221.83626 e_set 0.4 e_energy 0.4007575669 e_collision 0.4001417881
# contacts outer: collisions 4892094 tc_elastic_share 0.0935066 graze_share 0.937988 dissipated 340077.7387 e_set 0.2 e_energy 0.3048849055 e_collision 0.2748052701
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.2829054 0.01713 2.395215 0.03714 1.2804178 0.01358 2.3710237 0.03572
2 4.75 1.4900794 0.02152 2.4026611 0.03054 1.5037745 0.01593 2.3905332 0.0303
3 5.25 1.6360133 0.01824 2.4408551 0.03096 1.6378954 0.01385 2.4257095 0.03067
4 5.75 1.7146619 0.01686 2.4591524 0.0291 1.7377634 0.01431 2.4465124 0.02794
5 6.25 1.7502826 0.01778 2.5032278 0.02572 1.7725473 0.01506 2.4886301 0.02409
6 6.75 1.7764835 0.01493 2.5435555 0.02635 1.8048882 0.007991 2.5282837 0.0254
7 7.25 1.8507647 0.01951 2.5697869 0.02469 1.8563323 0.01356 2.5513325 0.02451
8 7.75 1.858785 0.01797 2.5945814 0.02927 1.8494224 0.009561 2.5782958 0.0292
9 8.25 1.8576008 0.01688 2.6159245 0.02869 1.8488607 0.01046 2.603614 0.02776
10 8.75 1.8510517 0.01408 2.5855045 0.0246 1.8404655 0.01144 2.5763354 0.02447
11 9.25 1.8043802 0.01263 2.5433902 0.02251 1.7997624 0.009641 2.5385069 0.02235
12 9.75 1.7554585 0.01054 2.5663096 0.01927 1.7630236 0.01102 2.5608209 0.01888
13 10.25 1.7220056 0.01203 2.534826 0.02296 1.7208501 0.008366 2.5321016 0.02284
14 10.75 1.6700113 0.01204 2.5098671 0.02256 1.6696559 0.009038 2.5091989 0.02258
15 11.25 1.6180535 0.01229 2.4503784 0.02626 1.6074717 0.01046 2.4503067 0.02623
16 11.75 1.5454535 0.009953 2.3675038 0.01812 1.5354917 0.008288 2.3666559 0.01815
17 12.25 1.4455807 0.01057 2.2927334 0.01674 1.4418472 0.007722 2.2888563 0.01678
18 12.75 1.3342901 0.009872 2.1783033 0.01435 1.3297657 0.007478 2.1699396 0.01472
19 13.25 1.2133078 0.008099 2.0067072 0.01671 1.2205909 0.00651 1.9960592 0.01661
20 13.75 0.94952025 0.004634 2.0388679 0.01257 0.9478638 0.004024 2.0313814 0.01256
21 14.25 nan nan nan nan nan nan nan nan
