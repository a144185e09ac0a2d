defaults:
  - _self_
  - override hydra/job_logging: stdout
# PWIL (Dadashi et al. 2021) on SAC: the primal Wasserstein reward, each agent step coupled greedily
# with the expert's state-action pairs, computed at collection time and stored with the transition.
env: gym:Hopper-v5
seed: 0
demos:
  path: null                  # null = the zoo expert's demonstrations
  n_trajectories: 10
  n_transitions: null
normalize: true               # standardise the actor's and critic's inputs by the expert's statistics (PWIL's distance standardises on its own)
reward:                       # ilrl.rewards.PWILReward kwargs
  horizon: null               # T, the episode length: null = max_episode_steps, or 1000 (Gym MuJoCo's time limit) without one
  alpha: 5.0
  beta: 5.0
  state_only: false           # couple states only (the paper's learning-from-observations variant)
num_envs: 1
frames_per_batch: 8
total_frames: 200000
init_random_frames: 5000
utd_ratio: 1.0                # update-to-data ratio: SAC updates per env step
buffer_size: 1000000
batch_size: 256
max_episode_steps: null
policy:
  hidden_sizes: [256, 256]
  activation: relu
  distribution: tanh_normal
critic:
  hidden_sizes: [256, 256]
  activation: relu
sac:                          # ilrl.rl.SACUpdater kwargs
  gamma: 0.99
  tau: 0.005
  lr: 0.0003
  alpha_init: 1.0
  target_entropy: auto
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 10000             # env steps; every evaluation starts from the same states (eval seed = seed + 1000)
eval_episodes: 5
eval_num_envs: 5
run_dir: null
runs_root: runs
resume: false
logger: csv
wandb_mode: offline
checkpoint_every: 1000
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
