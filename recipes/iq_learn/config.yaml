defaults:
  - _self_
  - override hydra/job_logging: stdout
# IQ-Learn (Garg et al. 2021) for discrete actions (iq_learn.py): one soft Q-function trained by the
# inverse soft-Q objective on expert and replay batches; the env's reward is never read.
# Doors: the 240 expert pairs of "Hands-On Imitation Learning: From Behaviour Cloning to
# Multi-Modal Imitation Learning".
env: doors
seed: 0
demos:
  path: null                  # null = the zoo expert (Doors: scripted)
  n_trajectories: null
  n_transitions: auto         # auto: Doors' zoo set cut to its first 240 pairs (the Hands-On Imitation Learning blog's low-data protocol), every other set whole; null: whole
num_envs: 64                  # envs stepped together
frames_per_batch: 256         # env steps collected between updates (over all envs)
total_frames: 100000
init_random_frames: 2048
updates_per_batch: 4          # gradient steps per collected batch
buffer_size: 100000
batch_size: 128               # rows of each group per update: batch_size expert rows and batch_size replay rows
critic:
  hidden_sizes: [128, 128]
  activation: relu
  encoding: grid              # Doors only: grid (the blog's flat grid) | egocentric
loss:                         # ilrl.objectives.IQLearnLoss kwargs
  gamma: 0.99
  temperature: 1.0            # τ of the soft-Q policy softmax(Q / τ) and V = τ logsumexp(Q / τ)
  regularizer: chi2           # chi2 | none
  chi2_coef: 0.5              # the χ² regulariser r² / (4 chi2_coef) (the authors' 0.5)
  value: online               # online (V(s) − γV(s') over both groups) | v0 ((1 − γ) V over the expert's states)
optim:
  lr: 0.001
  max_grad_norm: 10.0
exploration:
  eps_init: 1.0
  eps_end: 0.05
  annealing_frames: 50000
collector:                     # ilrl.collectors.backends.build_collector
  backend: direct              # direct (one process) | process (worker processes) | ray (Ray actors)
  num_workers: 2               # process / ray: each worker steps its own copy of the num_envs simulators
  sync: true                   # a batch holds every worker's data (false: the first one ready)
  cpus_per_worker: 1           # ray resources per worker; no GPU unless asked
  gpus_per_worker: 0
  memory_per_worker_gb: 2
  ray_address: null            # null: a local Ray bound to 127.0.0.1; an address joins a running cluster
eval_every: 50                # collection iterations
eval_episodes: 10             # non-Doors envs; Doors evaluates once per start column
eval_num_envs: 10
run_dir: null
runs_root: runs
resume: false
logger: csv
wandb_mode: offline
checkpoint_every: 200
progress: true
key_metric: eval/return_mean
hydra:
  output_subdir: null
  run:
    dir: .
  sweep:                      # `-m` multiruns: one folder per job (ilrl.run.Run uses it; docs/guides/sweeps.md)
    dir: ${runs_root}/multirun/${hydra.job.name}/${now:%Y%m%d-%H%M%S}
    subdir: ${hydra.job.num}-seed${seed}
