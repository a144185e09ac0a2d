defaults:
  - _self_
  - override hydra/job_logging: stdout
# PPO with the environment's reward (the forward-RL baseline on Doors of
# "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning").
env: doors
seed: 0
num_envs: 64                 # envs stepped together (Doors: one tensor step moves all of them)
frames_per_batch: 2048       # env steps per PPO iteration, over all envs
total_frames: 800000
normalize: false
reward_model: null           # an airl_ppo run folder: train on its learnt reward (reward transfer)
reward_part: g               # g (the disentangled reward) | f (the shaped one)
policy:
  hidden_sizes: [64, 64]
  activation: tanh
  distribution: null
  max_scale: null              # e.g. 0.6: cap the Gaussian's scale (pre-tanh), so PPO cannot grow it past that
  encoding: grid
critic:
  hidden_sizes: [64, 64]
  activation: tanh
  encoding: grid
ppo:                         # ilrl.rl.PPOUpdater kwargs
  gamma: 0.99
  lmbda: 0.95
  clip_epsilon: 0.2
  entropy_coeff: 0.01
  critic_coeff: 0.5
  normalize_advantage: true
  epochs: 4
  minibatch_size: 256
  lr: 0.0003
  max_grad_norm: 0.5
  anneal_lr: false             # true: lr falls linearly to 0 over the run
  compile: auto                # torch.compile each minibatch step where a C++ compiler works (~3x faster on CPU); true | false (eager)
  target_kl: null              # e.g. 0.02: end an update after the epoch whose KL from the batch's policy passes it
  diagnostics: epoch           # clip_fraction, kl, ESS, ... on the last minibatch of each epoch | minibatch (every one)
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 20               # PPO iterations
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
record_video: false     # MuJoCo / dm-control: one evaluation episode of the final policy as a GIF (and to the logger)
checkpoint_every: 20
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
