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
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2263.68, std: 1719.04}
    per_seed: [3374.31, 283.6, 3133.14]
    tolerance: 3438.1
    commit: 5f9b35f..5ffd173
    duration_s: 541.4
    cells: {normalised: '1.018, 0.082, 0.945', env: Hopper-v5, noise: snapshots}
    note: 'Seed 0 ran at 5f9b35f, seeds 1 and 2 at 5ffd173 (the same VILD, RIL-Co and PPO code), all with the default ppo.compile=auto. The six evaluations: seed 0 577, 562, 2997, 298, 3306, 3410; seed 1 830, 1067, 3073, 3141, 3247, 282; seed 2 2496, 819, 2278, 2071, 1762, 3071. The last evaluation of one seed swings by 3000.'
  hopper-snap-gail:
    label: GAIL (logistic), Hopper-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=snapshots env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0
      bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2426.83, std: 1648.39}
    per_seed: [3351.56, 3405.24, 523.69]
    tolerance: 3296.8
    commit: 5f9b35f..5ffd173
    duration_s: 468.8
    cells: {normalised: '1.011, 1.028, 0.155', env: Hopper-v5, noise: snapshots}
    note: 'Seed 0 ran at 5f9b35f, seeds 1 and 2 at 5ffd173 (the same code), with the default ppo.compile=auto. Evaluations of seeds 1 and 2: 1308, 2567, 3149, 2946, 3302, 3412 and 313, 2394, 288, 3436, 3460, 530.'
  hopper-snap-rilco:
    label: RIL-Co (AP), Hopper-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py demos.noise=snapshots env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0
      bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2250.42, std: 875.68}
    per_seed: [3261.05, 1772.94, 1717.26]
    tolerance: 1751.4
    commit: 5ffd173
    duration_s: 323.0
    cells: {normalised: '0.984, 0.533, 0.516', env: Hopper-v5, noise: snapshots}
    note: 'Evaluations: seed 0 1244, 741, 910, 2363, 2969, 3257; seed 1 660, 2633, 2539, 1215, 2999, 1774; seed 2 2071, 2387, 2688, 3110, 1248, 1897.'
  hopper-gauss-bc:
    label: BC, Hopper-v5, Gaussian noise
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null
      normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=gaussian seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2057.7, std: 652.67}
    per_seed: [1578.39, 2801.02, 1793.68]
    tolerance: 1305.3
    commit: 5ffd173
    duration_s: 164.0
    cells: {normalised: '0.474, 0.845, 0.540', env: Hopper-v5, noise: Gaussian}
    note: 'BC builds the same noisy set as the VILD, GAIL and RIL-Co rows of its seed (ilrl.experts.build_noisy_demonstrations with the same keys). Its 20 evaluations (every 500 updates) stay between 162 and 2960.'
  hopper-snap-bc:
    label: BC, Hopper-v5, snapshot mixture
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null
      normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=snapshots seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1235.17, std: 421.49}
    per_seed: [1181.57, 1680.89, 843.04]
    tolerance: 843.0
    commit: 5ffd173
    duration_s: 196.0
    cells: {normalised: '0.354, 0.505, 0.252', env: Hopper-v5, noise: snapshots}
    note: 'Its 20 evaluations (every 500 updates) swing between about 860 and 3340 on every seed.'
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
    rows: [hopper-gauss-vild, hopper-gauss-gail, hopper-gauss-rilco, hopper-gauss-bc, hopper-snap-vild, hopper-snap-gail,
      hopper-snap-rilco, hopper-snap-bc, ip-gauss-vild, ip-gauss-gail, ip-gauss-rilco]
