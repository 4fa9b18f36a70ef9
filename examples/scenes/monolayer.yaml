# Monolayer of glass beads in the vibrated annulus: the experiment comparison
# of docs/physics.rst section 2 (661 beads of 5 mm, one random-loose-packed layer,
# walls of 17.5 and 72.5 mm, symmetric sawtooth of 1.12 mm at 50 Hz).
# Run:  annulus-edmd examples/scenes/monolayer.yaml -o run/monolayer
# The experiment itself: a sinusoid of 1.24 mm and an inner wall of 0.62,
#   --set drive.shape=sine --set drive.amplitude=1.24e-3 --set restitution.inner=0.62
# Keys, units and defaults: docs/annulus_edmd.rst.
description: monolayer (experiment comparison), docs/physics.rst section 2

grains:
  diameter: 0.005          # m
  mass: 1.874e-4           # kg
  count: 661

domain:
  type: annulus
  inner_radius: 0.0175     # m (3.5 sigma)
  outer_radius: 0.0725     # m (14.5 sigma)

gravity: 9.81              # m/s^2

drive:
  shape: sawtooth          # symmetric triangle wave, base speed 4 A f
  amplitude: 1.12e-3       # m
  frequency: 50            # Hz
  phase: 0                 # rad

restitution:
  grain: 0.91
  base: 0.91
  inner: 0.79
  outer: 0.79

tc: default                # TC model: the engine's default contact time
seed: 20251213

initial:
  height: [{sigma: 0.5}, {sigma: 6}]    # grain centres above the top of the stroke
  velocity_sd: {sqrt_g_sigma: 1}        # Maxwellian, per component

run:
  equilibration: {periods: 100}         # 2 s
  averaging: {periods: 1500}            # 30 s
  sample_interval: {periods: 0.1}       # 10 samples per period

binning:
  dr: 0.5                  # sigma
  dz: 0.5                  # sigma
  z_hi: {sigma: 10}
  weighting: centre
  block: 500               # 50 periods per block, 30 blocks
  min_weight: 10
  reduced: yes

output:
  directory: .
  fields: fields.txt
  log: log.edmd
  snapshot: final.snapshot
  data_file: final.data
  equilibrated_data_file: equilibrated.data
  log_interval: {periods: 50}
