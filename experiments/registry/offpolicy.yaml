study: offpolicy
title: Off-policy imitation beyond the adversarial (SQIL, PWIL, IQ-Learn) on MuJoCo
defaults:
  tags: [offpolicy, slow]
rows:
  pwil-ip:
    label: PWIL-SAC, InvertedPendulum-v5, 10 zoo trajectories, 20k env steps
    command: python recipes/pwil/pwil_sac.py env=gym:InvertedPendulum-v5 total_frames=20000 init_random_frames=1000 eval_every=2000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0]
    tolerance: 100.0
    commit: afb002f
    duration_s: 1180.0
    cells: {curve: '34.6, 67.8, 112.4, 146.4, 88.6, 85.2, 107.4, 141.0, 116.0, 1000.0'}
    note: The evaluation at 18k env steps was 116.0; the run reached 1000 at its last evaluation, so one seed and one budget say little yet.
  iq-learn-ip:
    label: IQ-Learn (continuous), one critic, InvertedPendulum-v5, 10 zoo trajectories, 14k env steps
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 demos.n_trajectories=10 total_frames=14000 init_random_frames=1000 eval_every=2000 eval_episodes=5 loss.num_qvalue_nets=1 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 611.667, std: 446.763}
    per_seed: [1000.0, 711.6, 123.4]
    tolerance: 893.5
    commit: 62c17ee
    duration_s: 1500.0
    cells: {curve: 'seed 0: 54.8, 71.4, 103.0, 1000.0, 858.0, 1000.0, 1000.0 / seed 1: 63.6, 200.8, 1000.0, 65.4, 67.0, 115.0, 711.6 / seed 2: 43.6, 83.0, 116.0, 70.2, 119.8, 101.0, 123.4'}
    note: Seed 0 reaches 1000 at 8k env steps and ends there (858 once between); seed 1 reaches 1000 at 6k, falls to about 100 and ends at 711.6; seed 2 stays near 100. The tolerance is twice the spread over seeds, which is that wide.
  iq-learn-ip-twin:
    label: IQ-Learn (continuous), twin critics, InvertedPendulum-v5, 10 zoo trajectories, 14k env steps
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 demos.n_trajectories=10 total_frames=14000 init_random_frames=1000 eval_every=2000 eval_episodes=5 loss.num_qvalue_nets=2 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 678.867, std: 556.219}
    per_seed: [1000.0, 1000.0, 36.6]
    tolerance: 1112.4
    commit: 0d5623b
    duration_s: 2353.0
    cells: {curve: 'seed 0: 88.0, 81.0, 66.8, 60.4, 79.2, 1000.0, 1000.0 / seed 1: 131.8, 98.2, 72.4, 102.2, 1000.0, 1000.0, 1000.0 / seed 2: 96.2, 59.0, 53.4, 45.2, 68.4, 35.4, 36.6'}
    note: Seeds 0 and 1 reach 1000 at 12k and 10k env steps and stay there to the end; seed 2 stays below 100. The tolerance is twice the spread over seeds.
  iq-learn-hopper-twin:
    label: IQ-Learn (continuous), twin critics, Hopper-v5, 1 zoo trajectory, 50k env steps
    command: python recipes/iq_learn/iq_learn_sac.py loss.num_qvalue_nets=2 total_frames=50000 eval_every=10000 eval_episodes=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.9957, std: 0.0335}
    per_seed: [0.966, 0.989, 1.032]
    robust: {k: 3, curve: eval/normalized_return, value: {mean: 0.8927, std: 0.1213}, per_seed: [0.945, 0.979, 0.754]}
    tolerance: 0.100
    commit: 6070468..4590272
    duration_s: 3600.0
    cells: {curve: 'seed 0: 0.26, 0.67, 0.88, 0.99, 0.97 / seed 1: 0.29, 0.34, 0.96, 0.99, 0.99 / seed 2: 0.07, 0.94, 0.26, 0.97, 1.03'}
    note: Read from runs of the same command with a longer total_frames (200000 for seed 0, 80000 for seeds 1 and 2), stopped after their 50k evaluation; total_frames only sets the loop's length, so their evaluations up to 50k are this command's. The recipe's code is the same at both commits. Seed 0 went on to 0.87, 1.01 and 1.02 at 60k, 70k and 80k.
  iq-learn-halfcheetah-twin:
    label: IQ-Learn (continuous), twin critics, HalfCheetah-v5, 1 zoo trajectory, 50k env steps
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:HalfCheetah-v5 total_frames=50000 eval_every=10000 eval_episodes=5 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: normalized_return}
    value: {mean: 0.3225, std: 0.2246}
    per_seed: [0.103, 0.312, 0.552]
    robust: {k: 3, curve: eval/normalized_return, value: {mean: 0.3483, std: 0.0741}, per_seed: [0.267, 0.413, 0.365]}
    tolerance: 0.450
    commit: 76b249d..c3e4b5f
    duration_s: 8343.0
    cells: {curve: 'seed 0: 0.02, 0.13, 0.27, 0.43, 0.10 / seed 1: 0.01, 0.23, 0.42, 0.51, 0.31 / seed 2: 0.01, 0.14, 0.28, 0.26, 0.55'}
    note: Seed 0 ran at 76b249d, seeds 1 and 2 at c3e4b5f, whose IQ-Learn update computes bitwise the same (tests/fast/test_iq_direct.py). The evaluations swing between consecutive evaluations (seed 0 at 0.43 at 40k and 0.10 at 50k; its five final episodes returned -192 to 1164). The tolerance is twice the spread over seeds.
  iq-offline-ip-n1:
    label: 'offline IQ-Learn (continuous, twin critics), InvertedPendulum-v5, 1 zoo trajectory, 5000 updates'
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 online=false loss.value=expert updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=1 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 22.9333, std: 4.41059}
    per_seed: [27.8, 21.8, 19.2]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 23.8, std: 4.45421}, per_seed: [28.6, 23, 19.8]}
    tolerance: 8.82119
    commit: 5ffd173
    duration_s: 558.0
    cells: {first: 'never, never, never', n: '1', method: 'offline IQ-Learn', curve: 'seed 0: 31.2, 31.2, 28.8, 29.2, 27.8 / seed 1: 25.4, 26.0, 25.0, 22.2, 21.8 / seed 2: 19.2, 23.8, 21.0, 19.2, 19.2'}
  bc-offline-ip-n1:
    label: 'BC, InvertedPendulum-v5, 1 zoo trajectory, 5000 updates'
    command: python recipes/bc/bc.py env=gym:InvertedPendulum-v5 demos.n_transitions=null updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=1 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 22.9333, std: 3.25781}
    per_seed: [25.2, 24.4, 19.2]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 23.5111, std: 0.976008}, per_seed: [24.4, 22.4667, 23.6667]}
    tolerance: 6.51562
    commit: 5ffd173
    duration_s: 28.2
    cells: {first: 'never, never, never', n: '1', method: 'BC', curve: 'seed 0: 21.8, 23.0, 24.8, 25.0, 23.4 / seed 1: 22.6, 19.6, 19.8, 18.6, 29.0 / seed 2: 25.2, 15.4, 22.2, 24.8, 24.0'}
  iq-offline-ip-n3:
    label: 'offline IQ-Learn (continuous, twin critics), InvertedPendulum-v5, 3 zoo trajectories, 5000 updates'
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 online=false loss.value=expert updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=3 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 35.2667, std: 10.0426}
    per_seed: [45.8, 34.2, 25.8]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 33.1556, std: 6.83011}, per_seed: [40.8667, 30.7333, 27.8667]}
    tolerance: 20.0852
    commit: 5ffd173
    duration_s: 470.9
    cells: {first: 'never, never, never', n: '3', method: 'offline IQ-Learn', curve: 'seed 0: 31.4, 34.6, 36.2, 40.6, 45.8 / seed 1: 26.2, 26.2, 28.6, 29.4, 34.2 / seed 2: 19.2, 25.0, 26.8, 31.0, 25.8'}
  bc-offline-ip-n3:
    label: 'BC, InvertedPendulum-v5, 3 zoo trajectories, 5000 updates'
    command: python recipes/bc/bc.py env=gym:InvertedPendulum-v5 demos.n_transitions=null updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=3 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 71.8, std: 22.6424}
    per_seed: [95.2, 70.2, 50]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 69.4, std: 17.7114}, per_seed: [87.4667, 68.6667, 52.0667]}
    tolerance: 45.2849
    commit: 5ffd173
    duration_s: 26.5
    cells: {first: 'never, never, never', n: '3', method: 'BC', curve: 'seed 0: 65.8, 63.4, 84.4, 90.0, 88.0 / seed 1: 41.6, 43.4, 61.6, 71.2, 73.2 / seed 2: 31.6, 38.8, 44.6, 57.0, 54.6'}
  iq-offline-ip-n10:
    label: 'offline IQ-Learn (continuous, twin critics), InvertedPendulum-v5, 10 zoo trajectories, 5000 updates'
    command: python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 online=false loss.value=expert updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=10 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 28.4, std: 25.329}
    per_seed: [57, 8.8, 19.4]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 31.8889, std: 16.2697}, per_seed: [50.6667, 22, 23]}
    tolerance: 50.6581
    commit: 5ffd173
    duration_s: 506.7
    cells: {first: 'never, never, never', n: '10', method: 'offline IQ-Learn', curve: 'seed 0: 34.2, 52.8, 46.6, 48.4, 57.0 / seed 1: 31.6, 38.8, 31.4, 25.8, 8.8 / seed 2: 21.8, 29.6, 27.0, 22.6, 19.4'}
  bc-offline-ip-n10:
    label: 'BC, InvertedPendulum-v5, 10 zoo trajectories, 5000 updates'
    command: python recipes/bc/bc.py env=gym:InvertedPendulum-v5 demos.n_transitions=null updates=5000 eval_every=1000 eval_episodes=5 demos.n_trajectories=10 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000, std: 0}
    per_seed: [1000, 1000, 1000]
    robust: {k: 3, curve: eval/return_mean, value: {mean: 917.156, std: 143.491}, per_seed: [1000, 1000, 751.467]}
    tolerance: 50.0
    commit: 5ffd173
    duration_s: 74.0
    cells: {first: '2000, 3000, 4000', n: '10', method: 'BC', curve: 'seed 0: 99.4, 1000.0, 1000.0, 1000.0, 1000.0 / seed 1: 71.6, 150.2, 1000.0, 1000.0, 1000.0 / seed 2: 72.0, 68.8, 254.4, 1000.0, 1000.0'}
