defaults:
  - _self_
  - override hydra/job_logging: stdout
# DAC (Kostrikov et al. 2019): discriminator reward computed at replay-buffer sample time (never
# stale), absorbing states on termination; SAC (dac_sac.py) or TD3 (dac_td3.py) as the generator.
# Both scripts read this file; each reads its generator's sub-config (sac: or td3:).
env: gym:InvertedPendulum-v5
seed: 0
method: gail                  # gail: a classifier D's logit -> reward.form | airl: AIRLLoss (off-policy AIRL; SAC only)
demos:
  path: null                  # null = the zoo expert's demonstrations
  float64_to_float32: false  # true: cast float64 data float32 cannot hold (beyond its range); see docs/guides/data.md
  n_trajectories: 10
  n_transitions: null
normalize: false             # true standardises by the expert's statistics: on InvertedPendulum one expert feature has std 0.014, so the learner's falling states become inputs of ~70 (see README)
absorbing: true               # absorbing states on termination (never on truncation)
absorbing_entropy: false      # dac_sac.py: credit SAC's entropy bonus in the absorbing state too (true = plain SAC; it pays the policy for falling over, see README)
absorbing_indicator: 10.0     # the absorbing state's indicator feature (1 in the paper; at 1 a gradient-penalised D rated Hopper's absorbing state above the agent's states, see README)
num_envs: 1
frames_per_batch: 8
total_frames: 20000
init_random_frames: 1000
utd_ratio: 1.0               # update-to-data ratio: actor-critic (+ discriminator) updates per env step
buffer_size: 1000000
batch_size: 256               # actor-critic batch
expert_mix: 0.0               # fraction of each actor-critic batch replaced by expert transitions (absorbing ones included with absorbing=true), rewarded by the same sample-time transform
max_episode_steps: null
policy:
  hidden_sizes: [256, 256]
  activation: relu
  distribution: tanh_normal   # SAC's actor; TD3's actor is deterministic and ignores it
critic:
  hidden_sizes: [256, 256]
  activation: relu
sac:                          # ilrl.rl.SACUpdater kwargs (dac_sac.py)
  gamma: 0.99
  tau: 0.005
  lr: 0.0003
  alpha_init: 1.0
  target_entropy: auto
td3:                          # ilrl.rl.TD3Updater kwargs (dac_td3.py)
  gamma: 0.99
  tau: 0.005
  lr: 0.0003
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
exploration_noise: 0.1        # dac_td3.py: std of the Gaussian action noise while collecting
discriminator:                # method=gail: ilrl.modules.make_discriminator
  input: state_action
  hidden_sizes: [64, 64]
  activation: tanh
airl:                         # method=airl: g(s, a) (g(s) with state_only) and h(s), f = g + γ h(s') - h(s), γ = sac.gamma
  state_only: false
  reward_hidden_sizes: [64, 64]
  shaping_hidden_sizes: [64, 64]
  activation: tanh
  reward: f                   # the sample-time reward reads f(s, a, s') or g (g: the disentangled reward); never the logit f - log π, whose stored log π is the behaviour policy's
discriminator_loss:           # DiscriminatorLoss (AIRLLoss with method=airl) kwargs; loss: any of DiscriminatorLoss's losses
  loss: logistic
  gradient_penalty: 10.0
  gp_target: 1.0
  gp_mode: interpolate
  entropy_bonus: 0.0
  weight_decay: 0.0
discriminator_optim:
  lr: 0.0003
  every: 1                    # one discriminator step per this many SAC updates
  batch_size: 256
reward:
  form: gail                  # gail | airl | log_d | fairl | ap, of the discriminator's logit (method=airl: of f or g; airl = the value itself, Fu et al.'s reward)
  clip: null
bc_warm_start:                # BC of the actor on the demonstrations before collection (skipped when resuming from a checkpoint)
  updates: 0                  # > 0: that many Adam steps (max likelihood for SAC's actor, MSE for TD3's)
  lr: 0.001
  batch_size: 256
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
logger: csv             # csv | wandb | tensorboard | mlflow | none
wandb_mode: offline     # offline | online | disabled; the WANDB_MODE environment variable wins
project: ilrl           # the tracker's project (wandb, mlflow); group, tags, run_name as wandb.init takes them
group: null
tags: []
run_name: null          # null: <algo>-<env>-seed<N>
record_video: false     # MuJoCo / dm-control: one evaluation episode of the final policy as a GIF (and to the logger)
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
