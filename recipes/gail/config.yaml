defaults:
  - _self_
  - override hydra/job_logging: stdout
# GAIL (Ho & Ermon 2016) on PPO: a discriminator between expert and policy transitions, its
# reward written by DiscriminatorReward on every collected step.
env: doors
env_options:                  # keyword arguments of the env (ilrl.envs.make_env); null: left out
  max_episode_steps: null     # the episodes' time limit (null: the env's own)
  starts: null                # highway:racetrack-*: lap fractions in [0, 1) the episodes start from (null: anywhere)
eval_env_options:             # the eval env's, over env_options (e.g. start positions held out from the demonstrations)
  max_episode_steps: null
  starts: null
seed: 0
demos:
  path: null
  float64_to_float32: false  # true: cast float64 data float32 cannot hold (beyond its range); see docs/guides/data.md
  n_trajectories: null
  n_transitions: auto          # auto: Doors' zoo set cut to its first 240 pairs (the Hands-On Imitation Learning blog's low-data protocol), every other set whole; null: whole
normalize: false               # fit the one observation normalizer on the demonstrations
num_envs: 64
frames_per_batch: 2048
total_frames: 800000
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
ppo:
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
discriminator:                 # ilrl.modules.make_discriminator
  input: state_action
  hidden_sizes: [64, 64]
  activation: tanh
  encoding: grid
discriminator_loss:            # ilrl.objectives.DiscriminatorLoss
  loss: logistic
  gradient_penalty: 0.0
  gp_target: 1.0
  gp_mode: interpolate
  entropy_bonus: 0.0
  weight_decay: 0.0
discriminator_optim:
  lr: 0.0003
  updates_per_iteration: 4     # discriminator steps per PPO iteration
  batch_size: 256              # expert and policy samples per discriminator step (each)
  policy_buffer_size: 0        # > 0: policy samples from a replay buffer of past batches
reward:
  form: gail                   # gail | airl | log_d | fairl | ap
  clip: null
  env_coef: 0.0                # reward augmentation: + env_coef * env reward
policy_average_decay: null      # e.g. 0.98: also evaluate an exponential moving average of the policy's weights, and report it at the end (ilrl.rl.averaging)
bc_warm_start:
  updates: 0                   # > 0: BC on the demonstrations before adversarial training
  lr: 0.001
  batch_size: 64               # demonstration samples per BC step
  critic_iterations: 0         # > 0: the first PPO iterations train the critic alone (after a BC warm start, so its random values do not undo the cloning)
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
  rewards_on: learner          # learner | workers: where the discriminator reward is computed (README)
eval_every: 20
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
