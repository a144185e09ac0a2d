defaults:
  - _self_
  - override hydra/job_logging: stdout
# Sample complexity of tabular imitation ("Imitation Learning: An Introduction", lecture). Every key is read by
# recipes/tabular/sample_complexity.py; override on the command line, e.g.
# `python recipes/tabular/sample_complexity.py n_draws=40 instances=[reset_cliff]`.
seed: 0
quick: false                  # smoke-test sizes (see QUICK in the script); overrides the sizes below
instances: [reset_cliff, standard_imitation]
rho_kinds: [uniform, lower_bound]   # lower_bound: ilrl.envs.tabular.lower_bound_rho, rebuilt for every N
algorithms: [bc, vail, fem, gtal, mimic_md, tail]
estimators: [vail, mimic_md]      # exact sum_h ||d_est_h - d_h^E||_1 of eq. (2) and eq. (5)
n_states: 10                  # |S| (Reset Cliff: 9 good states + the bad one)
n_draws: 16                   # expert datasets drawn per point
n_bootstrap: 1000             # bootstrap replicates for the intervals of means and slopes
n_sweep:                      # imitation gap against N at a fixed horizon
  horizon: 20
  n_trajectories: [16, 32, 64, 128, 256, 512, 1024]
  fit_min: 128                # slopes fit the points with N >= fit_min (below, BC nears saturation, gap ~ H)
h_sweep:                      # imitation gap against H at a fixed N, per rho kind: N where BC's gap is
  n_trajectories:             # neither 0 (every state seen) nor saturated (~H) over the horizons
    uniform: 32
    lower_bound: 512
  horizons: [5, 10, 20, 40]
  fit_min: 5
solver:
  fem_iterations: 100
  gtal_iterations: 100
  tail_iterations: 300
# run machinery (ilrl.run)
run_dir: null
runs_root: runs
logger: none
progress: true
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
