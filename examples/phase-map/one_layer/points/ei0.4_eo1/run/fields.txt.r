# USER-ANNULUS fields, format 2: radial temperature profiles over a height band
# source: annulus-edmd
# time: 32
# grid (box units): nr 22 nz 20 ntheta 1 r 0.0175 0.0725 z 0 0.05 axis 0 0
# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / (m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); sigma 0.005 m 0.0001874 g 9.81
# grains (box units): diameter 0.005 mass 0.0001874
# samples: 15000 blocks: 30 samples_per_block: 500 weighting: centre min_weight: 10
# window (time units): start 2 block_duration 1
# rolls: counterclockwise code 2 strength -0.215699 strength_error 0.0216768 order 1 order_error 0 upflow_r 13.75
# roll criterion: wall_band 2 bulk_fraction 0.9 height_fraction 0.5 flux_fraction 0.2 significance 3 cell_significance 5
# roll rows: z_min 1.302 bulk_rows 14 bulk_z 1.75 8.25 bulk_top 8.56706 flux_threshold 0.0120127
# inner wall: carries band_edge_r 5.5 rows 14 down 13 up 1 confidence 1 mean_down_flux 0.0600633 error 0.00974413
# outer wall: free band_edge_r 12.5 rows 14 down 0 up 14 confidence 0 mean_down_flux -0.0873161 error 0.0128485
# cells: 1 roll 1 eddy 0 cell 0
# cell 1: counterclockwise roll psi -0.215699 error 0.0216768 r 9 z 5.25 extent_r 5 13.5 extent_z 2.25 9.75 centre 9.23844 6.3304 edges 258 height_share 0.9286 touches inner,outer,base
# extremes: positive psi 0.0126821 error 0.00608418 r 4.5 z 1.75 negative psi -0.215699 error 0.0216768 r 9 z 5.25
# walls: e_iw 0.4 e_ow 1 equal-dissipation e_ow (Eq. 5) 0.855172
# contacts grains: collisions 560159 tc_elastic_share 0.000144602 graze_share 0 dissipated 521017.6656 e_set 0.91 e_energy 0.9100163979 e_collision 0.9100130142
# contacts base: collisions 127880 tc_elastic_share 6.25586e-05 graze_share 0 dissipated 172779.1135 e_set 0.91 e_energy 0.9100045268 e_collision 0.9100056303
# contacts inner: collisions 45110 tc_elastic_share 4.43361e-05 graze_share 0 dissipated 155355.1516 e_set 0.4 e_energy 0.4000217692 e_collision 0.4000266016
# contacts outer: collisions 132014 tc_elastic_share 0 graze_share 0 dissipated 0 e_set 1 e_energy 1 e_collision 1
# band: z from 2.5 to 5
# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err
0 3.75 nan nan nan nan nan nan nan nan
1 4.25 1.548422 0.01759 2.8186684 0.03627 1.5613562 0.0162 2.8181953 0.03615
2 4.75 1.8631418 0.01749 2.7646929 0.02732 1.8604227 0.014 2.7621607 0.02753
3 5.25 2.0622395 0.02148 2.8182575 0.02577 2.0567296 0.01612 2.8163205 0.0261
4 5.75 2.1897615 0.02471 2.9287443 0.02849 2.1864538 0.0197 2.9261135 0.02863
5 6.25 2.2739977 0.01996 2.9814322 0.0313 2.2810123 0.01597 2.9789134 0.03169
6 6.75 2.3444909 0.02592 3.0563833 0.03137 2.3562343 0.01836 3.0553626 0.03149
7 7.25 2.4391456 0.02731 3.1558705 0.02819 2.451194 0.01739 3.1551228 0.02825
8 7.75 2.453811 0.01967 3.1783903 0.02716 2.4725783 0.01591 3.1779937 0.02688
9 8.25 2.4931388 0.02243 3.2012857 0.02699 2.498979 0.01654 3.2012308 0.02734
10 8.75 2.5701752 0.01815 3.2174479 0.02351 2.5500081 0.01609 3.2173075 0.02372
11 9.25 2.5965053 0.01729 3.2652896 0.0227 2.5858016 0.01299 3.2651567 0.02261
12 9.75 2.6076084 0.01516 3.2311853 0.02222 2.598345 0.01247 3.2311488 0.0221
13 10.25 2.6280754 0.01659 3.2772214 0.02369 2.628812 0.01253 3.2767987 0.02364
14 10.75 2.6302052 0.01577 3.3318092 0.0252 2.6291158 0.01284 3.3314575 0.02505
15 11.25 2.6546359 0.02048 3.3129956 0.02393 2.6541919 0.01601 3.3126716 0.02396
16 11.75 2.6810018 0.0175 3.3304158 0.01952 2.6897726 0.01775 3.330115 0.01945
17 12.25 2.6884116 0.01668 3.324515 0.02812 2.6996242 0.01508 3.3239906 0.02803
18 12.75 2.7105906 0.01543 3.3913378 0.02579 2.7205762 0.01491 3.3904377 0.02582
19 13.25 2.7423795 0.02034 3.4986962 0.035 2.7378614 0.01692 3.4977796 0.03488
20 13.75 2.750015 0.02222 3.5484817 0.02799 2.7436343 0.01654 3.5472067 0.02817
21 14.25 nan nan nan nan nan nan nan nan
