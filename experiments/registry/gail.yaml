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
    value: {mean: 1.00615, std: 0.0215494}
    per_seed: [1.01397, 0.981785, 1.0227]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.992737, std: 0.0209267}
      per_seed: [0.968587, 1.00409, 1.00553]
    tolerance: 0.05
    commit: d89406e
    duration_s: 1095.1
    cells: {env: Hopper-v5, setting: BC warm start 5000}
    tags: [slow]
  hopper-cold:
    label: GAIL-PPO, gym:Hopper-v5, `bc_warm_start.updates=0 total_frames=716800`
    command: python recipes/gail/gail_ppo.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=716800 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.995207, std: 0.0169661}
    per_seed: [0.98234, 0.988847, 1.01443]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.999524, std: 0.0113949}
      per_seed: [0.991611, 0.994377, 1.01258]
    tolerance: 0.05
    commit: d89406e
    duration_s: 455.3
    cells:
      env: Hopper-v5
      setting: '`bc_warm_start.updates=0 total_frames=716800`'
    note: 'First evaluation at 0.9: 307k, 358k, 410k env steps.'
    tags: [slow]
  halfcheetah:
    label: GAIL-PPO, gym:HalfCheetah-v5, BC warm start 5000
    command: python recipes/gail/gail_ppo.py env=gym:HalfCheetah-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 1.0059, std: 0.0136416}
    per_seed: [1.01498, 1.01249, 0.990209]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 1.0089, std: 0.00153407}
      per_seed: [1.00996, 1.00714, 1.0096]
    tolerance: 0.05
    commit: d89406e
    duration_s: 1262.3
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
    value: {mean: 0.407635, std: 0.073727}
    per_seed: [0.322906, 0.457167, 0.442833]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.369909, std: 0.0991157}
      per_seed: [0.294702, 0.482224, 0.332801]
    tolerance: 0.05
    commit: d89406e
    duration_s: 451.9
    cells: {env: HalfCheetah-v5, setting: '`bc_warm_start.updates=0`'}
    note: Never 0.9 in 1.0M env steps (best evaluations 0.61, 0.66, 0.77).
    tags: [slow]
  cheetah-run:
    label: GAIL-PPO, dmc:cheetah-run, BC warm start 5000
    command: python recipes/gail/gail_ppo.py env=dmc:cheetah-run demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.756632, std: 0.16553}
    per_seed: [0.565909, 0.862891, 0.841095]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.644725, std: 0.137253}
      per_seed: [0.488046, 0.702397, 0.743731]
    tolerance: 0.05
    commit: 0220a24
    duration_s: 481.1
    cells: {env: 'dmc:cheetah-run', setting: BC warm start 5000}
    note: 'First evaluation at 0.9: never, 973k, 768k env steps (best evaluations 0.71, 0.91, 0.93).'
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
    value: {mean: 0.959864, std: 0.0859177}
    per_seed: [0.861944, 0.995016, 1.02263]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.966696, std: 0.0319149}
      per_seed: [0.929871, 0.983882, 0.986336]
    tolerance: 0.05
    commit: 0220a24
    duration_s: 968.2
    cells:
      env: dmc:cheetah-run
      setting: 256 × 256, `ppo.lr=0.0001`, `bc_warm_start.updates=10000 bc_warm_start.critic_iterations=25`
    note: 'First evaluation at 0.9: 205k, 205k, 51k env steps.'
    tags: [slow]
  walker2d-cold:
    label: GAIL-PPO, gym:Walker2d-v5, `bc_warm_start.updates=0`
    command: python recipes/gail/gail_ppo.py env=gym:Walker2d-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.368449, std: 0.150187}
    per_seed: [0.200574, 0.490061, 0.414714]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.333974, std: 0.13578}
      per_seed: [0.257096, 0.49075, 0.254076]
    tolerance: 0.05
    commit: d89406e
    duration_s: 1131.5
    cells: {env: Walker2d-v5, setting: '`bc_warm_start.updates=0`'}
    note: Never 0.9 in 1.0M env steps (best evaluations 0.32, 0.63, 0.31).
    tags: [slow]
  walker-walk-cold:
    label: GAIL-PPO, dmc:walker-walk, `bc_warm_start.updates=0`
    command: python recipes/gail/gail_ppo.py env=dmc:walker-walk demos.n_transitions=null demos.n_trajectories=10 normalize=true
      num_envs=8 frames_per_batch=2048 total_frames=1001472 ppo.epochs=10 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
      eval_episodes=10 checkpoint_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.524129, std: 0.151567}
    per_seed: [0.582198, 0.638075, 0.352114]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.528977, std: 0.171695}
      per_seed: [0.594427, 0.65832, 0.334183]
    tolerance: 0.05
    commit: 0220a24
    duration_s: 620.9
    cells: {env: 'dmc:walker-walk', setting: '`bc_warm_start.updates=0`'}
    note: Never 0.9 in 1.0M env steps (best evaluations 0.62, 0.82, 0.54).
    tags: [slow]
  bc-hopper:
    label: BC, gym:Hopper-v5, 10 zoo trajectories, 10k updates
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true 'policy.hidden_sizes=[256,256]'
      policy.activation=relu batch_size=256 updates=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 1.00436, std: 0.00301861}
    per_seed: [1.00283, 1.00241, 1.00784]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.905219, std: 0.1506}
      per_seed: [0.984431, 0.999682, 0.731544]
    tolerance: 0.05
    commit: d89406e
    duration_s: 561.7
    cells:
      env: Hopper-v5
      setting: BC alone, 2 × 256 ReLU, 10k updates of 256
    note: Evaluations every 500 updates; seed 2's swing between 0.48 and 1.01 over its last 5k updates.
    tags: [slow]
  bc-halfcheetah:
    label: BC, gym:HalfCheetah-v5, 10 zoo trajectories, 10k updates
    command: python recipes/bc/bc.py env=gym:HalfCheetah-v5 demos.n_transitions=null demos.n_trajectories=10 normalize=true
      'policy.hidden_sizes=[256,256]' policy.activation=relu batch_size=256 updates=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.941264, std: 0.0516871}
    per_seed: [0.893294, 0.934496, 0.996002]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.994943, std: 0.00203727}
      per_seed: [0.994341, 0.993274, 0.997213]
    tolerance: 0.103374
    commit: d89406e
    duration_s: 475.5
    cells:
      env: HalfCheetah-v5
      setting: BC alone, 2 × 256 ReLU, 10k updates of 256
    note: Seed 0's final evaluation holds one episode of 10 where the cheetah flips (-233; the others 5827-6020).
    tags: [slow]
  bc-cheetah-run:
    label: BC, dmc:cheetah-run, 10 zoo trajectories, 10k updates
    command: python recipes/bc/bc.py env=dmc:cheetah-run demos.n_transitions=null demos.n_trajectories=10 normalize=true 'policy.hidden_sizes=[256,256]'
      policy.activation=relu batch_size=256 updates=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.956648, std: 0.0526749}
    per_seed: [0.99817, 0.897396, 0.97438]
    robust:
      k: 5
      curve: eval/normalized_return
      value: {mean: 0.936718, std: 0.017114}
      per_seed: [0.931322, 0.922952, 0.955879]
    tolerance: 0.10535
    commit: d89406e
    duration_s: 439.5
    cells:
      env: dmc:cheetah-run
      setting: BC alone, 2 × 256 ReLU, 10k updates of 256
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
    rows: [hopper, hopper-cold, halfcheetah, halfcheetah-cold, cheetah-run, cheetah-run-big, walker2d-cold, walker-walk-cold]
  bc:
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
    rows: [bc-hopper, bc-halfcheetah, bc-cheetah-run]
