# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: LAMMPS fix annulus/ave
# time: 2.2
# grid (box units): nr 11 nz 10 ntheta 16 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 1000 blocks: 100 samples_per_block: 10 weighting: centre min_weight: 10
# window (time units): start 0.2 block_duration 0.02
# rolls: unclear code 0 strength 0 strength_error 0 order 0 order_error 0.396557 upflow_r 4
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.224 bulk_rows 7 bulk_z 1.5 7.5 bulk_top 7.63659 flux_threshold 0
# inner wall: undecided band_edge_r 5.5 rows 7 down 0 up 7 confidence 0.04325 mean_down_flux -0.0395873 error 0.0219744
# outer wall: undecided band_edge_r 12.5 rows 7 down 2 up 5 confidence 0.267 mean_down_flux -0.0221987 error 0.0333778
# cells: 0 roll 0 eddy 0 cell 0
# extremes: positive psi 0.134423 error 0.0536908 r 8.5 z 6.5 negative psi -0.0824878 error 0.0502477 r 13.5 z 2.5
# walls: e_iw 0.79 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.94931
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 4 1.175767 0.033 1.6937907 0.05923 1.2088491 0.02811 1.689935 0.05456
1 5 1.2695045 0.02963 1.6337094 0.04272 1.2437584 0.02072 1.6335827 0.0413
2 6 1.2920335 0.02746 1.5828412 0.03755 1.2662351 0.0187 1.5820629 0.03511
3 7 1.3176056 0.02573 1.6195148 0.03533 1.2859697 0.01851 1.6194288 0.03399
4 8 1.297989 0.02401 1.6136045 0.03151 1.2881282 0.01846 1.6130225 0.03085
5 9 1.3130221 0.02312 1.5654145 0.03001 1.2851847 0.01541 1.5651422 0.02993
6 10 1.3086914 0.02347 1.5857112 0.03127 1.2688252 0.01591 1.5855884 0.03052
7 11 1.2806957 0.0247 1.6025301 0.02578 1.2621031 0.01509 1.6022559 0.0255
8 12 1.2606631 0.02042 1.6054562 0.02552 1.2338901 0.01245 1.6053549 0.02514
9 13 1.1917983 0.01615 1.5791766 0.02333 1.1876104 0.01074 1.5788735 0.02318
10 14 1.1717429 0.02032 1.6606298 0.03267 1.1849895 0.0162 1.6599876 0.03163
