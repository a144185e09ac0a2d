study: doors
title: Doors (Hands-On Imitation Learning)
defaults:
  tags: [doors]
rows:
  expert:
    label: Expert (scripted)
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: Expert (scripted)}
      key: per_seed
    value: {mean: 16.3335, std: 0.0}
    per_seed: [16.3335, 16.3335, 16.3335, 16.3335, 16.3335]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: 16.33 ± 1.97}
    tags: [cheap]
  expert.episode_std:
    label: 'Expert (scripted): episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: Expert (scripted)}
      key: episode_std
    value: {mean: 1.97076, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  expert.normalised:
    label: 'Expert (scripted): normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: Expert (scripted)}
      key: normalized_return
    value: {mean: 1.0, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-grid:
    label: BC, grid encoding
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, grid encoding'}
      key: per_seed
    value: {mean: 11.3333, std: 0.121236}
    per_seed: [11.2973, 11.2973, 11.2973, 11.2307, 11.544]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: 11.49 ± 5.34, overrides: '(none: grid encoding)', blog_short: BC 11.49}
    tags: [cheap]
  bc-grid.episode_std:
    label: 'BC, grid encoding: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, grid encoding'}
      key: episode_std
    value: {mean: 5.39737, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-grid.normalised:
    label: 'BC, grid encoding: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, grid encoding'}
      key: normalized_return
    value: {mean: 0.644386, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ent-grid:
    label: BC with entropy 0.5, grid
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, grid'}
      key: per_seed
    value: {mean: 10.8445, std: 0.0}
    per_seed: [10.8445, 10.8445, 10.8445, 10.8445, 10.8445]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: 11.56 ± 5.32, overrides: '`loss.entropy_coef=0.5`', blog_short: BC+entropy 11.56}
    tags: [cheap]
  bc-ent-grid.episode_std:
    label: 'BC with entropy 0.5, grid: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, grid'}
      key: episode_std
    value: {mean: 5.76928, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ent-grid.normalised:
    label: 'BC with entropy 0.5, grid: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, grid'}
      key: normalized_return
    value: {mean: 0.609621, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ego:
    label: BC, egocentric encoding
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, egocentric encoding'}
      key: per_seed
    value: {mean: 14.7527, std: 0.40898}
    per_seed: [15.0668, 14.1088, 14.5919, 15.0668, 14.9293]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: 11.49 ± 5.34, overrides: '`policy.encoding=egocentric`', blog_short: —}
    tags: [cheap]
  bc-ego.episode_std:
    label: 'BC, egocentric encoding: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, egocentric encoding'}
      key: episode_std
    value: {mean: 2.56962, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ego.normalised:
    label: 'BC, egocentric encoding: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC, egocentric encoding'}
      key: normalized_return
    value: {mean: 0.887575, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ent-ego:
    label: BC with entropy 0.5, egocentric
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, egocentric'}
      key: per_seed
    value: {mean: 12.1879, std: 0.363563}
    per_seed: [12.7685, 12.3018, 12.0656, 11.9018, 11.9018]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells:
      blog: 11.56 ± 5.32
      overrides: '`policy.encoding=egocentric loss.entropy_coef=0.5`'
      blog_short: —
    tags: [cheap]
  bc-ent-ego.episode_std:
    label: 'BC with entropy 0.5, egocentric: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, egocentric'}
      key: episode_std
    value: {mean: 4.94414, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  bc-ent-ego.normalised:
    label: 'BC with entropy 0.5, egocentric: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'BC with entropy 0.5, egocentric'}
      key: normalized_return
    value: {mean: 0.705165, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  dagger-grid:
    label: DAgger (6 rounds x 480 steps), grid
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'DAgger (6 rounds x 480 steps), grid'}
      key: per_seed
    value: {mean: 16.0848, std: 0.133638}
    per_seed: [15.984, 16.1725, 15.9448, 16.2668, 16.056]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: —, overrides: '(none: grid encoding)', env_steps: '2880'}
    tags: [cheap]
  dagger-grid.episode_std:
    label: 'DAgger (6 rounds x 480 steps), grid: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'DAgger (6 rounds x 480 steps), grid'}
      key: episode_std
    value: {mean: 2.07964, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  dagger-grid.normalised:
    label: 'DAgger (6 rounds x 480 steps), grid: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'DAgger (6 rounds x 480 steps), grid'}
      key: normalized_return
    value: {mean: 0.982315, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  dagger-ego:
    label: DAgger (6 rounds x 480 steps), egocentric
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: DAgger (6 rounds x 480 steps), egocentric
      key: per_seed
    value: {mean: 16.3335, std: 0.0}
    per_seed: [16.3335, 16.3335, 16.3335, 16.3335, 16.3335]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: —, overrides: '`policy.encoding=egocentric`', env_steps: '2880'}
    tags: [cheap]
  dagger-ego.episode_std:
    label: 'DAgger (6 rounds x 480 steps), egocentric: episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: DAgger (6 rounds x 480 steps), egocentric
      key: episode_std
    value: {mean: 1.97076, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  dagger-ego.normalised:
    label: 'DAgger (6 rounds x 480 steps), egocentric: normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: DAgger (6 rounds x 480 steps), egocentric
      key: normalized_return
    value: {mean: 1.0, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  maxent-goal:
    label: MaxEnt IRL (tabular, exact; cell + goal-offset features)
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell + goal-offset features)
      key: per_seed
    value: {mean: 16.3305, std: 0.0}
    per_seed: [16.3305, 16.3305, 16.3305, 16.3305, 16.3305]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: —}
    tags: [cheap]
  maxent-goal.episode_std:
    label: 'MaxEnt IRL (tabular, exact; cell + goal-offset features): episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell + goal-offset features)
      key: episode_std
    value: {mean: 1.96856, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  maxent-goal.normalised:
    label: 'MaxEnt IRL (tabular, exact; cell + goal-offset features): normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell + goal-offset features)
      key: normalized_return
    value: {mean: 0.999791, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  maxent-cells:
    label: MaxEnt IRL (tabular, exact; cell features)
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell features)
      key: per_seed
    value: {mean: 10.3258, std: 0.0}
    per_seed: [10.3258, 10.3258, 10.3258, 10.3258, 10.3258]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    cells: {blog: —}
    tags: [cheap]
  maxent-cells.episode_std:
    label: 'MaxEnt IRL (tabular, exact; cell features): episode std'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell features)
      key: episode_std
    value: {mean: 3.68607, std: 0.0}
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  maxent-cells.normalised:
    label: 'MaxEnt IRL (tabular, exact; cell features): normalised'
    command: ilrl main --seeds 5
    run_args: --out {run_dir}
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: MaxEnt IRL (tabular, exact; cell features)
      key: normalized_return
    value: {mean: 0.572727, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 1171.1
    tags: [cheap]
  ppo:
    label: PPO, env reward
    command: python recipes/ppo/ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 15.7546, std: 0.468074}
    per_seed: [16.2002, 15.9059, 15.1335, 15.4002, 16.1335]
    robust:
      k: 5
      value: {mean: 15.2601, std: 0.359657}
      per_seed: [15.0387, 14.9643, 15.013, 15.7602, 15.5243]
    tolerance: 0.8
    commit: 5ffd173
    duration_s: 187.6
    cells: {blog: 15.26 ± 3.03, overrides: (none), method: 'PPO, env reward (`recipes/ppo/ppo.py`)', episode_std: '2.57'}
    tags: [slow]
  dqn:
    label: DQN, env reward
    command: python recipes/dqn/dqn.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 15.3385, std: 0.208626}
    per_seed: [15.4073, 15.4116, 15.6116, 15.0897, 15.1725]
    robust:
      k: 5
      value: {mean: 15.5707, std: 0.159459}
      per_seed: [15.4476, 15.4163, 15.5833, 15.5858, 15.8203]
    tolerance: 0.3
    commit: 5ffd173
    duration_s: 188.6
    cells: {blog: 15.15 ± 4.42, overrides: (none), method: 'DQN, env reward (`recipes/dqn/dqn.py`)', episode_std: '2.27'}
    tags: [slow]
  gail-grid:
    label: GAIL-PPO, flat grid
    command: python recipes/gail/gail_ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 7.87319, std: 0.990763}
    per_seed: [8.59236, 7.81102, 6.19219, 8.55152, 8.21887]
    robust:
      k: 5
      value: {mean: 7.58515, std: 0.683743}
      per_seed: [7.56251, 7.98129, 6.78323, 8.49855, 7.10018]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 425.1
    cells:
      blog: 12.07 ± 3.42
      overrides: '(none: flat grid)'
      method: GAIL-PPO (`recipes/gail/gail_ppo.py`)
      readme_overrides: '(none: flat grid, logistic, no warm start)'
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  gail-gp-warm:
    label: GAIL-PPO, gradient penalty + BC warm start
    command: python recipes/gail/gail_ppo.py discriminator_loss.gradient_penalty=10 bc_warm_start.updates=2000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 7.23568, std: 1.31211}
    per_seed: [5.43075, 8.3175, 8.65809, 7.19476, 6.57726]
    robust:
      k: 5
      value: {mean: 7.66811, std: 1.22639}
      per_seed: [7.0917, 8.92843, 8.76047, 7.59379, 5.96613]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 494.3
    cells:
      blog: 12.07 ± 3.42
      overrides: '`discriminator_loss.gradient_penalty=10 bc_warm_start.updates=2000`'
      method: GAIL-PPO, gradient penalty + BC warm start
      readme_overrides: '`discriminator_loss.gradient_penalty=10 bc_warm_start.updates=2000`'
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  gail-ego-cold:
    label: GAIL-PPO, egocentric
    command: python recipes/gail/gail_ppo.py policy.encoding=egocentric critic.encoding=egocentric discriminator.encoding=egocentric
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 11.7824, std: 1.75853}
    per_seed: [13.2668, 9.90959, 10.9745, 14.007, 10.754]
    robust:
      k: 5
      value: {mean: 11.4631, std: 0.466801}
      per_seed: [10.7799, 11.4389, 11.3391, 11.7315, 12.026]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 510.3
    cells:
      blog: 12.07 ± 3.42
      overrides: '`policy.encoding=egocentric critic.encoding=egocentric discriminator.encoding=egocentric`'
      method: GAIL-PPO, egocentric
      readme_overrides: '`policy.encoding=egocentric critic.encoding=egocentric discriminator.encoding=egocentric`'
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  gail-ego:
    label: GAIL-PPO, egocentric + BC warm start
    command: python recipes/gail/gail_ppo.py policy.encoding=egocentric critic.encoding=egocentric discriminator.encoding=egocentric
      bc_warm_start.updates=2000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 12.9195, std: 1.69104}
    per_seed: [15.0705, 13.5372, 11.1856, 13.6039, 11.2005]
    robust:
      k: 5
      value: {mean: 12.3081, std: 1.68326}
      per_seed: [13.8983, 9.70418, 11.5897, 13.1121, 13.2364]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 271.3
    cells:
      blog: 12.07 ± 3.42
      overrides: '`policy.encoding=egocentric critic.encoding=egocentric discriminator.encoding=egocentric bc_warm_start.updates=2000`'
      method: GAIL-PPO
      readme_overrides: the same `+ bc_warm_start.updates=2000`
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  airl-grid:
    label: AIRL-PPO, flat grid
    command: python recipes/airl/airl_ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 9.22917, std: 1.04632}
    per_seed: [7.96095, 8.6421, 9.00164, 10.591, 9.95012]
    robust:
      k: 5
      value: {mean: 9.68687, std: 0.291604}
      per_seed: [9.68724, 9.25736, 9.60076, 9.85647, 10.0325]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 504.3
    cells: {blog: 10.74 ± 4.27, overrides: '(none: flat grid)', method: AIRL-PPO (`recipes/airl/airl_ppo.py`)}
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  airl-ego:
    label: AIRL-PPO, egocentric + BC warm start
    command: python recipes/airl/airl_ppo.py policy.encoding=egocentric critic.encoding=egocentric airl.encoding=egocentric
      bc_warm_start.updates=2000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 14.0612, std: 0.701505}
    per_seed: [13.5053, 14.5335, 15.0668, 13.6002, 13.6002]
    robust:
      k: 5
      value: {mean: 13.2359, std: 0.892549}
      per_seed: [13.8356, 12.6808, 14.4268, 12.2076, 13.0287]
    tolerance: 2.0
    commit: 5ffd173
    duration_s: 322.2
    cells:
      blog: 10.74 ± 4.27
      overrides: '`policy.encoding=egocentric critic.encoding=egocentric airl.encoding=egocentric bc_warm_start.updates=2000`'
      method: AIRL-PPO
    note: Each final evaluation of the Doors adversarial runs is one point of an oscillation of about ±2 over the last ten
      evaluations, so a single seed's last evaluation swings; robust.* is the mean of the last 5.
    tags: [slow]
  ppo-airl-g:
    label: PPO on AIRL's learned g (seed 1's)
    command: python recipes/ppo/ppo.py reward_model=runs/airl_ego/seed1 policy.encoding=egocentric critic.encoding=egocentric
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 9.33, std: 0.0}
    per_seed: [9.33]
    tolerance: 2.0
    commit: 29b7eeb
    cells:
      blog: —
      overrides: '`python recipes/ppo/ppo.py reward_model=runs/airl_ego/seed1 policy.encoding=egocentric critic.encoding=egocentric`'
      method: PPO on AIRL's learned g (seed 1's)
    note: Needs the AIRL egocentric run of seed 1 in runs/airl_ego/seed1 (row airl-ego), so ilrl reproduce does not run it
      on its own.
    reproducible: false
    tags: [slow]
  sqil-grid:
    label: SQIL-DQN, grid (100k steps)
    command: ilrl main --seeds 5 --row 'SQIL-DQN, grid (100k steps)'
    run_args: --out {run_dir} logger=none
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'SQIL-DQN, grid (100k steps)'}
      key: per_seed
    value: {mean: 8.50761, std: 0.519788}
    per_seed: [9.29003, 8.64371, 7.96674, 8.52635, 8.11121]
    tolerance: 0.5
    commit: 907d8af
    duration_s: 120.9
    cells: {normalised: '0.443'}
    note: Measured with logger=none (the run_args).
    tags: [slow]
  sqil-ego:
    label: SQIL-DQN, egocentric (100k steps)
    command: ilrl main --seeds 5 --row 'SQIL-DQN, egocentric (100k steps)'
    run_args: --out {run_dir} logger=none
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where: {label: 'SQIL-DQN, egocentric (100k steps)'}
      key: per_seed
    value: {mean: 12.2903, std: 1.62633}
    per_seed: [12.8401, 9.39763, 13.0802, 12.8668, 13.2668]
    tolerance: 1.45
    commit: 907d8af
    duration_s: 792.0
    cells: {normalised: '0.712'}
    note: Measured with logger=none (the run_args).
    tags: [slow]
  iq-learn-ego:
    label: IQ-Learn (discrete), egocentric (100k steps)
    command: ilrl main --seeds 5 --row 'IQ-Learn (discrete), egocentric (100k steps)'
    run_args: --out {run_dir} logger=none
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: table.json
      where:
        label: IQ-Learn (discrete), egocentric (100k steps)
      key: per_seed
    value: {mean: 9.60614, std: 2.05801}
    per_seed: [8.50008, 8.50008, 13.2209, 9.37622, 8.43341]
    tolerance: 1.84
    commit: 907d8af
    duration_s: 149.5
    cells: {normalised: '0.522'}
    note: Measured with logger=none (the run_args).
    tags: [slow]
