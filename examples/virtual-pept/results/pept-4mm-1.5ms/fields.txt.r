# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.0015 s random (exponential gaps), position_error 0.004 0.004 0.004 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
# time: 1801.999752
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 1201732 blocks: 30 samples_per_block: 40058 weighting: occupancy min_weight: 100
# window (time units): start 2.002109544 block_duration 59.99992143
# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan upflow_r nan
# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls
# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan significance nan cell_significance nan
# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan
# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan
# pept: 1201732 location events of 661 grains' tracer(s), 2 tracked segments (a gap over 20 median gaps ends one), median gap 0.0010397 s; samples are location events, min_weight in events
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 10 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00409572 theta 0.00407821 z 0.00415156 x 0.00408932
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.81666955 0.0682 1.7877241 0.1407 0.74781701 0.1553 1.7409473 0.5736
1 4.25 0.86649838 0.05916 1.8017633 0.1626 0.8537208 0.04895 1.8009347 0.1609
2 4.75 0.90830634 0.05367 1.7144715 0.1164 0.88307005 0.03958 1.707984 0.1178
3 5.25 0.96991305 0.05358 1.7348546 0.08977 1.0087123 0.04225 1.7181346 0.08865
4 5.75 1.091522 0.05797 1.6994237 0.09248 1.0973318 0.04252 1.6988693 0.08991
5 6.25 1.2561862 0.07025 1.6181149 0.08484 1.2417393 0.04362 1.6174875 0.08224
6 6.75 1.2552468 0.07701 1.6442236 0.09259 1.2603945 0.05502 1.6435651 0.09395
7 7.25 1.2773665 0.07373 1.6925432 0.08421 1.2837943 0.05123 1.6906257 0.08186
8 7.75 1.3015972 0.05714 1.7011467 0.06018 1.256182 0.03762 1.6961506 0.05771
9 8.25 1.3013271 0.04615 1.6356301 0.06395 1.3217927 0.04008 1.633296 0.06322
10 8.75 1.3746016 0.06278 1.6469614 0.08211 1.368476 0.04852 1.6463197 0.08374
11 9.25 1.3101914 0.05996 1.7618811 0.08219 1.3141593 0.04383 1.7586756 0.08343
12 9.75 1.2391638 0.06368 1.8279277 0.05507 1.2582527 0.04601 1.8270701 0.05239
13 10.25 1.2689289 0.06741 1.7400519 0.05153 1.2792207 0.04554 1.7385996 0.05107
14 10.75 1.1901046 0.05165 1.6544539 0.04952 1.2168607 0.03626 1.6538594 0.0493
15 11.25 1.2399742 0.04304 1.7360696 0.04737 1.2440798 0.03711 1.7359928 0.04713
16 11.75 1.16707 0.04837 1.672573 0.04988 1.1736293 0.04096 1.6714357 0.04943
17 12.25 1.1510113 0.05027 1.6903349 0.05098 1.1303698 0.03504 1.688646 0.04918
18 12.75 1.0543961 0.04266 1.6711226 0.03991 1.0441948 0.03123 1.6678688 0.03993
19 13.25 0.90580922 0.03071 1.7001002 0.04807 0.92318649 0.02268 1.6989853 0.04803
20 13.75 0.8272845 0.04131 1.6991252 0.04849 0.83668176 0.02947 1.6980333 0.0471
21 14.25 0.70956381 0.04219 1.8486108 0.07901 0.75766677 0.04984 1.8047663 0.1454
