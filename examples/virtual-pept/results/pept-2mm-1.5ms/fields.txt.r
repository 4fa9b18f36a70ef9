# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.0015 s random (exponential gaps), position_error 0.002 0.002 0.002 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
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
# pept: position error from the MSD intercept over all bins (box units): r 0.00218391 theta 0.00215405 z 0.00227648 x 0.00217381
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.71054498 0.08163 1.751419 0.1506 0.64635185 0.1982 1.6892934 0.5444
1 4.25 0.7978503 0.05402 1.8492978 0.1608 0.7539877 0.03936 1.8488412 0.161
2 4.75 0.86879661 0.0501 1.6585555 0.1143 0.85415718 0.04108 1.6514281 0.1138
3 5.25 0.97646868 0.05701 1.7398829 0.1006 1.0055684 0.03918 1.7270374 0.09941
4 5.75 1.1721852 0.06098 1.812896 0.1161 1.1695018 0.04266 1.8125172 0.113
5 6.25 1.2778458 0.07006 1.667605 0.09965 1.2177561 0.05314 1.6673882 0.09677
6 6.75 1.2963234 0.08232 1.5803534 0.09446 1.2734317 0.05856 1.5791146 0.09518
7 7.25 1.2160565 0.06804 1.6744064 0.08593 1.2570655 0.05467 1.6715812 0.08482
8 7.75 1.3095363 0.06873 1.7171775 0.0582 1.3047233 0.0494 1.7135195 0.0569
9 8.25 1.321667 0.05128 1.6873758 0.07292 1.3280814 0.04625 1.685129 0.07206
10 8.75 1.3567637 0.06367 1.6505445 0.09468 1.3456734 0.05318 1.6502681 0.09503
11 9.25 1.3151731 0.05319 1.8446849 0.09347 1.3051927 0.04097 1.8433825 0.09329
12 9.75 1.303806 0.06725 1.9187054 0.0866 1.3087264 0.04444 1.9184317 0.08202
13 10.25 1.2645254 0.06899 1.6779526 0.07288 1.2823367 0.04783 1.6771777 0.07344
14 10.75 1.198395 0.05893 1.671378 0.05538 1.2325277 0.04368 1.6704916 0.05537
15 11.25 1.2114886 0.04478 1.7548636 0.06169 1.2435417 0.03648 1.7542491 0.06085
16 11.75 1.218791 0.04794 1.7381105 0.05799 1.2040444 0.0399 1.7368764 0.05808
17 12.25 1.1830658 0.05742 1.6705616 0.0654 1.1464435 0.0444 1.6692746 0.06281
18 12.75 1.0606705 0.05572 1.6874137 0.0433 1.0427178 0.03633 1.6832893 0.04254
19 13.25 0.85642916 0.03006 1.7031697 0.04514 0.89085967 0.02553 1.7023343 0.04535
20 13.75 0.73838388 0.03965 1.8073877 0.06204 0.7628741 0.02878 1.8060761 0.06163
21 14.25 0.63431486 0.03404 1.9690605 0.1067 0.6501406 0.11 1.7120289 0.4586
