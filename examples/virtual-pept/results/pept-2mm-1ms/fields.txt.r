# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-pept (virtual PEPT) of: annulus-pept emulate: interval 0.001 s random (exponential gaps), position_error 0.002 0.002 0.002 m, smearing 0 s, seed 1; of tracers.txt (source: annulus-edmd, scene examples/scenes/monolayer.yaml)
# time: 1801.999895
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 1801361 blocks: 30 samples_per_block: 60045 weighting: occupancy min_weight: 100
# window (time units): start 2.001573029 block_duration 59.99994405
# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan upflow_r nan
# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls
# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan significance nan cell_significance nan
# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan
# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan mean_down_flux nan error nan
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan
# pept: 1801361 location events of 661 grains' tracer(s), 2 tracked segments (a gap over 20 median gaps ends one), median gap 0.000692697 s; samples are location events, min_weight in events
# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: least-squares line over 20 events at their mean position; temperature: MSD fit 2 s^2 + <v^2> tau^2 over lags 1 to 10 events, position error fitted in each bin (the intercept)
# pept: position error from the MSD intercept over all bins (box units): r 0.00206149 theta 0.00205665 z 0.00210578 x 0.00205757
# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; no roll classification, wall fluxes or modes (nan)
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 0.70767908 0.07285 1.6909632 0.1154 0.68249829 0.1076 1.5815267 0.2799
1 4.25 0.94092976 0.0862 1.9090467 0.09228 0.89014868 0.05111 1.9075912 0.08622
2 4.75 1.1277969 0.06904 1.9225274 0.1255 1.0717712 0.04322 1.9127024 0.1273
3 5.25 1.2092453 0.05186 1.7472248 0.09949 1.2395451 0.04153 1.7395917 0.09931
4 5.75 1.2672069 0.04995 1.8007093 0.1133 1.3169299 0.04313 1.8000256 0.1127
5 6.25 1.3637727 0.07564 1.9619037 0.08925 1.360305 0.05747 1.9615716 0.091
6 6.75 1.4514228 0.06276 1.8018096 0.06505 1.429539 0.0398 1.8005454 0.0638
7 7.25 1.4229014 0.05797 1.7889471 0.07615 1.3690068 0.03939 1.7854667 0.07562
8 7.75 1.4172941 0.05087 1.9284519 0.07687 1.4207948 0.04018 1.9269226 0.07504
9 8.25 1.3547389 0.05999 1.8785452 0.08136 1.4051039 0.04356 1.8773638 0.08309
10 8.75 1.3797329 0.06431 1.8116095 0.08339 1.4027334 0.03843 1.8108204 0.08577
11 9.25 1.3930337 0.05727 1.8715982 0.0751 1.4166779 0.03712 1.8707078 0.0747
12 9.75 1.4187079 0.04185 1.9816156 0.07672 1.3991084 0.03114 1.9810211 0.08021
13 10.25 1.4525238 0.05134 1.9525595 0.07263 1.4314314 0.03627 1.9518097 0.07235
14 10.75 1.478836 0.05455 1.8985602 0.05206 1.4445461 0.03733 1.8966786 0.05262
15 11.25 1.5051221 0.06058 1.9214069 0.05615 1.4709352 0.04419 1.9212202 0.05555
16 11.75 1.4106343 0.04867 1.8792674 0.0604 1.3835347 0.0279 1.8783249 0.05878
17 12.25 1.4052169 0.048 1.8874571 0.08433 1.3426503 0.03095 1.8871727 0.0831
18 12.75 1.325354 0.05525 1.8624987 0.06761 1.282808 0.02773 1.8583895 0.06764
19 13.25 1.0812047 0.0315 1.9336607 0.05549 1.0829025 0.0203 1.9314049 0.05499
20 13.75 0.84506908 0.0379 2.0396461 0.07294 0.8832531 0.0288 2.0386228 0.07382
21 14.25 0.75126619 0.04993 2.209808 0.1202 0.76022798 0.07699 2.1622688 0.3177
