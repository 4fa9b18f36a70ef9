# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: counterclockwise code 2 strength -0.299177 strength_error 0.0208628 order 1 order_error 0 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.54732 flux_threshold 0.0250745
# inner wall: carries band_edge_r 5.5 rows 14 down 14 up 0 confidence 1 mean_down_flux 0.125373 error 0.00910331
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.109362 error 0.0131838
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: counterclockwise roll psi -0.299177 error 0.0208628 r 8.5 z 6.25 extent_r 4.5 13.5 extent_z 1.75 9.75 centre 8.84229 6.25564 edges 304 height_share 1 touches inner,outer,base
# extremes: positive psi -0.0154411 error 0.00827242 r 4.5 z 1.75 negative psi -0.299177 error 0.0208628 r 8.5 z 6.25
# walls: e_iw 0.2 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.806897
# contacts grains: collisions 565664 tc_elastic_share 0.00018739 graze_share 0 dissipated 510406.8615 e_set 0.91 e_energy 0.9100195485 e_collision 0.9100168651
# contacts base: collisions 129067 tc_elastic_share 0.000108471 graze_share 0 dissipated 171023.7485 e_set 0.91 e_energy 0.9100092809 e_collision 0.9100097624
# contacts inner: collisions 50494 tc_elastic_share 0.000396087 graze_share 0 dissipated 172129.9569 e_set 0.2 e_energy 0.20101899 e_collision 0.2003168693
# contacts outer: collisions 128332 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.2142664 0.0141 2.5262537 0.02765 1.2123116 0.01283 2.5229008 0.02813
2 4.75 1.7002268 0.01705 2.5501922 0.02995 1.6994988 0.01208 2.5411386 0.03037
3 5.25 1.9332559 0.0166 2.6728599 0.01857 1.9083233 0.01623 2.6667773 0.01879
4 5.75 2.0833293 0.02405 2.8053533 0.02807 2.0623408 0.01999 2.8000739 0.02818
5 6.25 2.2085711 0.02343 2.9037036 0.0312 2.1869861 0.01966 2.9004988 0.0312
6 6.75 2.2793775 0.02042 2.9612079 0.02538 2.2754684 0.01421 2.9602636 0.02502
7 7.25 2.3471243 0.01902 3.0364138 0.03359 2.3519046 0.01622 3.0357943 0.03396
8 7.75 2.3877009 0.01598 3.0922665 0.02375 2.3836615 0.01452 3.0921518 0.0236
9 8.25 2.4451254 0.01705 3.1195386 0.02569 2.4380891 0.01738 3.1194892 0.0257
10 8.75 2.4916776 0.0175 3.1441179 0.02811 2.4968271 0.01612 3.1439219 0.0278
11 9.25 2.5110042 0.01829 3.2028603 0.02715 2.521036 0.01603 3.2024671 0.02717
12 9.75 2.5162255 0.01323 3.2539027 0.01999 2.5339546 0.01188 3.2535113 0.01997
13 10.25 2.5732041 0.01811 3.2755502 0.02777 2.5685737 0.0139 3.2749623 0.02791
14 10.75 2.5972503 0.0171 3.2923118 0.0265 2.6012909 0.01508 3.2912291 0.02643
15 11.25 2.6391992 0.01576 3.3114839 0.02708 2.6341631 0.01236 3.3110317 0.02698
16 11.75 2.6546064 0.01854 3.296272 0.02618 2.6618119 0.01402 3.2955186 0.02629
17 12.25 2.6466992 0.01824 3.2822037 0.02248 2.6526567 0.01501 3.2818029 0.02261
18 12.75 2.6873738 0.02083 3.3123081 0.03343 2.677317 0.0161 3.3113498 0.03249
19 13.25 2.713953 0.01913 3.3768893 0.02637 2.6994125 0.01828 3.3757921 0.02627
20 13.75 2.7051593 0.01733 3.4922957 0.03402 2.701663 0.01521 3.4905944 0.03404
21 14.25 nan nan nan nan nan nan nan nan
