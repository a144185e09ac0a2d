defaults:
  - _self_
  - override hydra/job_logging: stdout
# DQN with the environment's reward (the off-policy forward-RL baseline on Doors of
# "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning").
env: doors
seed: 0
num_envs: 64                  # envs stepped together
frames_per_batch: 256         # env steps collected between updates (over all envs)
total_frames: 300000
init_random_frames: 5000
updates_per_batch: 4          # gradient steps per collected batch
buffer_size: 100000
batch_size: 256
critic:
  hidden_sizes: [128, 128]
  activation: relu
  encoding: grid
dqn:
  gamma: 0.99
  double_dqn: true
  loss_function: smooth_l1
  lr: 0.0001
  target_update_tau: 0.002    # soft (Polyak) target update per gradient step
  max_grad_norm: 10.0
exploration:
  eps_init: 1.0
  eps_end: 0.05
  annealing_frames: 150000
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 100               # collection iterations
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
checkpoint_every: 200
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
