study: dac
title: DAC's sample efficiency
defaults:
  tags: [dac]
rows:
  hopper:
    label: DAC-SAC, gym:Hopper-v5, 10 trajectories, 200k steps
    command: python recipes/dac/dac_sac.py env=gym:Hopper-v5 demos.n_trajectories=10 normalize=true total_frames=200000 init_random_frames=5000
      eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.97, std: 0.023516}
    per_seed: [0.981, 0.986, 0.943]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 53ba425
    cells: {env: Hopper-v5, first: '60k, 70k, 110k', ratio: '**4.5x** (358k / 80k on the means)', ratio_short: 4.5x fewer
        steps than GAIL-PPO}
    spot_checks:
    - commit: fa34414
      seeds: [0]
      per_seed: [0.929253]
    tags: [slow]
  halfcheetah:
    label: DAC-SAC, gym:HalfCheetah-v5, 10 trajectories, 200k steps
    command: python recipes/dac/dac_sac.py env=gym:HalfCheetah-v5 demos.n_trajectories=10 normalize=true total_frames=200000
      init_random_frames=5000 eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 1.02767, std: 0.008737}
    per_seed: [1.03, 1.035, 1.018]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: b1b060c
    cells:
      env: HalfCheetah-v5
      first: 70k, 70k, 50k
      ratio: '**> 14x** (GAIL-PPO never reaches 0.9 in 1.0M)'
    tags: [slow]
  walker2d:
    label: DAC-SAC, gym:Walker2d-v5, 10 trajectories, 200k steps
    command: python recipes/dac/dac_sac.py env=gym:Walker2d-v5 demos.n_trajectories=10 normalize=true total_frames=200000
      init_random_frames=5000 eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.988667, std: 0.060682}
    per_seed: [0.919, 1.017, 1.03]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 19f1504
    cells:
      env: Walker2d-v5
      first: 130k, 100k, 80k
      ratio: '**> 7.7x** (GAIL-PPO best 0.63 in 1.0M, 3 seeds; DAC by 130k)'
    tags: [slow]
  walker-walk:
    label: DAC-SAC, dmc:walker-walk, 10 trajectories, 200k steps
    command: python recipes/dac/dac_sac.py env=dmc:walker-walk demos.n_trajectories=10 normalize=true total_frames=200000
      init_random_frames=5000 eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.992, std: 0.0}
    per_seed: [0.992]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: '4164665'
    cells:
      env: dmc:walker-walk
      first: 110k
      ratio: '**> 9x** (GAIL-PPO best 0.82 in 1.0M, 3 seeds)'
    tags: [slow]
  traj1:
    label: DAC-SAC, Hopper-v5, 1 trajectory, 100k steps
    command: python recipes/dac/dac_sac.py env=gym:Hopper-v5 demos.n_trajectories=1 normalize=true total_frames=100000 init_random_frames=5000
      eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.883, std: 0.074191}
    per_seed: [0.797, 0.926, 0.925]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 4b7c0d5
    cells: {n: '1'}
    tags: [slow]
  traj1.bc:
    label: BC, Hopper-v5, 1 trajectory
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=1 normalize=true policy.hidden_sizes=[256,256]
      policy.activation=relu batch_size=256 updates=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.66, std: 0.289367}
    per_seed: [0.51, 0.47, 0.99]
    tolerance: 0.05
    commit: 4b7c0d5
    tags: [slow]
  traj4:
    label: DAC-SAC, Hopper-v5, 4 trajectories, 100k steps
    command: python recipes/dac/dac_sac.py env=gym:Hopper-v5 demos.n_trajectories=4 normalize=true total_frames=100000 init_random_frames=5000
      eval_every=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.991, std: 0.01833}
    per_seed: [0.995, 1.007, 0.971]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.05
    commit: 4b7c0d5
    cells: {n: '4'}
    note: Seed 0 ran 120k env steps (total_frames=120000).
    tags: [slow]
  traj4.bc:
    label: BC, Hopper-v5, 4 trajectories
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=4 normalize=true policy.hidden_sizes=[256,256]
      policy.activation=relu batch_size=256 updates=10000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.87, std: 0.205508}
    per_seed: [1.0, 0.63, 0.97]
    tolerance: 0.05
    commit: 4b7c0d5
    tags: [slow]
  goal-chain-gail-on:
    label: goal chain, gail reward, absorbing on
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/gail-absorbing_true/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 0.816667, std: 0.317543}
    per_seed: [1.0, 0.45, 1.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: gail −log(1−D)
      absorbing: 'on'
      pit: '0.17'
      length: '33.4'
      success_text: 1.00 0.45 1.00
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  goal-chain-gail-off:
    label: goal chain, gail reward, absorbing off
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/gail-absorbing_false/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0, 0.0, 0.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: gail −log(1−D)
      absorbing: 'off'
      pit: '0.00'
      length: '50.0'
      success_text: 0.00 0.00 0.00 (time-outs)
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  goal-chain-log_d-on:
    label: goal chain, log_d reward, absorbing on
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/log_d-absorbing_true/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0, 1.0, 1.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: log_d log D
      absorbing: 'on'
      pit: '0.00'
      length: '32.0'
      success_text: 1.00 1.00 1.00
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  goal-chain-log_d-off:
    label: goal chain, log_d reward, absorbing off
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/log_d-absorbing_false/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0, 1.0, 1.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: log_d log D
      absorbing: 'off'
      pit: '0.00'
      length: '28.1'
      success_text: 1.00 1.00 1.00
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  goal-chain-airl-on:
    label: goal chain, airl reward, absorbing on
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/airl-absorbing_true/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0, 1.0, 1.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: airl logit
      absorbing: 'on'
      pit: '0.00'
      length: '22.5'
      success_text: 1.00 1.00 1.00
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  goal-chain-airl-off:
    label: goal chain, airl reward, absorbing off
    command: python experiments/dac/termination_bias.py --out {run_dir}
    seeds: [0, 1, 2]
    metric:
      file: runs/airl-absorbing_false/seed{seed}/outcomes.json
      key: success_rate
    value: {mean: 0.666667, std: 0.57735}
    per_seed: [1.0, 0.0, 1.0]
    tolerance: 0.2
    commit: '9929244'
    duration_s: 397.4
    cells:
      form: airl logit
      absorbing: 'off'
      pit: '0.00'
      length: '36.7'
      success_text: 1.00 0.00 1.00
    note: The pit rate and episode length (cells) are the script's table; the registry checks the success rate.
    tags: [slow]
  ip-logd-on:
    label: InvertedPendulum-v5, log D reward, absorbing on
    command: python recipes/dac/dac_sac.py reward.form=log_d absorbing=true seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0, 1000.0]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 2356.5
    cells: {absorbing: 'on'}
    tags: [slow]
  ip-logd-off:
    label: InvertedPendulum-v5, log D reward, absorbing off
    command: python recipes/dac/dac_sac.py reward.form=log_d absorbing=false seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 4.2, std: 0.0}
    per_seed: [4.2, 4.2, 4.2]
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 2523.6
    cells: {absorbing: 'off'}
    tags: [slow]
  ip-default:
    label: DAC-SAC, InvertedPendulum-v5, the defaults
    command: python recipes/dac/dac_sac.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0, 1000.0]
    robust:
      k: 3
      value: {mean: 1000.0, std: 0.0}
      per_seed: [1000.0, 1000.0, 1000.0]
    tolerance: 50.0
    commit: 8f88a85
    duration_s: 3422.5
    cells: {first: '14k, 16k, 12k'}
    note: All three seeds re-run at 8f88a85 reach 1000 first after 14k, 16k and 12k env steps, as recorded.
    tags: [cheap]
  ip-default.normalised:
    label: 'DAC-SAC, InvertedPendulum-v5, the defaults: normalised'
    command: python recipes/dac/dac_sac.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0, 1.0, 1.0]
    tolerance: 0.05
    commit: 8f88a85
    duration_s: 3422.5
    tags: [cheap]
