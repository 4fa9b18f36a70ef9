# Template of the four-layer phase map of docs/physics.rst section 2: 2644 grains,
# A_0* = 0.302 at 50 Hz; the wall restitutions are swept (about 0.2 to 1.0;
# values above 1 are accepted), one run per point, e.g.
#   for ei in 0.2 0.4 0.6 0.8 1.0; do for eo in 0.2 0.4 0.6 0.8 1.0; do
#     annulus-edmd phase_map_four_layers.yaml -q -o run/ei$ei-eo$eo \
#       --set restitution.inner=$ei --set restitution.outer=$eo
#   done; done
# Keys, units and defaults: docs/annulus_edmd.rst.
description: phase map, four layers (template; sweep restitution.inner and .outer)

grains:
  diameter: 0.005          # m
  mass: 1.874e-4           # kg
  count: 2644

domain:
  type: annulus
  inner_radius: {sigma: 3.5}
  outer_radius: {sigma: 14.5}

drive:
  shape: sawtooth
  amplitude: {sigma: 0.302}
  frequency: 50            # Hz

restitution:
  grain: 0.91
  base: 0.91
  inner: 0.6               # swept
  outer: 0.6               # swept

seed: 1

initial:
  height: [{sigma: 0.5}, {sigma: 20}]
  velocity_sd: {sqrt_g_sigma: 1}

run:
  equilibration: {periods: 100}
  averaging: {periods: 1500}
  sample_interval: {periods: 0.1}

binning:
  dr: 0.5
  dz: 0.5
  z_hi: {sigma: 20}
  block: 500
  reduced: yes

output:
  log_interval: {periods: 100}
