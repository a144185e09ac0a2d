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
  halfcheetah-gauss-vild:
    label: VILD (PPO), HalfCheetah-v5, Gaussian noise
    command: python recipes/vild/vild_ppo.py env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 5659.96, std: 725.494}
    per_seed: [6088.11, 6069.48, 4822.3]
    tolerance: 1451.0
    commit: 2cc93cc
    duration_s: 919.6
    cells: {normalised: '1.020, 1.017, 0.817', env: HalfCheetah-v5, noise: Gaussian}
    note: 'Evaluations (every 25 iterations): seed 0 -254, 1944, 4612, 5880, 6032, 6150, 6006, 5965, 6067, 6162, 6153, 5961, 5925, 5885, 5968, 6007, 6082, 6144, 6098; seed 1 4034, 4276, -453, 2929, 5414, 4329, 5312, 5082, 5801, 5815, 5284, 5333, 5323, 5320, 4948, 5997, 5990, 6049, 6002; seed 2 5403, 4683, 5495, 5670, 5725, 6031, 6199, 6166, 5929, 5985, 6048, 6044, 5960, 6017, 6084, 6049, 5984, 5390, 4757.'
  halfcheetah-gauss-gail:
    label: GAIL (logistic), HalfCheetah-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=gaussian env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 6040.52, std: 114.154}
    per_seed: [6080.41, 6129.38, 5911.77]
    tolerance: 300.0
    commit: 2cc93cc
    duration_s: 784.3
    cells: {normalised: '1.019, 1.027, 0.992', env: HalfCheetah-v5, noise: Gaussian}
    note: 'Evaluations (every 25 iterations): seed 0 4815, 4872, 4781, 5238, 5710, 5811, 5956, 6036, 6127, 6179, 6136, 6192, 6200, 6157, 6108, 6165, 6071, 6068, 6032; seed 1 3577, 4593, 5200, 5532, 5013, 5858, 5918, 5932, 5745, 5961, 6012, 6157, 6079, 6169, 6192, 5921, 6186, 6253, 6122; seed 2 -94, 1075, 5741, 5837, 5925, 5902, 5975, 6160, 6124, 6094, 5960, 6089, 6132, 6099, 5675, 5967, 6038, 6079, 6096.'
  halfcheetah-gauss-rilco:
    label: RIL-Co (AP), HalfCheetah-v5, Gaussian noise
    command: python recipes/rilco/rilco_ppo.py demos.noise=gaussian env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 6046.69, std: 329.365}
    per_seed: [5668.26, 6203.12, 6268.68]
    tolerance: 658.7
    commit: 2cc93cc
    duration_s: 837.7
    cells: {normalised: '0.953, 1.039, 1.049', env: HalfCheetah-v5, noise: Gaussian}
    note: 'Evaluations (every 25 iterations): seed 0 2708, 4998, 5507, 5780, 5301, 5529, 5805, 5937, 5786, 5940, 6182, 6266, 6021, 5492, 6182, 6268, 6318, 6281, 6074; seed 1 4319, 4833, 5308, 4166, 5578, 5462, 5710, 5245, 5853, 5815, 5975, 5975, 5995, 6041, 6119, 6208, 6141, 6113, 5989; seed 2 1422, 5736, 4388, 5134, 5343, 5685, 5823, 5961, 6003, 6007, 6017, 6145, 6181, 6194, 6207, 6259, 6246, 6293, 6296.'
  halfcheetah-gauss-bc:
    label: BC, HalfCheetah-v5, Gaussian noise
    command: python recipes/bc/bc.py env=gym:HalfCheetah-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=gaussian seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 2188.03, std: 474.099}
    per_seed: [2735.06, 1932.99, 1896.05]
    tolerance: 948.2
    commit: 2cc93cc
    duration_s: 393.2
    cells: {normalised: '0.483, 0.355, 0.349', env: HalfCheetah-v5, noise: Gaussian}
    note: 'Evaluations (every 500 updates): seed 0 -317, -58, 1212, 3002, 1535, 1921, 450, 1685, 3709, 1470, 2101, 330, 1600, 766, 4267, 1533, 1376, 619, 1182, 2778; seed 1 4216, 5613, 5269, 5065, 4783, 4808, 3918, 3699, 2062, 3107, 2670, 3096, 1439, 2527, 728, 2025, 1165, 2214, 2534, 3363; seed 2 1569, 366, 2506, 585, 1361, 3013, 2198, 2738, 3044, 3860, 1722, 3272, 281, 1517, 1644, 1409, 3782, 1789, 2063, 1717.'
  halfcheetah-snap-vild:
    label: VILD (PPO), HalfCheetah-v5, snapshot mixture
    command: python recipes/vild/vild_ppo.py demos.noise=snapshots env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 5630.55, std: 85.4752}
    per_seed: [5709.22, 5539.6, 5642.84]
    tolerance: 300.0
    commit: 2cc93cc
    duration_s: 846.7
    cells: {normalised: '0.959, 0.932, 0.949', env: HalfCheetah-v5, noise: snapshots}
    note: 'Evaluations (every 25 iterations): seed 0 4968, 4391, 3335, 3876, 3571, 5566, 5785, 5783, 5247, 4340, 5314, 5639, 5720, 5622, 5687, 5621, 5030, 5630, 5472; seed 1 5530, 4193, 5686, 5521, 5790, 5846, 5818, 5702, 4628, 4898, 5800, 5754, 5298, 5388, 5713, 5811, 5638, 4709, 4437; seed 2 3139, 3322, 827, 3058, 2632, 5226, 5726, 5218, 5651, 5969, 5775, 5833, 5704, 5637, 5749, 5007, 4941, 5447, 5489.'
  halfcheetah-snap-gail:
    label: GAIL (logistic), HalfCheetah-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py method=gail loss=logistic demos.noise=snapshots env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 5762.81, std: 81.7883}
    per_seed: [5833.17, 5782.19, 5673.08]
    tolerance: 300.0
    commit: 2cc93cc
    duration_s: 667.0
    cells: {normalised: '0.979, 0.971, 0.954', env: HalfCheetah-v5, noise: snapshots}
    note: 'Evaluations (every 25 iterations): seed 0 3146, 2612, 4572, 4165, 2402, 4644, 4697, 5275, 5376, 5614, 5638, 5785, 5660, 5641, 5697, 5755, 5273, 5731, 5841; seed 1 5100, 5681, 5604, 5714, 5731, 5751, 5408, 4801, 5544, 3776, 4488, 3565, 4821, 4937, 5278, 5052, 5006, 5314, 5537; seed 2 1042, 3265, 967, 1218, 1703, 878, 392, 373, 447, 461, 966, 2288, 3996, 4214, 5350, 4940, 5596, 5587, 5712.'
  halfcheetah-snap-rilco:
    label: RIL-Co (AP), HalfCheetah-v5, snapshot mixture
    command: python recipes/rilco/rilco_ppo.py demos.noise=snapshots env=gym:HalfCheetah-v5 normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 5605.51, std: 228.559}
    per_seed: [5767.55, 5704.9, 5344.09]
    tolerance: 457.1
    commit: 2cc93cc
    duration_s: 693.3
    cells: {normalised: '0.969, 0.959, 0.901', env: HalfCheetah-v5, noise: snapshots}
    note: 'Evaluations (every 25 iterations): seed 0 3832, 3599, 4103, 2771, 4403, 3848, 895, 2907, 2299, 3503, 5282, 4870, 5459, 5186, 5155, 5250, 5640, 5733, 5768; seed 1 5071, 5093, 5664, 5610, 5707, 5559, 4456, 4715, 4446, 2841, 5122, 5593, 5207, 5573, 5618, 5600, 5677, 5631, 5721; seed 2 5234, 3500, 3611, 1221, 4665, 5029, 1794, 4023, 46, 500, 972, 414, 310, 2597, 2803, 4445, 3744, 4930, 4612.'
  halfcheetah-snap-bc:
    label: BC, HalfCheetah-v5, snapshot mixture
    command: python recipes/bc/bc.py env=gym:HalfCheetah-v5 demos.noise_rate=0.4 demos.n_expert_samples=10000 demos.n_transitions=null normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 demos.noise=snapshots seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 5673.88, std: 126.321}
    per_seed: [5763.68, 5728.51, 5529.43]
    tolerance: 300.0
    commit: 2cc93cc
    duration_s: 307.4
    cells: {normalised: '0.968, 0.963, 0.931', env: HalfCheetah-v5, noise: snapshots}
    note: 'Evaluations (every 500 updates): seed 0 1670, 4787, 4240, 5616, 5226, 5198, 5308, 5553, 5683, 5768, 5805, 5688, 5718, 5646, 5729, 5759, 5786, 5856, 5695, 5753; seed 1 4514, 2526, 2705, 4727, 4856, 5184, 3712, 4513, 5001, 5250, 4944, 5586, 5683, 5156, 5184, 5106, 5633, 5141, 5200, 5776; seed 2 1997, 4898, 3939, 5364, 4885, 5735, 4903, 3756, 5327, 5166, 5652, 4636, 5164, 5253, 4932, 3977, 5039, 4783, 5424, 4543.'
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
      hopper-snap-rilco, hopper-snap-bc, halfcheetah-gauss-vild, halfcheetah-gauss-gail, halfcheetah-gauss-rilco,
      halfcheetah-gauss-bc, halfcheetah-snap-vild, halfcheetah-snap-gail, halfcheetah-snap-rilco, halfcheetah-snap-bc,
      ip-gauss-vild, ip-gauss-gail, ip-gauss-rilco]
