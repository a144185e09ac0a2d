study: lane
title: BC vs DAgger on lane keeping, and DAgger on Pendulum
defaults:
  tags: [lane]
rows:
  bc2000-k1:
    label: lane, BC, k expert trajectories, 2000 updates, k = 1
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.1}
    value: {mean: -361.084, std: 12.825}
    per_seed: [-356.351, -351.297, -375.602]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    note: Published as mean ± population std over seeds (lane_table.py's table); per-seed values not recorded.
    tags: [slow]
  bc2000-k2:
    label: lane, BC, k expert trajectories, 2000 updates, k = 2
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.2}
    value: {mean: 139.424, std: 62.9754}
    per_seed: [158.118, 190.936, 69.2182]
    tolerance: 181.4
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  bc2000-k3:
    label: lane, BC, k expert trajectories, 2000 updates, k = 3
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.3}
    value: {mean: 224.842, std: 0.213752}
    per_seed: [224.934, 224.994, 224.598]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  bc2000-k5:
    label: lane, BC, k expert trajectories, 2000 updates, k = 5
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.5}
    value: {mean: 225.0, std: 2.6429e-05}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  bc2000-k10:
    label: lane, BC, k expert trajectories, 2000 updates, k = 10
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.10}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  bc2000-k20:
    label: lane, BC, k expert trajectories, 2000 updates, k = 20
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc2000.json, key: scores.20}
    value: {mean: 197.344, std: 41.9395}
    per_seed: [148.991, 219.198, 223.844]
    tolerance: 68.6
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  bc8000-k1:
    label: lane, BC, k expert trajectories, 8000 updates, k = 1
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.1}
    value: {mean: -366.101, std: 13.709}
    per_seed: [-364.518, -353.252, -380.533]
    tolerance: 6.8
    commit: 907d8af
    duration_s: 802.5
    note: Published as mean ± population std over seeds (lane_table.py's table); per-seed values not recorded.
    tags: [slow]
  bc8000-k2:
    label: lane, BC, k expert trajectories, 8000 updates, k = 2
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.2}
    value: {mean: 181.424, std: 42.4948}
    per_seed: [205.423, 206.49, 132.359]
    tolerance: 75.8
    commit: 907d8af
    duration_s: 802.5
    tags: [slow]
  bc8000-k3:
    label: lane, BC, k expert trajectories, 8000 updates, k = 3
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.3}
    value: {mean: 224.797, std: 0.351647}
    per_seed: [225.0, 225.0, 224.391]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 802.5
    tags: [slow]
  bc8000-k5:
    label: lane, BC, k expert trajectories, 8000 updates, k = 5
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.5}
    value: {mean: 220.289, std: 8.15972}
    per_seed: [225.0, 225.0, 210.867]
    tolerance: 17.0
    commit: 907d8af
    duration_s: 802.5
    tags: [slow]
  bc8000-k10:
    label: lane, BC, k expert trajectories, 8000 updates, k = 10
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.10}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 802.5
    tags: [slow]
  bc8000-k20:
    label: lane, BC, k expert trajectories, 8000 updates, k = 20
    command: python recipes/dagger/lane_table.py --methods bc --bc-updates 8000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: bc8000.json, key: scores.20}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 802.5
    tags: [slow]
  dagger-k1:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 1
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.1}
    value: {mean: -363.285, std: 12.584}
    per_seed: [-372.26, -348.901, -368.695]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    note: Published as mean ± population std over seeds (lane_table.py's table); per-seed values not recorded.
    tags: [slow]
  dagger-k2:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 2
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.2}
    value: {mean: -346.946, std: 27.5155}
    per_seed: [-315.742, -357.363, -367.731]
    tolerance: 36.6
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  dagger-k3:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 3
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.3}
    value: {mean: -235.993, std: 251.149}
    per_seed: [-394.612, -366.936, 53.5684]
    tolerance: 355.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  dagger-k5:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 5
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.5}
    value: {mean: -58.8341, std: 299.75}
    per_seed: [222.8, -373.897, -25.405]
    tolerance: 531.2
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  dagger-k10:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 10
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.10}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  dagger-k20:
    label: lane, DAgger, 1 expert + k − 1 relabelled, k = 20
    command: python recipes/dagger/lane_table.py --methods bc dagger --bc-updates 2000
    run_args: --out {run_dir}
    seeds: [0, 1, 2]
    metric: {file: dagger2000.json, key: scores.20}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 415.8
    tags: [slow]
  pendulum-bc:
    label: Pendulum-v1, BC on 2 trajectories (10k updates)
    command: python recipes/bc/bc.py env=gym:Pendulum-v1 demos.n_transitions=null demos.n_trajectories=2 normalize=true policy.activation=relu
      policy.hidden_sizes=[256,256] updates=10000 eval_episodes=10 eval_num_envs=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: -448.001, std: 112.625}
    per_seed: [-438.28, -565.172, -340.552]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 174.3
    cells: {env_steps: '0'}
    tags: [cheap]
  pendulum-bc.episode_std:
    label: 'Pendulum-v1, BC on 2 trajectories (10k updates): std over the 10 episodes'
    command: python recipes/bc/bc.py env=gym:Pendulum-v1 demos.n_transitions=null demos.n_trajectories=2 normalize=true policy.activation=relu
      policy.hidden_sizes=[256,256] updates=10000 eval_episodes=10 eval_num_envs=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_std}
    value: {mean: 211.905, std: 158.528}
    per_seed: [93.3895, 150.345, 391.979]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 174.3
    tags: [cheap]
  pendulum-dagger:
    label: Pendulum-v1, DAgger, 4 rounds of 2000 relabelled steps
    command: python recipes/dagger/dagger.py env=gym:Pendulum-v1 demos.n_transitions=null demos.n_trajectories=2 normalize=true
      policy.activation=relu policy.hidden_sizes=[256,256] dagger.rounds=4 dagger.frames_per_round=2000 dagger.num_envs=5
      dagger.updates_per_round=2000 dagger.beta.beta0=0.5 eval_episodes=10 eval_num_envs=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: -111.026, std: 13.7087}
    per_seed: [-119.337, -95.2029, -118.536]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 161.6
    cells: {env_steps: '8000'}
    tags: [cheap]
  pendulum-dagger.episode_std:
    label: 'Pendulum-v1, DAgger, 4 rounds of 2000 relabelled steps: std over the 10 episodes'
    command: python recipes/dagger/dagger.py env=gym:Pendulum-v1 demos.n_transitions=null demos.n_trajectories=2 normalize=true
      policy.activation=relu policy.hidden_sizes=[256,256] dagger.rounds=4 dagger.frames_per_round=2000 dagger.num_envs=5
      dagger.updates_per_round=2000 dagger.beta.beta0=0.5 eval_episodes=10 eval_num_envs=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_std}
    value: {mean: 75.2714, std: 26.5065}
    per_seed: [51.8036, 69.9894, 104.021]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 161.6
    tags: [cheap]