tables:
  gail-ratio:
    columns:
    - {header: env, field: cells.env}
    - {header: seeds, field: seeds}
    - {header: 'final return, normalised (per seed)', field: per_seed, format: .3f}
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
    - {header: first evaluation ≥ 0.9, field: cells.first}
    - {header: GAIL-PPO / DAC env steps to 0.9, field: cells.ratio}
    - {header: measured at, field: commit}
    rows: [hopper, halfcheetah, walker2d, walker-walk]
  trajectories:
    columns:
    - {header: trajectories, field: cells.n, align: right}
    - {header: 'DAC normalised, per seed', field: per_seed, format: .3f}
    - header: mean
      field: mean
      format: .3f
      bold: true
      align: right
    - {header: 'BC, the same trajectories', field: per_seed, format: .2f, of: .bc}
    - header: mean
      field: mean
      format: .2f
      of: .bc
      align: right
    - {header: measured at, field: commit}
    rows: [traj1, traj4]
  goal-chain:
    columns:
    - {header: reward form, field: cells.form}
    - {header: absorbing, field: cells.absorbing}
    - {header: success per seed, field: cells.success_text}
    - {header: mean success, field: mean, format: .2f, align: right}
    - {header: pit rate, field: cells.pit, align: right}
    - {header: episode length, field: cells.length, align: right}
    - {header: measured at, field: commit}
    rows: [goal-chain-gail-on, goal-chain-gail-off, goal-chain-log_d-on, goal-chain-log_d-off, goal-chain-airl-on, goal-chain-airl-off]
  log-d:
    columns:
    - {header: absorbing, field: cells.absorbing}
    - {header: command, field: command}
    - {header: seeds, field: seeds}
    - {header: 'final return, per seed', field: per_seed, format: .1f}
    - {header: measured at, field: commit}
    rows: [ip-logd-on, ip-logd-off]
  inverted-pendulum:
    columns:
    - {header: seeds, field: seeds}
    - {header: 'final return, per seed', field: per_seed, format: .1f}
    - header: normalised
      field: mean
      format: .3f
      of: .normalised
      align: right
    - {header: first evaluation at 1000, field: cells.first}
    - {header: measured at, field: commit}
    rows: [ip-default]
  spot:
    columns:
    - {header: row, field: label}
    - {header: recorded seeds, field: seeds}
    - {header: 'recorded, per seed', field: per_seed, format: .3f}
    - {header: measured at, field: commit}
    - {header: re-run on later code, template: 'seed {spot.seeds}: {spot.per_seed:.3f}'}
    - {header: re-run at, field: spot.commit}
    rows: [hopper]
