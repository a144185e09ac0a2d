defaults:
  - _self_
  - override hydra/job_logging: stdout
# VILD ("Variational Imitation Learning with Diverse-quality Demonstrations", Tangkaratt, Han, Khan & Sugiyama 2020) on PPO,
# on the noisy-demonstration builder's sets with each transition's demonstrator (label_demonstrators).
env: gym:InvertedPendulum-v5
env_options:                  # keyword arguments of the env (ilrl.envs.make_env); null: left out
  max_episode_steps: null     # the episodes' time limit (null: the env's own)
  starts: null                # highway:racetrack-*: lap fractions in [0, 1) the episodes start from (null: anywhere)
eval_env_options:             # the eval env's, over env_options (e.g. start positions held out from the demonstrations)
  max_episode_steps: null
  starts: null
seed: 0
loss: logistic                 # the discriminator's margin loss (logistic: GAIL's BCE, VILD's "BCE" variant; wasserstein: its "linear" one)
demos:                         # ilrl.experts.build_noisy_demonstrations (label_demonstrators is forced on)
  path: null                   # a saved set with a demonstrator field: the keys below are then ignored
  noise_rate: 0.4              # fraction of non-expert samples
  n_expert_samples: 10000
  noise: gaussian              # gaussian (one demonstrator per std below) | snapshots (one per zoo snapshot)
  snapshots: null
  action_noise_std: [0.1, 0.25, 0.5, 1.0]   # noise=gaussian: one demonstrator per std (action units)
  unit: segment
  segment_length: 50
  counts: fraction
  seed: null                   # null: the run's seed
normalize: false
num_envs: 8
frames_per_batch: 2048
total_frames: 200000
policy:
  hidden_sizes: [64, 64]
  activation: tanh
  distribution: null
  max_scale: null
  encoding: grid
critic:
  hidden_sizes: [64, 64]
  activation: tanh
  encoding: grid
ppo:
  gamma: 0.99
  lmbda: 0.95
  clip_epsilon: 0.2
  entropy_coeff: 0.0
  critic_coeff: 0.5
  normalize_advantage: true
  epochs: 10
  minibatch_size: 256
  lr: 0.0003
  max_grad_norm: 0.5
  anneal_lr: false
  compile: auto                # torch.compile each minibatch step where a C++ compiler works (~3x faster on CPU); true | false (eager)
  target_kl: null
discriminator:                 # r(s, a): ilrl.modules.make_discriminator
  input: state_action          # VILD's reward reads the (clean) action
  hidden_sizes: [64, 64]
  activation: tanh
  encoding: grid
discriminator_loss:
  gradient_penalty: 10.0       # VILD's code: 10
  gp_target: 1.0
  gp_mode: interpolate
posterior:                     # q(a | s, u, k): ilrl.modules.make_clean_action_posterior
  hidden_sizes: [64, 64]
  activation: tanh
vild:                          # ilrl.objectives.VILDLoss
  importance_weighting: true   # VILD's truncated importance weights on the expert term
  posterior_entropy_coef: 0.0001   # α (VILD's code: the RL learner's entropy coefficient)
  posterior_reward_coef: 1.0   # β, the reward's weight in q's bound (VILD's code: 1 / psi_coef = 1)
  initial_noise_std: 0.6065    # √c_k at the start (VILD's code: c = e^-1)
  min_noise_std: 0.001
vild_optim:
  discriminator_lr: 0.001      # as the rilco recipe's classifiers
  posterior_lr: 0.0003         # VILD's code: 3e-4
  noise_lr: 0.01               # VILD's code: 3e-4 over far more steps (README)
  batch_size: 128
  updates_per_iteration: 8     # VILD steps per PPO iteration
  posterior_cloning_updates: 1000   # VILD's code: 1,000 steps of q's warm start
reward:
  form: gail                   # gail | airl | log_d | fairl | ap, of the logit (also the reward in q's bound)
  clip: null
  env_coef: 0.0
bc_warm_start:                 # BC steps of π on the noisy set before the loop (not in VILD)
  updates: 0
  lr: 0.001
  batch_size: 64
  critic_iterations: 0         # > 0: the first PPO iterations train the critic alone
collector:
  backend: direct
  num_workers: 2
  sync: true
  cpus_per_worker: 1
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null
  rewards_on: learner
eval_every: 10
eval_episodes: 10
eval_num_envs: 10
run_dir: null
runs_root: runs
resume: false
logger: csv
wandb_mode: offline
project: ilrl
group: null
tags: []
run_name: null
record_video: false
checkpoint_every: 20
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
