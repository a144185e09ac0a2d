defaults:
  - _self_
  - override hydra/job_logging: stdout
# Behavioural cloning. Every key here is read by recipes/bc/bc.py; override on the command line,
# e.g. `python recipes/bc/bc.py policy.encoding=egocentric loss.entropy_coef=0.5 seed=3`.
env: doors
seed: 0
demos:
  path: null            # an ilrl set, an .hdf5 file (D4RL keys) or minari:<dataset-id>; null = the zoo expert (Doors: scripted)
  float64_to_float32: false  # true: cast float64 data float32 cannot hold (beyond its range); see docs/guides/data.md
  n_trajectories: null
  n_transitions: auto   # auto: Doors' zoo set cut to its first 240 pairs (the Hands-On Imitation Learning blog's low-data protocol), every other set whole; null: whole
  # Noisy demonstrations (ilrl.experts.build_noisy_demonstrations, the keys of recipes/rilco's demos.*):
  # noise_rate null = the clean set above; a rate in [0, 1) = the zoo expert's first n_expert_samples
  # transitions mixed with its weaker snapshots (or Gaussian action noise) at that rate, saved under
  # <run_dir>/demos, then cut by n_trajectories / n_transitions.
  noise_rate: null
  n_expert_samples: null  # null: all of the zoo expert's transitions
  noise: snapshots        # snapshots | gaussian
  snapshots: null         # null: all of the zoo's snapshots
  action_noise_std: [0.1, 0.25, 0.5, 1.0]
  unit: segment           # segment | trajectory | transition
  segment_length: 50
  counts: fraction        # fraction | ril_co
  seed: null              # null: the run's seed
normalize: false        # fit the observation normalizer on the demonstrations (use it on MuJoCo)
policy:
  hidden_sizes: [64, 64]
  activation: tanh
  distribution: null    # null = categorical (discrete) / tanh_normal (bounded continuous)
  encoding: grid        # Doors only: grid (the blog's flat grid) | egocentric
loss:
  entropy_coef: 0.0     # > 0: "BC with entropy" (the blog used 0.5)
optim:
  name: adam
  lr: 0.001
  weight_decay: 0.0
batch_size: 64
updates: 2000
compile: auto           # each update (loss, gradient, Adam) as one torch.compile'd function where a C++ compiler works and updates >= 20000 (shorter runs finish sooner eager); true | false
eval_every: 500
eval_episodes: 10       # non-Doors envs; Doors evaluates once per start column
eval_num_envs: 10
# run machinery (ilrl.run)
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
checkpoint_every: 500
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