tables:
  lane:
    columns:
    - {header: method (trajectories in all), template: '{line.method}'}
    - {header: '1', template: '{mean:.1f} ± {std:.1f}', of: -k1, align: right}
    - {header: '2', template: '{mean:.1f} ± {std:.1f}', of: -k2, align: right}
    - {header: '3', template: '{mean:.1f} ± {std:.1f}', of: -k3, align: right}
    - {header: '5', template: '{mean:.1f} ± {std:.1f}', of: -k5, align: right}
    - {header: '10', template: '{mean:.1f} ± {std:.1f}', of: -k10, align: right}
    - {header: '20', template: '{mean:.1f} ± {std:.1f}', of: -k20, align: right}
    - {header: measured at, field: commit, of: -k1}
    rows:
    - row: bc2000
      cells: {method: 'BC, k expert trajectories, 2000 updates'}
    - row: bc8000
      cells: {method: 'BC, k expert trajectories, 8000 updates'}
    - row: dagger
      cells: {method: 'DAgger, 1 expert + k − 1 relabelled'}
  lane-short:
    columns:
    - {header: method (trajectories in all), template: '{line.method}'}
    - {header: '1', template: '{mean:.1f} ± {std:.1f}', of: -k1, align: right}
    - {header: '3', template: '{mean:.1f} ± {std:.1f}', of: -k3, align: right}
    - {header: '10', template: '{mean:.1f} ± {std:.1f}', of: -k10, align: right}
    - {header: measured at, field: commit, of: -k1}
    rows:
    - row: bc2000
      cells: {method: 'BC, k expert trajectories, 2000 updates'}
    - row: dagger
      cells: {method: 'DAgger, 1 expert + k − 1 relabelled'}
  pendulum:
    columns:
    - {header: method, field: label}
    - {header: seeds, field: seeds}
    - {header: 'return over 10 episodes (mean ± std over seeds)', template: '**{mean:.1f}** ± {std:.1f}', align: right}
    - {header: per seed, field: per_seed, format: .1f}
    - {header: 'episode std, mean over seeds', field: line.std, align: right}
    - {header: env steps, field: cells.env_steps, align: right}
    - {header: measured at, field: commit}
    rows:
    - row: pendulum-bc
      cells: {std: '{lane:pendulum-bc.episode_std.mean:.1f}'}
    - row: pendulum-dagger
      cells:
        std: '{lane:pendulum-dagger.episode_std.mean:.1f}'
