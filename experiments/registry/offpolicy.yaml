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
tables:
  pwil:
    columns:
    - {header: run, field: label}
    - {header: seeds, field: seeds}
    - {header: final return (of 1000), template: '**{mean:.1f}**', align: right}
    - {header: 'evaluations every 2k env steps', field: cells.curve}
    - {header: measured at, field: commit}
    rows: [pwil-ip]
