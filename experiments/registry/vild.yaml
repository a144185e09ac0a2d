study: vild
title: VILD against GAIL and RIL-Co (AP) on noisy demonstrations (noise rate 0.4)
defaults:
  tags: [vild, slow]
rows:
  hopper-gauss-vild:
    label: VILD (PPO), Hopper-v5, Gaussian noise
    command: python recipes/vild/vild_ppo.py env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000
      eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 3002.96, std: 245.72}
    per_seed: [2725.94, 3194.59, 3088.36]
    tolerance: 491.4
    commit: 2abb261
    cells: {normalised: '0.822, 0.964, 0.932', env: Hopper-v5, noise: Gaussian}
    note: All three seeds ran eager PPO updates (the recipe had ppo.compile=false then; seeds 0-1 at 250a695, seed 2 at 2abb261);
      the default now compiles them (add ppo.compile=false to re-run as measured).
  hopper-gauss-gail:
    label: GAIL (logistic), Hopper-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=gaussian env=gym:Hopper-v5 normalize=true
      total_frames=307200 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 3068.27, std: 196.44}
    per_seed: [2858.12, 3247.29, 3099.41]
    tolerance: 392.9
    commit: 2abb261
    cells: {normalised: '0.862, 0.980, 0.935', env: Hopper-v5, noise: Gaussian}
    note: Seeds 0 and 1 ran eager PPO updates (before compile=auto); seed 2 ran the current default (ppo.compile=auto).
  hopper-gauss-rilco:
    label: RIL-Co (AP), Hopper-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py demos.noise=gaussian env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0
      bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2569.19, std: 173.51}
    per_seed: [2452.18, 2486.86, 2768.54]
    tolerance: 347.0
    commit: 2abb261
    cells: {normalised: '0.739, 0.749, 0.835', env: Hopper-v5, noise: Gaussian}
    note: Seeds 0 and 1 ran eager PPO updates (before compile=auto); seed 2 ran the current default (ppo.compile=auto).
  hopper-snap-vild:
    label: VILD (PPO), Hopper-v5, snapshot mixture
    command: python recipes/vild/vild_ppo.py demos.noise=snapshots env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0
      bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 3374.31, std: 0.0}
    per_seed: [3374.31]
    tolerance: 100.0
    commit: 5f9b35f
    duration_s: 224.4
    cells: {normalised: '1.018', env: Hopper-v5, noise: snapshots}
    note: 'Measured with the default ppo.compile=auto; its six evaluations were 577, 562, 2997, 298, 3306 and 3410. At 250a695 (eager PPO) the same command reached 3316.9 mid-run and ended at 1069.5 (0.320): one seed''s last evaluation swings that far.'
  hopper-snap-gail:
    label: GAIL (logistic), Hopper-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=snapshots env=gym:Hopper-v5 normalize=true
      total_frames=307200 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 3351.56, std: 0.0}
    per_seed: [3351.56]
    tolerance: 100.0
    commit: 5f9b35f
    duration_s: 182.8
    cells: {normalised: '1.011', env: Hopper-v5, noise: snapshots}
    note: Measured with the default ppo.compile=auto; at 250a695 (eager PPO) the same command ended at 3317.7 (1.001).
  ip-gauss-vild:
    label: VILD (PPO), InvertedPendulum-v5, Gaussian noise
    command: python recipes/vild/vild_ppo.py total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [1]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0]
    tolerance: 50.0
    commit: 5f9b35f
    duration_s: 164.0
    cells: {normalised: '1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: Measured with the default ppo.compile=auto; an eager run at 250a695 (ppo.compile=false) gave the same 1000 on every seed.
  ip-gauss-gail:
    label: GAIL (logistic), InvertedPendulum-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=gaussian total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0]
    tolerance: 50.0
    commit: 5f9b35f
    duration_s: 334.0
    cells: {normalised: '1.000, 1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: Measured with the default ppo.compile=auto; an eager run at 250a695 (ppo.compile=false) gave the same 1000 on every seed.
  ip-gauss-rilco:
    label: RIL-Co (AP), InvertedPendulum-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py demos.noise=gaussian total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0]
    tolerance: 50.0
    commit: 5f9b35f
    duration_s: 163.4
    cells: {normalised: '1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: Measured with the default ppo.compile=auto; an eager run at 250a695 (ppo.compile=false) gave the same 1000 on every seed.
tables:
  noisy:
    columns:
    - {header: method, field: label}
    - {header: seeds, field: seeds}
    - {header: return (mean ± std over seeds), template: '**{mean:.1f}** ± {std:.1f}', align: right}
    - {header: per seed, field: per_seed, format: .1f}
    - {header: normalised per seed, field: cells.normalised}
    - {header: measured at, field: commit}
    rows: [hopper-gauss-vild, hopper-gauss-gail, hopper-gauss-rilco, hopper-snap-vild, hopper-snap-gail, ip-gauss-vild, ip-gauss-gail,
      ip-gauss-rilco]
