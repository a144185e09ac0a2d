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
    value: {mean: 2070.53, std: 1558.05}
    per_seed: [2702.13, 295.853, 3213.62]
    tolerance: 3116.1
    commit: 2cc93cc
    duration_s: 684.5
    cells: {normalised: '0.815, 0.086, 0.970', env: Hopper-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto. The six evaluations: seed 0 939, 2384, 2174, 2117, 2619, 2719; seed 1 154, 198, 225, 263, 274, 360 (it never learns); seed 2 1916, 490, 2768, 3136, 3279, 3215. At 2abb261, with eager PPO updates, the seeds ended at 2726, 3195 and 3088.'
  hopper-gauss-gail:
    label: GAIL (logistic), Hopper-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=gaussian env=gym:Hopper-v5 normalize=true
      total_frames=307200 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 3087.73, std: 202.473}
    per_seed: [3300.2, 3065.97, 2897.01]
    tolerance: 404.9
    commit: 2cc93cc
    duration_s: 425.7
    cells: {normalised: '0.996, 0.925, 0.874', env: Hopper-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto. The six evaluations: seed 0 493, 2827, 2818, 3211, 3368, 3300; seed 1 869, 2757, 296, 574, 310, 3067; seed 2 1628, 1406, 1775, 1498, 2839, 2809.'
  hopper-gauss-rilco:
    label: RIL-Co (AP), Hopper-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py demos.noise=gaussian env=gym:Hopper-v5 normalize=true total_frames=307200 ppo.entropy_coeff=0.0
      bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2052.23, std: 831.984}
    per_seed: [2143.49, 1178.38, 2834.83]
    tolerance: 1664.0
    commit: 2cc93cc
    duration_s: 370.0
    cells: {normalised: '0.646, 0.353, 0.855', env: Hopper-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto. The six evaluations: seed 0 857, 2231, 1020, 1011, 985, 2145; seed 1 1713, 224, 219, 228, 249, 1767; seed 2 1591, 2211, 2362, 2583, 2716, 2850. At 2abb261, with eager PPO updates, the seeds ended at 2452, 2487 and 2769.'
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
    note: 'Seed 0 ran at 5f9b35f, seeds 1 and 2 at 5ffd173 (the same VILD, RIL-Co and PPO code), all with the default ppo.compile=auto.
      The six evaluations: seed 0 577, 562, 2997, 298, 3306, 3410; seed 1 830, 1067, 3073, 3141, 3247, 282; seed 2 2496, 819,
      2278, 2071, 1762, 3071. The last evaluation of one seed swings by 3000.'
  hopper-snap-gail:
    label: GAIL (logistic), Hopper-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=snapshots env=gym:Hopper-v5 normalize=true
      total_frames=307200 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2426.83, std: 1648.39}
    per_seed: [3351.56, 3405.24, 523.69]
    tolerance: 3296.8
    commit: 5f9b35f..5ffd173
    duration_s: 468.8
    cells: {normalised: '1.011, 1.028, 0.155', env: Hopper-v5, noise: snapshots}
    note: 'Seed 0 ran at 5f9b35f, seeds 1 and 2 at 5ffd173 (the same code), with the default ppo.compile=auto. Evaluations
      of seeds 1 and 2: 1308, 2567, 3149, 2946, 3302, 3412 and 313, 2394, 288, 3436, 3460, 530.'
  hopper-snap-rilco:
    label: RIL-Co (AP), Hopper-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py demos.noise=snapshots env=gym:Hopper-v5 normalize=true total_frames=307200
      ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2250.42, std: 875.68}
    per_seed: [3261.05, 1772.94, 1717.26]
    tolerance: 1751.4
    commit: 5ffd173
    duration_s: 323.0
    cells: {normalised: '0.984, 0.533, 0.516', env: Hopper-v5, noise: snapshots}
    note: 'Evaluations: seed 0 1244, 741, 910, 2363, 2969, 3257; seed 1 660, 2633, 2539, 1215, 2999, 1774; seed 2 2071, 2387,
      2688, 3110, 1248, 1897.'
  hopper-gauss-bc:
    label: BC, Hopper-v5, Gaussian noise
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null
      normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=gaussian
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2057.7, std: 652.67}
    per_seed: [1578.39, 2801.02, 1793.68]
    tolerance: 1305.3
    commit: 5ffd173
    duration_s: 164.0
    cells: {normalised: '0.474, 0.845, 0.540', env: Hopper-v5, noise: Gaussian}
    note: BC builds the same noisy set as the VILD, GAIL and RIL-Co rows of its seed (ilrl.experts.build_noisy_demonstrations
      with the same keys). Its 20 evaluations (every 500 updates) stay between 162 and 2960.
  hopper-snap-bc:
    label: BC, Hopper-v5, snapshot mixture
    command: python recipes/bc/bc.py env=gym:Hopper-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null
      normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=snapshots
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1235.17, std: 421.49}
    per_seed: [1181.57, 1680.89, 843.04]
    tolerance: 843.0
    commit: 5ffd173
    duration_s: 196.0
    cells: {normalised: '0.354, 0.505, 0.252', env: Hopper-v5, noise: snapshots}
    note: Its 20 evaluations (every 500 updates) swing between about 860 and 3340 on every seed.
  ip-gauss-vild:
    label: VILD (PPO), InvertedPendulum-v5, Gaussian noise
    command: python recipes/vild/vild_ppo.py total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0, 1000.0]
    tolerance: 50.0
    commit: 2cc93cc
    duration_s: 327.0
    cells: {normalised: '1.000, 1.000, 1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto: every seed ends at 1000.'
  ip-gauss-gail:
    label: GAIL (logistic), InvertedPendulum-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=gaussian total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0, 1000.0]
    tolerance: 50.0
    commit: 2cc93cc
    duration_s: 426.1
    cells: {normalised: '1.000, 1.000, 1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto: every seed ends at 1000.'
  ip-gauss-rilco:
    label: RIL-Co (AP), InvertedPendulum-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py demos.noise=gaussian total_frames=102400 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 1000.0, std: 0.0}
    per_seed: [1000.0, 1000.0, 1000.0]
    tolerance: 50.0
    commit: 2cc93cc
    duration_s: 295.8
    cells: {normalised: '1.000, 1.000, 1.000', env: InvertedPendulum-v5, noise: Gaussian}
    note: 'Re-run at 2cc93cc with the default ppo.compile=auto: every seed ends at 1000.'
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