tables:
  bc-dagger:
    columns:
    - {header: method, field: label}
    - {header: return (mean over seeds), field: mean, format: .2f, align: right}
    - {header: std over seeds, field: std, format: .2f, align: right}
    - header: episode std
      field: mean
      format: .2f
      of: .episode_std
      align: right
    - header: normalised
      field: mean
      format: .3f
      of: .normalised
      align: right
    - {header: seeds, field: n_seeds, align: right}
    - {header: the blog post, field: cells.blog, align: right}
    - {header: measured at, field: commit}
    rows: [expert, bc-grid, bc-ent-grid, bc-ego, bc-ent-ego, dagger-grid, dagger-ego, maxent-goal, maxent-cells]
  rl-adversarial:
    columns:
    - {header: method, field: cells.method}
    - {header: overrides, field: cells.overrides}
    - {header: seeds, field: seeds}
    - {header: last evaluation (mean ± std over seeds), template: '**{mean:.2f}** ± {std:.2f}', align: right}
    - {header: mean of the last 5 evaluations, template: '{robust.mean:.2f} ± {robust.std:.2f}', empty: not recorded, align: right}
    - {header: the blog post, field: cells.blog, align: right}
    - {header: measured at, field: commit}
    rows: [ppo, dqn, gail-grid, gail-ego, airl-grid, airl-ego, ppo-airl-g]
  bc-readme:
    columns:
    - {header: overrides, field: cells.overrides}
    - {header: seeds 0–4, field: per_seed, format: .2f}
    - {header: mean, field: mean, format: .2f, align: right}
    - {header: the blog post, field: cells.blog_short, align: right}
    - {header: measured at, field: commit}
    rows: [bc-grid, bc-ent-grid, bc-ego, bc-ent-ego]
  dagger-readme:
    columns:
    - {header: overrides, field: cells.overrides}
    - {header: seeds 0–4, field: per_seed, format: .2f}
    - {header: mean, field: mean, format: .2f, align: right}
    - {header: env steps, field: cells.env_steps, align: right}
    - {header: measured at, field: commit}
    rows: [dagger-grid, dagger-ego]
  ppo-readme:
    columns:
    - {header: seeds 0–4, field: per_seed, format: .2f}
    - header: mean
      field: mean
      format: .2f
      bold: true
      align: right
    - {header: std over seeds, field: std, format: .2f, align: right}
    - {header: episode std, field: cells.episode_std, align: right}
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .2f
      empty: not recorded
      align: right
    - {header: measured at, field: commit}
    rows: [ppo]
  dqn-readme:
    columns:
    - {header: seeds 0–4, field: per_seed, format: .2f}
    - header: mean
      field: mean
      format: .2f
      bold: true
      align: right
    - {header: std over seeds, field: std, format: .2f, align: right}
    - {header: episode std, field: cells.episode_std, align: right}
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .2f
      empty: not recorded
      align: right
    - {header: measured at, field: commit}
    rows: [dqn]
  gail-readme:
    columns:
    - {header: overrides, field: cells.readme_overrides}
    - {header: seeds, field: seeds}
    - {header: 'last evaluation, per seed', field: per_seed, format: .2f}
    - {header: mean ± std, template: '**{mean:.2f}** ± {std:.2f}', align: right}
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .2f
      empty: not recorded
      align: right
    - {header: measured at, field: commit}
    rows: [gail-grid, gail-gp-warm, gail-ego-cold, gail-ego]
  airl-readme:
    columns:
    - {header: command, field: command}
    - {header: seeds, field: seeds}
    - {header: 'last evaluation, per seed', field: per_seed, format: .2f}
    - {header: mean ± std, template: '**{mean:.2f}** ± {std:.2f}', align: right}
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .2f
      empty: not recorded
      align: right
    - {header: measured at, field: commit}
    rows: [airl-grid, airl-ego, ppo-airl-g]
  sqil:
    columns:
    - {header: row, field: label}
    - {header: return (mean over seeds), field: mean, format: .2f, align: right}
    - {header: std over seeds, field: std, format: .2f, align: right}
    - {header: per seed, field: per_seed}
    - {header: normalised, field: cells.normalised, align: right}
    - {header: measured at, field: commit}
    rows: [sqil-grid, sqil-ego]
  iq-learn:
    columns:
    - {header: row, field: label}
    - {header: return (mean over seeds), field: mean, format: .2f, align: right}
    - {header: std over seeds, field: std, format: .2f, align: right}
    - {header: per seed, field: per_seed}
    - {header: normalised, field: cells.normalised, align: right}
    - {header: measured at, field: commit}
    rows: [iq-learn-ego]
