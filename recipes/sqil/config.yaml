defaults:
  - _self_
  - override hydra/job_logging: stdout
# SQIL (Reddy et al. 2020) on SAC (sqil_sac.py): balanced batches of expert transitions rewarded 1
# and replay transitions rewarded 0, absorbing states on termination (DAC's). sqil_dqn.py (Doors,
# discrete actions) reads sqil_dqn.yaml instead.
env: gym:InvertedPendulum-v5
seed: 0
demos:
  path: null                  # null = the zoo expert's demonstrations
  n_trajectories: 10
  n_transitions: null
normalize: false              # true standardises by the expert's statistics (agent and expert alike)
absorbing: true               # absorbing states on termination (never on truncation); expert absorbing rows are rewarded 1, the agent's 0
absorbing_entropy: false      # credit SAC's entropy bonus in the absorbing state too (true = plain SAC)
absorbing_indicator: 1.0      # the absorbing state's indicator feature (the DAC paper's 1)
num_envs: 1
frames_per_batch: 8
total_frames: 20000
init_random_frames: 1000
utd_ratio: 1.0                # update-to-data ratio: SAC updates per env step
buffer_size: 1000000
batch_size: 256               # SAC batch: expert_fraction of it expert rows (reward 1), the rest replay rows (reward 0)
expert_fraction: 0.5          # SQIL's balanced batches (λ_samp = 1)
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
eval_every: 2000              # env steps; every evaluation starts from the same states (eval seed = seed + 1000)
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
