# The four-layer phase map (N = 2644, docs/physics.rst section 2) as a sweep
# of tools/annulus-sweep (docs/annulus_sweep.rst), on this machine or on a
# Slurm cluster, one array task per point:
#
#   tools/annulus-sweep run examples/sweeps/phase_map_four_layers.yaml --out DIR
#   tools/annulus-sweep run examples/sweeps/phase_map_four_layers.yaml --out DIR --backend slurm
#   tools/annulus-sweep status DIR      # done, running, pending, failed, missing
#   tools/annulus-sweep stop DIR        # cancel what is queued
#   tools/annulus-sweep resume DIR      # resubmit only what is not done
#
# On a cluster DIR and the repository (with its build) must be on the
# shared file system. The table (DIR/results.txt) and the phase diagram
# (DIR/results.png) are those of tools/annulus-phase-map.
description: four-layer phase map, 9 x 9 wall restitutions from 0.2 to 1.0

# The scene, relative to this file; its keys and units: docs/annulus_edmd.rst.
scene: ../scenes/phase_map_four_layers.yaml
engine: edmd             # hard spheres; lammps: soft spheres (see the user guide)
seed: 1                  # the same seed for every point

# Overrides of every point (any scene key, as annulus-edmd --set takes it).
set:
  run.averaging: {periods: 1500}     # 30 s; keep 20 or more blocks
  binning.block: 500
  output.log_interval: {periods: 10} # log rows for the power terms

# The swept keys: the grid is their product (81 points).
grid:
  restitution.inner: {from: 0.2, to: 1.0, count: 9}
  restitution.outer: {from: 0.2, to: 1.0, count: 9}

# sbatch settings of every point (one array task per point); adapt them to
# your cluster. A four-layer point took 13 to 17 s of one core on the
# project's machine (examples/phase-map/four_layers/log.txt).
slurm:
  time: "0:10:00"        # per point, with a wide margin
  mem: 1G                # per point
  cpus_per_task: 1       # annulus-edmd is single-threaded
  throttle: 40           # array tasks running at once (--array=...%40)
  # partition: short
  # account: my-project
  # qos: normal
  # options: ["--mail-type=END", "--constraint=skylake"]
