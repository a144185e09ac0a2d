defaults:
  - _self_
  - override hydra/job_logging: stdout
# DAgger (Ross et al. 2011): BC on the demonstrations, then rounds of beta-mixture rollouts,
# expert relabelling of every visited state, aggregation and retraining.
env: doors
seed: 0
demos:
  path: null
  float64_to_float32: false  # true: cast float64 data float32 cannot hold (beyond its range); see docs/guides/data.md
  n_trajectories: null
  n_transitions: auto   # auto: Doors' zoo set cut to its first 240 pairs (the Hands-On Imitation Learning blog's low-data protocol), every other set whole; null: whole
normalize: false
policy:
  hidden_sizes: [64, 64]
  activation: tanh
  distribution: null
  encoding: grid
loss:
  entropy_coef: 0.0
optim:
  name: adam
  lr: 0.001
  weight_decay: 0.0
batch_size: 64
dagger:
  rounds: 6                 # rounds of collection after the initial BC fit
  frames_per_round: 480     # env steps per round (Doors: 15 episodes)
  num_envs: 15              # envs stepped together while collecting (random start columns)
  updates_per_round: 1000   # BC updates after each aggregation (and for the initial fit)
  beta:
    kind: exponential       # constant | linear | exponential
    beta0: 0.5              # beta of the first collection round
    decay: 0.5
collector:                     # ilrl.collectors.backends.build_collector (each round's collection)
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the collection envs
  sync: true
  cpus_per_worker: 1
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null
eval_episodes: 10
eval_num_envs: 10
run_dir: null
runs_root: runs
resume: false
logger: csv             # csv | wandb | tensorboard | mlflow | none
wandb_mode: offline     # offline | online | disabled; the WANDB_MODE environment variable wins
project: ilrl           # the tracker's project (wandb, mlflow); group, tags, run_name as wandb.init takes them
group: null
tags: []
run_name: null          # null: <algo>-<env>-seed<N>
checkpoint_every: 500
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
