study: zoo
title: The expert zoo
defaults:
  tags: [zoo]
rows:
  pendulum-v1:
    label: 'the zoo''s gym:Pendulum-v1 expert: return of its demonstrations'
    command: ilrl zoo train gym:Pendulum-v1
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Pendulum-v1/metadata.json, key: expert.demo_return_mean}
    value: {mean: -142.9, std: 0.0}
    per_seed: [-142.9]
    tolerance: 7.1450000000000005
    commit: d647983
    cells: {env: 'gym:Pendulum-v1', steps: 12k, when: ''}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [-143.137]
    tags: [slow]
  pendulum-v1.random:
    label: 'the zoo''s gym:Pendulum-v1 entry: a random policy''s return'
    command: ilrl zoo train gym:Pendulum-v1
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Pendulum-v1/metadata.json, key: random_return}
    value: {mean: -1107.4, std: 0.0}
    per_seed: [-1107.4]
    tolerance: 110.74000000000001
    commit: d647983
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [-1107.38]
    tags: [slow]
  invertedpendulum-v5:
    label: 'the zoo''s gym:InvertedPendulum-v5 expert: return of its demonstrations'
    command: ilrl zoo train gym:InvertedPendulum-v5
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_InvertedPendulum-v5/metadata.json, key: expert.demo_return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0]
    tolerance: 50.0
    commit: d61e41b
    cells: {env: 'gym:InvertedPendulum-v5', steps: 15k, when: ''}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [323.64]
    tags: [slow]
  invertedpendulum-v5.random:
    label: 'the zoo''s gym:InvertedPendulum-v5 entry: a random policy''s return'
    command: ilrl zoo train gym:InvertedPendulum-v5
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_InvertedPendulum-v5/metadata.json, key: random_return}
    value: {mean: 3.8, std: 0.0}
    per_seed: [3.8]
    tolerance: 5.0
    commit: d61e41b
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [4.8]
    tags: [slow]
  hopper-v5:
    label: 'the zoo''s gym:Hopper-v5 expert: return of its demonstrations'
    command: ilrl zoo train gym:Hopper-v5
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Hopper-v5/metadata.json, key: expert.demo_return_mean}
    value: {mean: 3314.3, std: 0.0}
    per_seed: [3314.3]
    tolerance: 165.71500000000003
    commit: a7214cd
    cells: {env: 'gym:Hopper-v5', steps: 200k, when: ' (best, at 190k)'}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    tags: [slow]
  hopper-v5.random:
    label: 'the zoo''s gym:Hopper-v5 entry: a random policy''s return'
    command: ilrl zoo train gym:Hopper-v5
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Hopper-v5/metadata.json, key: random_return}
    value: {mean: 11.4, std: 0.0}
    per_seed: [11.4]
    tolerance: 5.0
    commit: a7214cd
    tags: [slow]
  halfcheetah-v5:
    label: 'the zoo''s gym:HalfCheetah-v5 expert: return of its demonstrations'
    command: ilrl zoo train gym:HalfCheetah-v5 total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_HalfCheetah-v5/metadata.json, key: expert.demo_return_mean}
    value: {mean: 5962.2, std: 0.0}
    per_seed: [5962.2]
    tolerance: 298.11
    commit: e74f914
    cells: {env: 'gym:HalfCheetah-v5', steps: 200k, when: ' (last, at 200k)'}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    tags: [slow]
  halfcheetah-v5.random:
    label: 'the zoo''s gym:HalfCheetah-v5 entry: a random policy''s return'
    command: ilrl zoo train gym:HalfCheetah-v5 total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_HalfCheetah-v5/metadata.json, key: random_return}
    value: {mean: -282.3, std: 0.0}
    per_seed: [-282.3]
    tolerance: 28.230000000000004
    commit: e74f914
    tags: [slow]
  walker2d-v5:
    label: 'the zoo''s gym:Walker2d-v5 expert: return of its demonstrations'
    command: ilrl zoo train gym:Walker2d-v5 total_frames=300000 init_random_frames=10000 eval_every=20000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Walker2d-v5/metadata.json, key: expert.demo_return_mean}
    value: {mean: 3479.3, std: 0.0}
    per_seed: [3479.3]
    tolerance: 173.96500000000003
    commit: bc6ca10
    cells: {env: 'gym:Walker2d-v5', steps: 300k, when: ' (best, at 280k)'}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    tags: [slow]
  walker2d-v5.random:
    label: 'the zoo''s gym:Walker2d-v5 entry: a random policy''s return'
    command: ilrl zoo train gym:Walker2d-v5 total_frames=300000 init_random_frames=10000 eval_every=20000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: gym_Walker2d-v5/metadata.json, key: random_return}
    value: {mean: 1.7, std: 0.0}
    per_seed: [1.7]
    tolerance: 5.0
    commit: bc6ca10
    tags: [slow]
  dmc-cheetah-run:
    label: 'the zoo''s dmc:cheetah-run expert: return of its demonstrations'
    command: ilrl zoo train --n-snapshot-demos 5 dmc:cheetah-run total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: dmc_cheetah-run/metadata.json, key: expert.demo_return_mean}
    value: {mean: 555.2, std: 0.0}
    per_seed: [555.2]
    tolerance: 27.760000000000005
    commit: 5dd17fe
    cells: {env: 'dmc:cheetah-run', steps: 200k, when: ' (last, at 200k)'}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    tags: [slow]
  dmc-cheetah-run.random:
    label: 'the zoo''s dmc:cheetah-run entry: a random policy''s return'
    command: ilrl zoo train --n-snapshot-demos 5 dmc:cheetah-run total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: dmc_cheetah-run/metadata.json, key: random_return}
    value: {mean: 4.1, std: 0.0}
    per_seed: [4.1]
    tolerance: 5.0
    commit: 5dd17fe
    tags: [slow]
  dmc-walker-walk:
    label: 'the zoo''s dmc:walker-walk expert: return of its demonstrations'
    command: ilrl zoo train --n-snapshot-demos 5 dmc:walker-walk total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: dmc_walker-walk/metadata.json, key: expert.demo_return_mean}
    value: {mean: 965.8, std: 0.0}
    per_seed: [965.8]
    tolerance: 48.29
    commit: 78efd46
    cells: {env: 'dmc:walker-walk', steps: 203k, when: ' (best, at 180k)'}
    note: The shipped entry in ilrl/experts/zoo/ holds the figure (metadata.json); --out keeps a re-run from replacing it.
    tags: [slow]
  dmc-walker-walk.random:
    label: 'the zoo''s dmc:walker-walk entry: a random policy''s return'
    command: ilrl zoo train --n-snapshot-demos 5 dmc:walker-walk total_frames=200000
    run_args: --out {run_dir}
    seeds: [0]
    metric: {file: dmc_walker-walk/metadata.json, key: random_return}
    value: {mean: 31.7, std: 0.0}
    per_seed: [31.7]
    tolerance: 5.0
    commit: 78efd46
    tags: [slow]
tables:
  readme:
    columns:
    - {header: env, field: cells.env}
    - {header: expert return, field: mean, format: .1f, align: right}
    - header: random
      field: mean
      format: .1f
      of: .random
      align: right
    - {header: env steps, field: cells.steps, align: right}
    rows: &id001 [pendulum-v1, invertedpendulum-v5, hopper-v5, halfcheetah-v5, walker2d-v5, dmc-cheetah-run, dmc-walker-walk]
  sac:
    columns:
    - {header: env, field: cells.env}
    - {header: expert return (checkpoint), template: '{mean:.1f}{cells.when}', align: right}
    - header: random
      field: mean
      format: .1f
      of: .random
      align: right
    - {header: env steps, field: cells.steps, align: right}
    - {header: command, field: command}
    - {header: measured at, field: commit}
    - {header: re-trained on the current recipe, template: '{spot.per_seed:.1f} at {spot.commit}', empty: —, align: right}
    rows: *id001
