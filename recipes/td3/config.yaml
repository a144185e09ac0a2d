defaults:
  - _self_
  - override hydra/job_logging: stdout
# TD3 with the environment's reward (experts for the zoo; the DAC generator).
env: gym:Pendulum-v1
seed: 0
num_envs: 1                  # simulators behind one TorchRL env
frames_per_batch: 8          # env steps (over all envs) between update rounds
total_frames: 20000
init_random_frames: 1000
utd_ratio: 1.0               # gradient updates per env step
buffer_size: 1000000
batch_size: 256
max_episode_steps: null
policy:
  hidden_sizes: [256, 256]
  activation: relu
critic:
  hidden_sizes: [256, 256]
  activation: relu
td3:                         # ilrl.rl.TD3Updater kwargs
  gamma: 0.99
  tau: 0.005
  lr: 0.0003
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
exploration_noise: 0.1          # std of the Gaussian action noise while collecting
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 5000             # env steps
snapshots: false             # keep the actor at every evaluation (the expert zoo's weaker snapshots)
eval_episodes: 5
eval_num_envs: 5
run_dir: null
runs_root: runs
resume: false
logger: csv             # csv | wandb | tensorboard | mlflow | none
wandb_mode: offline     # offline | online | disabled; the WANDB_MODE environment variable wins
project: ilrl           # the tracker's project (wandb, mlflow); group, tags, run_name as wandb.init takes them
group: null
tags: []
run_name: null          # null: <algo>-<env>-seed<N>
record_video: false     # MuJoCo / dm-control: one evaluation episode of the final policy as a GIF (and to the logger)
checkpoint_every: 5000       # collection iterations
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
