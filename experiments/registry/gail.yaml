study: gail
title: GAIL-PPO on MuJoCo and DMC
defaults:
  tags: [gail]
rows:
  hopper:
    label: GAIL-PPO, gym:Hopper-v5, BC warm start 5000
    command: python recipes/gail/gail_ppo.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=622592 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.99, std: 0.023896}
    per_seed: [0.985, 1.016, 0.969]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 95245ee
    cells: {env: Hopper-v5, setting: BC warm start 5000}
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [1.00998]
    tags: [slow]
  hopper-cold:
    label: GAIL-PPO, gym:Hopper-v5, `bc_warm_start.updates=0 total_frames=716800`
    command: python recipes/gail/gail_ppo.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=716800 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.963, std: 0.062225}
    per_seed: [1.007, 0.919]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 528c219
    cells:
      env: Hopper-v5
      setting: '`bc_warm_start.updates=0 total_frames=716800`'
    note: 'First evaluation at 0.9: 512k, 666k.'
    tags: [slow]
  halfcheetah:
    label: GAIL-PPO, gym:HalfCheetah-v5, BC warm start 5000
    command: python recipes/gail/gail_ppo.py env=gym:HalfCheetah-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.969667, std: 0.055194}
    per_seed: [0.999, 1.004, 0.906]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 7f69b92
    cells: {env: HalfCheetah-v5, setting: BC warm start 5000}
    tags: [slow]
  halfcheetah-cold:
    label: GAIL-PPO, gym:HalfCheetah-v5, `bc_warm_start.updates=0`
    command: python recipes/gail/gail_ppo.py env=gym:HalfCheetah-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.232667, std: 0.194703}
    per_seed: [0.022, 0.406, 0.27]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 68f7016
    cells: {env: HalfCheetah-v5, setting: '`bc_warm_start.updates=0`'}
    note: Never 0.9 in 1.0M env steps.
    tags: [slow]
  cheetah-run:
    label: GAIL-PPO, dmc:cheetah-run, BC warm start 5000
    command: python recipes/gail/gail_ppo.py env=dmc:cheetah-run demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.884, std: 0.108116}
    per_seed: [0.964, 0.761, 0.927]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: a59f1be
    cells: {env: 'dmc:cheetah-run', setting: BC warm start 5000}
    tags: [slow]
  cheetah-run-big:
    label: GAIL-PPO, dmc:cheetah-run, 256 × 256, `ppo.lr=0.0001`, `bc_warm_start.updates=10000 bc_warm_start.critic_iterations=25`
    command: python recipes/gail/gail_ppo.py env=dmc:cheetah-run demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 eval_every=25 eval_episodes=10
      checkpoint_every=25 policy.hidden_sizes=[256,256] critic.hidden_sizes=[256,256] ppo.lr=0.0001 bc_warm_start.updates=10000
      bc_warm_start.critic_iterations=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.974, std: 0.051449}
    per_seed: [0.988, 0.917, 1.017]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 5b24dbd
    cells:
      env: dmc:cheetah-run
      setting: 256 × 256, `ppo.lr=0.0001`, `bc_warm_start.updates=10000 bc_warm_start.critic_iterations=25`
    tags: [slow]
  walker2d-cold:
    label: GAIL-PPO, gym:Walker2d-v5, `bc_warm_start.updates=0`
    command: python recipes/gail/gail_ppo.py env=gym:Walker2d-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.734, std: 0.0}
    per_seed: [0.734]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: d5be83e
    cells: {env: Walker2d-v5, setting: '`bc_warm_start.updates=0`'}
    note: Best evaluation 0.83.
    tags: [slow]
  walker-walk-cold:
    label: GAIL-PPO, dmc:walker-walk, `bc_warm_start.updates=0`
    command: python recipes/gail/gail_ppo.py env=dmc:walker-walk demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.272, std: 0.0}
    per_seed: [0.272]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 7a6a47a
    cells: {env: 'dmc:walker-walk', setting: '`bc_warm_start.updates=0`'}
    note: Best evaluation 0.60.
    tags: [slow]
  hopper-seed1:
    label: GAIL-PPO, Hopper-v5, BC warm start 5000, seed 1 re-run
    command: python recipes/gail/gail_ppo.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=622592 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [1]
    metric: {key: normalized_return}
    value: {mean: 0.998, std: 0.0}
    per_seed: [0.998]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 9dc9977
    cells: {env: Hopper-v5, setting: 'BC warm start 5000, seed 1 re-run'}
    note: The re-run of seed 1 on main at or before 9dc9977 (published 1.016 at 95245ee).
    tags: [slow]
tables:
  mujoco:
    columns:
    - {header: env, field: cells.env}
    - {header: setting, field: cells.setting}
    - {header: seeds, field: seeds}
    - {header: 'final, normalised (per seed)', field: per_seed, format: .3f}
    - header: mean
      field: mean
      format: .3f
      bold: true
      align: right
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .3f
      empty: not recorded
      align: right
    - {header: note, field: note, empty: ''}
    - {header: measured at, field: commit}
    rows: [hopper, hopper-seed1, hopper-cold, halfcheetah, halfcheetah-cold, cheetah-run, cheetah-run-big, walker2d-cold,
      walker-walk-cold]
  spot:
    columns:
    - {header: row, field: label}
    - {header: recorded seeds, field: seeds}
    - {header: 'recorded, per seed', field: per_seed, format: .3f}
    - {header: measured at, field: commit}
    - {header: re-run on later code, template: 'seed {spot.seeds}: {spot.per_seed:.3f}'}
    - {header: re-run at, field: spot.commit}
    rows: [hopper]
