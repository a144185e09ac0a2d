defaults:
  - _self_
  - override hydra/job_logging: stdout
# IQ-Learn (Garg et al. 2021) for continuous actions (iq_learn_sac.py): a critic Q(s, a) trained by
# the inverse soft-Q objective and a tanh-Gaussian actor by SAC's actor loss on it; the env's reward is
# never read. Online (a replay buffer of the agent's transitions, the default) or offline (online=false:
# expert data only). iq_learn.py (Doors, discrete actions) reads config.yaml instead.
env: gym:Hopper-v5
seed: 0
online: true                  # false: expert data only (no env stepped but the evaluation's); loss.value must then be expert or v0
demos:
  path: null                  # null = the zoo expert's demonstrations
  n_trajectories: 1           # the paper's one-trajectory setting
  n_transitions: null
normalize: false              # true standardises by the expert's statistics (agent and expert alike)
absorbing: false              # true: DAC's absorbing states on termination (never on truncation); false: V(s') = 0 after a termination, as the authors' code (see README)
absorbing_indicator: 1.0      # the absorbing state's indicator feature (the DAC paper's 1), with absorbing=true
num_envs: 1
frames_per_batch: 8
total_frames: 200000
init_random_frames: 5000
utd_ratio: 1.0                # updates per env step
buffer_size: 1000000
batch_size: 256               # rows of each group per update: batch_size expert rows and batch_size replay rows
max_episode_steps: null
updates: 100000               # offline (online=false): the number of updates
policy:
  hidden_sizes: [256, 256]
  activation: relu
  distribution: tanh_normal
critic:
  hidden_sizes: [256, 256]
  activation: relu
loss:                         # ilrl.objectives.ContinuousIQLearnLoss kwargs
  gamma: 0.99
  temperature: 0.01           # α, fixed (the authors' MuJoCo setting)
  regularizer: chi2           # chi2 | tv (φ the identity)
  chi2_coef: 0.5              # the χ² regulariser r² / (4 chi2_coef)
  target_tau: 0.005           # V(s') from a Polyak-averaged target critic, θ' ← (1 − τ) θ' + τ θ (the authors' MuJoCo setting); null: from the critic itself
  value: v0                   # online (V(s) − γV(s') over both groups) | expert (over the expert's rows) | v0 ((1 − γ) V over the expert's states)
  chi2_actions: replay         # the χ² term on the agent's states at the replay actions (replay) or at the actor's fresh ones (actor)
  num_qvalue_nets: 2           # twin critics: V(s) and the actor read their minimum (the authors' DoubleQCritic); 1: one critic
actor_optim:
  name: adam
  lr: 0.00003                 # the authors' MuJoCo actor learning rate
critic_optim:
  name: adam
  lr: 0.0003
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 10000             # online: env steps; offline: updates. Every evaluation starts from the same states (eval seed = seed + 1000)
eval_episodes: 10
eval_num_envs: 5
run_dir: null
runs_root: runs
resume: false
logger: csv
wandb_mode: offline
checkpoint_every: 5000
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
