# Showcase C of docs/physics.rst section 2: four random-loose-packed layers (2644
# grains) with an inner wall of restitution 0.2 and an outer wall of 0.6.
# Run:  annulus-edmd examples/scenes/showcase_C.yaml -o run/showcase_C
# Keys, units and defaults: docs/annulus_edmd.rst.
description: showcase C, four layers, e_iw 0.2, e_ow 0.6

grains:
  diameter: 0.005          # m
  mass: 1.874e-4           # kg
  count: 2644

domain:
  type: annulus
  inner_radius: {sigma: 3.5}
  outer_radius: {sigma: 14.5}

gravity: 9.81              # m/s^2

drive:
  shape: sawtooth
  amplitude: {sigma: 0.302}   # A_0* = 0.302
  frequency: 50               # Hz

restitution:
  grain: 0.91
  base: 0.91
  inner: 0.2
  outer: 0.6

tc: default
seed: 1

initial:
  height: [{sigma: 0.5}, {sigma: 20}]
  velocity_sd: {sqrt_g_sigma: 1}

run:
  equilibration: {periods: 250}         # 5 s
  averaging: {periods: 2500}            # 50 s
  sample_interval: {periods: 0.1}

binning:
  dr: 0.5                  # sigma
  dz: 0.5                  # sigma
  z_hi: {sigma: 20}
  block: 500               # 50 periods per block, 50 blocks
  reduced: yes

output:
  log_interval: {periods: 50}
