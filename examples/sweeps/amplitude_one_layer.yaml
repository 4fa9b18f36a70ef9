# One key swept: the drive's amplitude in grain diameters, for one layer
# (N = 661) with a dissipative inner wall and an elastic outer one (the
# counterclockwise corner of the phase map), 7 points. The figure
# DIR/results.png draws the order parameter and the roll strength against
# the amplitude.
#
#   tools/annulus-sweep run examples/sweeps/amplitude_one_layer.yaml --out DIR -j 2
description: one layer, drive amplitude 0.2 to 0.5 sigma at e_iw 0.2, e_ow 1.0

scene: ../scenes/phase_map_one_layer.yaml
seed: 1

set:
  restitution.inner: 0.2
  restitution.outer: 1.0
  output.log_interval: {periods: 10}

grid:
  drive.amplitude: {from: 0.2, to: 0.5, count: 7, unit: sigma}

slurm:
  time: "0:10:00"
  mem: 500M
