defaults:
  - _self_
  - override hydra/job_logging: stdout
# RIL-Co ("Robust Imitation Learning from Noisy Demonstrations", Tangkaratt et al. 2021) on PPO, and the paper's adversarial baselines on the
# same noisy demonstrations: method=gail with loss=logistic | unhinged | ap, FAIRL by reward.form.
env: gym:InvertedPendulum-v5
env_options:                  # keyword arguments of the env (ilrl.envs.make_env); null: left out
  max_episode_steps: null     # the episodes' time limit (null: the env's own)
  starts: null                # highway:racetrack-*: lap fractions in [0, 1) the episodes start from (null: anywhere)
eval_env_options:             # the eval env's, over env_options (e.g. start positions held out from the demonstrations)
  max_episode_steps: null
  starts: null
seed: 0
method: rilco                  # rilco | gail (BC: the bc recipe on demos.path, see experiments/rilco/compare.py)
loss: ap                       # margin loss of the classifier(s): ap | unhinged | sigmoid | ramp | normalized_logistic | logistic
demos:                         # ilrl.experts.build_noisy_demonstrations
  path: null                   # a saved set (a sweep's shared data): the keys below are then ignored
  noise_rate: 0.4              # fraction of non-expert samples (counts: fraction | ril_co)
  n_expert_samples: 10000      # the paper: 10,000 expert samples
  noise: snapshots             # snapshots (the zoo's weaker policies) | gaussian (action noise)
  snapshots: null              # null: all of the zoo's snapshots
  action_noise_std: [0.1, 0.25, 0.5, 1.0]   # noise=gaussian: one source per std (action units)
  unit: segment                # segment | trajectory | transition (how non-expert samples are drawn)
  segment_length: 50           # RIL-Co's code: 50-pair sub-trajectories
  counts: fraction
  seed: null                   # null: the run's seed
normalize: false               # fit the one observation normalizer on the (noisy) demonstrations
num_envs: 8
frames_per_batch: 2048
total_frames: 200000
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
  entropy_coeff: 0.0
  critic_coeff: 0.5
  normalize_advantage: true
  epochs: 10
  minibatch_size: 256
  lr: 0.0003
  max_grad_norm: 0.5
  anneal_lr: false             # true: lr falls linearly to 0 over the run
  compile: auto                # torch.compile each minibatch step where a C++ compiler works (~3x faster on CPU); true | false (eager)
  target_kl: null              # e.g. 0.02: end an update after the epoch whose KL from the batch's policy passes it
discriminator:                 # ilrl.modules.make_discriminator (method=rilco builds two)
  input: state_action
  hidden_sizes: [64, 64]       # the paper: 2 x 64 tanh for every network
  activation: tanh
  encoding: grid
discriminator_loss:            # shared by DiscriminatorLoss and RILCoLoss
  gradient_penalty: 10.0       # the paper: gradient penalty 10
  gp_target: 1.0
  gp_mode: interpolate
rilco:                         # ilrl.objectives.RILCoLoss
  mixture: 0.5                 # λ of ρ_π^λ = λ ρ_N + (1 - λ) ρ_π
  mixture_warmup_updates: 0    # > 0: λ rises linearly from 0 (GAIL) over this many classifier updates
  pseudo_label_size: null      # null: discriminator_optim.batch_size (the code's batch size)
  pseudo_label_threshold: 0.0
co_training:
  candidate_ratio: 5           # candidates per expert sample in each half (the code's b_size_multiplier)
  candidate_min_step: 0        # > 0: candidates only from transitions at this step of their episode or later (not in RIL-Co)
discriminator_optim:
  lr: 0.001                    # RIL-Co's code: 1e-3
  updates_per_iteration: 8     # classifier steps per PPO iteration
  batch_size: 128              # RIL-Co's code: 128 (expert, policy and pseudo-label samples per step)
  policy_buffer_size: 0        # > 0: policy samples from a replay buffer of past batches
reward:
  form: gail                   # gail | airl | log_d | fairl | ap (of the policy's logit; ap = ℓ_AP(-z), bounded: RIL-Co's code with loss=ap)
  clip: null
  env_coef: 0.0                # reward augmentation: + env_coef * env reward
  combine: mean                # rilco: the policy's logit from the two classifiers: mean | min | first
policy_average_decay: null      # e.g. 0.98: also evaluate an exponential moving average of the policy's weights, and report it at the end (ilrl.rl.averaging)
bc_warm_start:
  updates: 0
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
eval_every: 10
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
