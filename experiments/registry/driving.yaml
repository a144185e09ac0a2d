study: driving
title: BC vs DAgger on highway-env's racetrack (the CARLA table of the driving paper)
defaults:
  tags: [driving, slow]
rows:
  bc:
    label: 'BC'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.BC}
    value: {mean: -225.534, std: 88.308}
    per_seed: [-173.161, -327.49, -175.95]
    tolerance: 176.6
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '18', paper: '237.4 (18)'}
  dagger-1:
    label: 'DAgger, iteration 1'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.DAgger 1}
    value: {mean: 250.977, std: 84.837}
    per_seed: [153.016, 300.0, 299.915]
    tolerance: 169.7
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '38', paper: '465.82 (38)'}
  dagger-2:
    label: 'DAgger, iteration 2'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.DAgger 2}
    value: {mean: 270.330, std: 51.390}
    per_seed: [210.989, 300.0, 300.0]
    tolerance: 102.8
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '58', paper: '427.52 (58)'}
  dagger-3:
    label: 'DAgger, iteration 3'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.DAgger 3}
    value: {mean: 270.344, std: 51.366}
    per_seed: [211.031, 300.0, 300.0]
    tolerance: 102.8
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '78', paper: '—'}
  dagger-4:
    label: 'DAgger, iteration 4'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.DAgger 4}
    value: {mean: 280.006, std: 34.630}
    per_seed: [240.018, 300.0, 300.0]
    tolerance: 69.3
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '98', paper: '—'}
  infogail-0:
    label: 'InfoGAIL on BC''s data'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: "per_seed.InfoGAIL (BC's data)"}
    value: {mean: 299.997, std: 0.005}
    per_seed: [299.991, 300.0, 300.0]
    tolerance: 10.0
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '18', paper: '308.13 (18)'}
  infogail-1:
    label: 'InfoGAIL on DAgger 1''s data'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: "per_seed.InfoGAIL (DAgger 1's data)"}
    value: {mean: 299.991, std: 0.016}
    per_seed: [299.973, 300.0, 300.0]
    tolerance: 10.0
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '38', paper: '310.84 (38)'}
  infogail-2:
    label: 'InfoGAIL on DAgger 2''s data'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: "per_seed.InfoGAIL (DAgger 2's data)"}
    value: {mean: 300.0, std: 0.0}
    per_seed: [300.0, 300.0, 300.0]
    tolerance: 10.0
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '58', paper: '319.98 (58)'}
  expert:
    label: 'Expert (pure pursuit)'
    command: python recipes/dagger/highway_table.py --infogail 0 1 2
    run_args: --out {run_dir}/racetrack_dagger.csv --work-dir {run_dir}
    seeds: [0, 1, 2]
    metric: {file: racetrack_dagger.json, key: per_seed.expert}
    value: {mean: 300.000, std: 0.000}
    per_seed: [300.0, 300.0, 300.0]
    tolerance: 5.0
    commit: '4590272'
    duration_s: 5024.0
    cells: {trajectories: '—', paper: '—'}
  bc-38:
    label: 'BC on 38 expert trajectories (10k updates)'
    command: python recipes/dagger/highway_table.py --iterations 0 --bc-sizes 38 58 98 --bc-updates 10000
    run_args: --out {run_dir}/racetrack_bc_control.csv
    seeds: [0, 1, 2]
    metric: {file: racetrack_bc_control.json, key: per_seed.BC 38}
    value: {mean: -154.600, std: 319.041}
    per_seed: [-386.955, 209.157, -286.001]
    tolerance: 638.2
    commit: 0b03210
    cells: {trajectories: '38', paper: '—'}
  bc-58:
    label: 'BC on 58 expert trajectories (10k updates)'
    command: python recipes/dagger/highway_table.py --iterations 0 --bc-sizes 38 58 98 --bc-updates 10000
    run_args: --out {run_dir}/racetrack_bc_control.csv
    seeds: [0, 1, 2]
    metric: {file: racetrack_bc_control.json, key: per_seed.BC 58}
    value: {mean: -79.449, std: 345.313}
    per_seed: [-162.076, 299.682, -375.952]
    tolerance: 690.7
    commit: 0b03210
    cells: {trajectories: '58', paper: '—'}
  bc-98:
    label: 'BC on 98 expert trajectories (10k updates)'
    command: python recipes/dagger/highway_table.py --iterations 0 --bc-sizes 38 58 98 --bc-updates 10000
    run_args: --out {run_dir}/racetrack_bc_control.csv
    seeds: [0, 1, 2]
    metric: {file: racetrack_bc_control.json, key: per_seed.BC 98}
    value: {mean: 25.403, std: 240.803}
    per_seed: [-149.755, 300.0, -74.037]
    tolerance: 481.6
    commit: 0b03210
    cells: {trajectories: '98', paper: '—'}
tables:
  racetrack:
    columns:
    - {header: policy, field: label}
    - {header: trajectories trained on, field: cells.trajectories, align: right}
    - {header: score (mean ± std over seeds; at most 300), template: '**{mean:.1f}** ± {std:.1f}', align: right}
    - {header: per seed, field: per_seed, format: .1f}
    - {header: 'the paper, CARLA (at most 660)', field: cells.paper, align: right}
    - {header: measured at, field: commit}
    rows: [bc, dagger-1, dagger-2, dagger-3, dagger-4, infogail-0, infogail-1, infogail-2, expert, bc-38, bc-58, bc-98]