tables:
  pwil:
    columns:
    - {header: run, field: label}
    - {header: seeds, field: seeds}
    - {header: final return (of 1000), template: '**{mean:.1f}**', align: right}
    - {header: 'evaluations every 2k env steps', field: cells.curve}
    - {header: measured at, field: commit}
    rows: [pwil-ip]
  iq-learn:
    columns:
    - {header: run, field: label}
    - {header: seeds, field: seeds}
    - {header: final return (of 1000), template: '**{mean:.1f}** ± {std:.1f}', align: right}
    - {header: per seed, field: per_seed}
    - {header: 'evaluations every 2k env steps, per seed', field: cells.curve}
    - {header: measured at, field: commit}
    rows: [iq-learn-ip, iq-learn-ip-twin]
  iq-learn-mujoco:
    columns:
    - {header: run, field: label}
    - {header: seeds, field: seeds}
    - {header: 'normalised return at 50k env steps', template: '**{mean:.2f}** ± {std:.2f}', align: right}
    - {header: per seed, field: per_seed, format: .2f}
    - {header: 'mean of the last 3 evaluations', field: robust.mean, format: .2f, align: right}
    - {header: 'evaluations every 10k env steps, per seed', field: cells.curve}
    - {header: measured at, field: commit}
    rows: [iq-learn-hopper-twin, iq-learn-halfcheetah-twin]
  offline-ip:
    columns:
    - {header: N, field: cells.n, align: right}
    - {header: method, field: cells.method}
    - {header: seeds, field: seeds}
    - {header: 'final return (of 1000)', template: '**{mean:.1f}** ± {std:.1f}', align: right}
    - {header: per seed, field: per_seed, format: .1f}
    - {header: 'first evaluation at 1000 (updates)', field: cells.first}
    - {header: 'evaluations every 1000 updates, per seed', field: cells.curve}
    - {header: measured at, field: commit}
    rows: [iq-offline-ip-n1, bc-offline-ip-n1, iq-offline-ip-n3, bc-offline-ip-n3, iq-offline-ip-n10, bc-offline-ip-n10]
