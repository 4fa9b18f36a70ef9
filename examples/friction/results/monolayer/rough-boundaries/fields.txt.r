# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 602
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 300000 blocks: 20 samples_per_block: 15000 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 30
# rolls: clockwise code 1 strength 0.080579 strength_error 0.004179 order 0.00113034 order_error 0.00970251 upflow_r 4.25
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.248 bulk_rows 14 bulk_z 1.25 7.75 bulk_top 7.95603 flux_threshold 0.00383328
# inner wall: free band_edge_r 5.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0142028 error 0.00199935
# outer wall: carries band_edge_r 12.5 rows 14 down 12 up 2 confidence 1 mean_down_flux 0.0191664 error 0.00302944
# cells: 2 roll 1 eddy 0 cell 1
# cell 1: clockwise roll psi 0.080579 error 0.004179 r 10.5 z 5.25 extent_r 4.5 12.5 extent_z 1.75 9.75 centre 9.22825 6.21553 edges 249 height_share 0.9286 touches inner,outer,base
# cell 2: counterclockwise cell psi -0.0277896 error 0.00215279 r 13.5 z 2.75 extent_r 13.5 13.5 extent_z 1.25 8.75 centre 13.5 4.09467 edges 16 height_share 1 touches outer,base
# extremes: positive psi 0.080579 error 0.004179 r 10.5 z 5.25 negative psi -0.0277896 error 0.00215279 r 13.5 z 2.75
# walls: e_iw 0.62 e_ow 0.79 equal-dissipation e_ow (Eq. 5) 0.908276
# contacts grains: collisions 12832884 tc_elastic_share 0.000220839 graze_share 0 dissipated 7020480.725 e_set 0.91 e_energy 0.9100223076 e_collision 0.9100198755
# contacts base: collisions 3910197 tc_elastic_share 0.186607 graze_share 0.00148202 dissipated 4871661.737 e_set 0.91 e_energy 0.9100110254 e_collision 0.9267946128
# contacts inner: collisions 645371 tc_elastic_share 0.000117762 graze_share 0 dissipated 1399044.467 e_set 0.62 e_energy 0.6200651623 e_collision 0.6200447495
# contacts outer: collisions 2936930 tc_elastic_share 0.000608085 graze_share 0.171287 dissipated 3829280.485 e_set 0.79 e_energy 0.7901005429 e_collision 0.7901276978
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.0841745 0.002599 1.7614384 0.004171 1.0852169 0.002205 1.76051 0.004132
2 4.75 1.2130235 0.002675 1.756409 0.002891 1.2144792 0.001953 1.7563299 0.002887
3 5.25 1.2875088 0.003436 1.8035189 0.00255 1.2890183 0.002475 1.8034222 0.002557
4 5.75 1.3418787 0.003214 1.8678934 0.003846 1.344977 0.002231 1.8678413 0.003845
5 6.25 1.3902093 0.002326 1.9065886 0.004708 1.3923172 0.001624 1.9065855 0.004718
6 6.75 1.4191497 0.002428 1.938815 0.004953 1.4203512 0.001866 1.9387903 0.004949
7 7.25 1.4354686 0.002139 1.9601591 0.00493 1.4364368 0.002285 1.9600845 0.004919
8 7.75 1.4486238 0.002655 1.9718598 0.003537 1.4495665 0.002395 1.971636 0.003541
9 8.25 1.4556676 0.002387 1.9772639 0.002452 1.4557055 0.001808 1.97713 0.002457
10 8.75 1.4522524 0.001987 1.9863123 0.003902 1.4556664 0.001338 1.9860897 0.003898
11 9.25 1.451304 0.001994 1.9690837 0.004416 1.4528154 0.001667 1.968979 0.004413
12 9.75 1.4370507 0.001754 1.9567985 0.003689 1.4376395 0.001523 1.9567154 0.003687
13 10.25 1.4220154 0.002583 1.9433702 0.002101 1.4221397 0.001545 1.943352 0.0021
14 10.75 1.4043811 0.001589 1.9270836 0.003094 1.4024608 0.00129 1.9270784 0.003102
15 11.25 1.3792385 0.001994 1.8965463 0.003132 1.3791875 0.001658 1.8965335 0.003137
16 11.75 1.3508388 0.002368 1.8641611 0.003099 1.3508836 0.001956 1.8640543 0.003096
17 12.25 1.3184427 0.002166 1.8226301 0.003819 1.3175169 0.001812 1.8222645 0.003809
18 12.75 1.2797814 0.002086 1.7708706 0.003269 1.2783752 0.001904 1.770399 0.003278
19 13.25 1.2316585 0.002187 1.7423995 0.003295 1.23219 0.001884 1.7420783 0.003319
20 13.75 1.1777091 0.001988 1.797432 0.003232 1.1763255 0.001427 1.7972915 0.003224
21 14.25 nan nan nan nan nan nan nan nan
