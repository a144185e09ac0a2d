study: rilco
title: RIL-Co under noise
defaults:
  tags: [rilco]
rows:
  grid.rilco_ap.hopper.0:
    label: RIL-Co (AP), Hopper, noise 0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9398, std: 0.174033}
    per_seed: [1.0259, 0.7395, 1.054]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0159, 0.9971, 0.8325]
      value: {mean: 0.9485, std: 0.100898}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1059.5
    tags: [slow]
  grid.rilco_ap.hopper.0.1:
    label: RIL-Co (AP), Hopper, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.1 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.03863, std: 0.0139}
    per_seed: [1.046, 1.0226, 1.0473]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.019, 0.9869, 0.8286]
      value: {mean: 0.944833, std: 0.101933}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.hopper.0.2:
    label: RIL-Co (AP), Hopper, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.2 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9817, std: 0.097297}
    per_seed: [1.021, 0.8709, 1.0532]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.014, 0.7897, 0.3254]
      value: {mean: 0.7097, std: 0.351201}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.hopper.0.3:
    label: RIL-Co (AP), Hopper, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.3 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.0662, std: 0.02295}
    per_seed: [1.041, 1.0859, 1.0717]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.835, 1.0315, 0.8698]
      value: {mean: 0.9121, std: 0.104857}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.hopper.0.4:
    label: RIL-Co (AP), Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.02867, std: 0.049943}
    per_seed: [1.058, 1.057, 0.971]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.hopper.0:
    label: GAIL (logistic), Hopper, noise 0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9897, std: 0.016411}
    per_seed: [0.9875, 1.0071, 0.9745]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7703, 0.9938, 0.9837]
      value: {mean: 0.915933, std: 0.126223}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 780.3
    tags: [slow]
  grid.gail_logistic.hopper.0.1:
    label: GAIL (logistic), Hopper, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.1 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.00517, std: 0.015767}
    per_seed: [0.988, 1.019, 1.0085]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.813, 0.854, 1.0163]
      value: {mean: 0.894433, std: 0.107512}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.hopper.0.2:
    label: GAIL (logistic), Hopper, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.2 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.951467, std: 0.0865}
    per_seed: [0.858, 0.9677, 1.0287]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.001, 0.79, 0.9278]
      value: {mean: 0.906267, std: 0.107135}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.hopper.0.3:
    label: GAIL (logistic), Hopper, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.3 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9909, std: 0.03311}
    per_seed: [1.029, 0.9691, 0.9746]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.99, 0.9933, 0.9524]
      value: {mean: 0.978567, std: 0.022721}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.hopper.0.4:
    label: GAIL (logistic), Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.997667, std: 0.024111}
    per_seed: [1.023, 0.995, 0.975]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_ap.hopper.0:
    label: GAIL (AP), Hopper, noise 0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9948, std: 0.009131}
    per_seed: [0.9911, 0.9881, 1.0052]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0015, 1.0009, 0.9988]
      value: {mean: 1.0004, std: 0.001418}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1162.1
    tags: [slow]
  grid.gail_ap.hopper.0.1:
    label: GAIL (AP), Hopper, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.1 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.989567, std: 0.039928}
    per_seed: [0.9963, 1.0257, 0.9467]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9862, 0.2726, 0.9706]
      value: {mean: 0.743133, std: 0.407568}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 967.9
    tags: [slow]
  grid.gail_ap.hopper.0.2:
    label: GAIL (AP), Hopper, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.2 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.409733, std: 0.469553}
    per_seed: [0.1914, 0.0891, 0.9487]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0054, 0.4108, 0.462]
      value: {mean: 0.626067, std: 0.329508}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 587.2
    tags: [slow]
  grid.gail_ap.hopper.0.3:
    label: GAIL (AP), Hopper, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.3 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.716133, std: 0.546164}
    per_seed: [1.0268, 1.0361, 0.0855]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9787, 0.975, 0.7261]
      value: {mean: 0.893267, std: 0.144782}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 780.1
    tags: [slow]
  grid.gail_ap.hopper.0.4:
    label: GAIL (AP), Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.976667, std: 0.026006}
    per_seed: [0.976, 0.951, 1.003]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.fairl.hopper.0:
    label: FAIRL, Hopper, noise 0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.889233, std: 0.03659}
    per_seed: [0.8568, 0.9289, 0.882]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8901, 0.9343, 0.898]
      value: {mean: 0.907467, std: 0.023572}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 846.1
    tags: [slow]
  grid.fairl.hopper.0.1:
    label: FAIRL, Hopper, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.1 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.7024, std: 0.090976}
    per_seed: [0.7789, 0.6018, 0.7265]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8415, 0.5681, 0.7382]
      value: {mean: 0.715933, std: 0.138053}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 862.9
    tags: [slow]
  grid.fairl.hopper.0.2:
    label: FAIRL, Hopper, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.2 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.708233, std: 0.059412}
    per_seed: [0.6454, 0.7635, 0.7158]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.62, 0.718, 0.7468]
      value: {mean: 0.694933, std: 0.066473}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 595.8
    tags: [slow]
  grid.fairl.hopper.0.3:
    label: FAIRL, Hopper, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.3 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.6299, std: 0.042577}
    per_seed: [0.6773, 0.6175, 0.5949]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6113, 0.6432, 0.6165]
      value: {mean: 0.623667, std: 0.017115}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 605.0
    tags: [slow]
  grid.fairl.hopper.0.4:
    label: FAIRL, Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.721333, std: 0.258723}
    per_seed: [0.566, 1.02, 0.578]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.hopper.0:
    label: BC, Hopper, noise 0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods bc --out {run_dir}
      --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000 eval_every=2500
      -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.805267, std: 0.299275}
    per_seed: [1.0034, 0.9514, 0.461]
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 148.7
    tags: [slow]
  grid.bc.hopper.0.1:
    label: BC, Hopper, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.1 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.989867, std: 0.00831}
    per_seed: [0.994, 0.9803, 0.9953]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.hopper.0.2:
    label: BC, Hopper, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.2 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.665167, std: 0.56535}
    per_seed: [0.985, 0.0124, 0.9981]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.hopper.0.3:
    label: BC, Hopper, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.3 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.4998, std: 0.329964}
    per_seed: [0.307, 0.8808, 0.3116]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.hopper.0.4:
    label: BC, Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.761, std: 0.263528}
    per_seed: [0.988, 0.823, 0.472]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.halfcheetah.0:
    label: RIL-Co (AP), HalfCheetah, noise 0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.0435, std: 0.004979}
    per_seed: [1.038, 1.0448, 1.0477]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9243, 1.0406, 1.0395]
      value: {mean: 1.00147, std: 0.066831}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.halfcheetah.0.1:
    label: RIL-Co (AP), HalfCheetah, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.1 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.995867, std: 0.053423}
    per_seed: [1.03, 0.9343, 1.0233]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.024, 0.9666, 1.0126]
      value: {mean: 1.00107, std: 0.030388}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.halfcheetah.0.2:
    label: RIL-Co (AP), HalfCheetah, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.2 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.986467, std: 0.039411}
    per_seed: [0.966, 0.9615, 1.0319]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.992, 0.9442, 1.0091]
      value: {mean: 0.981767, std: 0.033638}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.halfcheetah.0.3:
    label: RIL-Co (AP), HalfCheetah, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.3 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.930167, std: 0.086048}
    per_seed: [1.002, 0.8348, 0.9537]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.967, 0.7041, 0.9226]
      value: {mean: 0.864567, std: 0.14073}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.halfcheetah.0.4:
    label: RIL-Co (AP), HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.948333, std: 0.024007}
    per_seed: [0.922, 0.954, 0.969]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.halfcheetah.0:
    label: GAIL (logistic), HalfCheetah, noise 0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.00727, std: 0.005832}
    per_seed: [1.004, 1.0038, 1.014]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9973, 1.0057, 1.0061]
      value: {mean: 1.00303, std: 0.004969}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.halfcheetah.0.1:
    label: GAIL (logistic), HalfCheetah, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.1 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.999167, std: 0.005795}
    per_seed: [1.003, 1.002, 0.9925]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.002, 0.8727, 1.0044]
      value: {mean: 0.9597, std: 0.075354}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.halfcheetah.0.2:
    label: GAIL (logistic), HalfCheetah, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.2 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.997133, std: 0.012428}
    per_seed: [0.987, 0.9934, 1.011]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.986, 0.9962, 0.9962]
      value: {mean: 0.9928, std: 0.005889}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_logistic.halfcheetah.0.3:
    label: GAIL (logistic), HalfCheetah, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.3 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9351, std: 0.036663}
    per_seed: [0.9515, 0.9607, 0.8931]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9711, 0.9469, 0.9224]
      value: {mean: 0.9468, std: 0.02435}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 765.1
    tags: [slow]
  grid.gail_logistic.halfcheetah.0.4:
    label: GAIL (logistic), HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.892, std: 0.021284}
    per_seed: [0.915, 0.888, 0.873]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.gail_ap.halfcheetah.0:
    label: GAIL (AP), HalfCheetah, noise 0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.01303, std: 0.003037}
    per_seed: [1.0164, 1.0122, 1.0105]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0091, 1.0127, 1.0163]
      value: {mean: 1.0127, std: 0.0036}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1349.1
    tags: [slow]
  grid.gail_ap.halfcheetah.0.1:
    label: GAIL (AP), HalfCheetah, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.1 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.994367, std: 0.024442}
    per_seed: [1.0069, 0.9662, 1.01]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0131, 0.9913, 1.008]
      value: {mean: 1.00413, std: 0.011403}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1176.2
    tags: [slow]
  grid.gail_ap.halfcheetah.0.2:
    label: GAIL (AP), HalfCheetah, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.2 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.962933, std: 0.030476}
    per_seed: [0.9965, 0.9553, 0.937]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8842, 0.901, 0.9904]
      value: {mean: 0.9252, std: 0.057086}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 763.3
    tags: [slow]
  grid.gail_ap.halfcheetah.0.3:
    label: GAIL (AP), HalfCheetah, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.3 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.481867, std: 0.445079}
    per_seed: [0.2913, 0.9905, 0.1638]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.2011, 0.9637, 0.2829]
      value: {mean: 0.482567, std: 0.418676}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 788.8
    tags: [slow]
  grid.gail_ap.halfcheetah.0.4:
    label: GAIL (AP), HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.757, std: 0.14206}
    per_seed: [0.633, 0.726, 0.912]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.fairl.halfcheetah.0:
    label: FAIRL, HalfCheetah, noise 0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.7676, std: 0.052409}
    per_seed: [0.8225, 0.7181, 0.7622]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7291, 0.6434, 0.7434]
      value: {mean: 0.7053, std: 0.054082}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1004.7
    tags: [slow]
  grid.fairl.halfcheetah.0.1:
    label: FAIRL, HalfCheetah, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.1 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.769333, std: 0.064347}
    per_seed: [0.6978, 0.8225, 0.7877]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6634, 0.8002, 0.7577]
      value: {mean: 0.740433, std: 0.070015}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 1154.5
    tags: [slow]
  grid.fairl.halfcheetah.0.2:
    label: FAIRL, HalfCheetah, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.2 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.252067, std: 0.385385}
    per_seed: [0.6953, -0.0039, 0.0648]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6794, 0.0165, 0.0729]
      value: {mean: 0.256267, std: 0.367528}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 763.1
    tags: [slow]
  grid.fairl.halfcheetah.0.3:
    label: FAIRL, HalfCheetah, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.3 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.578833, std: 0.244277}
    per_seed: [0.6352, 0.3113, 0.79]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.615, 0.109, 0.7668]
      value: {mean: 0.496933, std: 0.344427}
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 790.0
    tags: [slow]
  grid.fairl.halfcheetah.0.4:
    label: FAIRL, HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.392667, std: 0.288576}
    per_seed: [0.175, 0.283, 0.72]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.halfcheetah.0:
    label: BC, HalfCheetah, noise 0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.962133, std: 0.057282}
    per_seed: [0.9942, 0.896, 0.9962]
    tolerance: 0.1
    commit: 1a8ab53
    duration_s: 137.0
    tags: [slow]
  grid.bc.halfcheetah.0.1:
    label: BC, HalfCheetah, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.1 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.956233, std: 0.053463}
    per_seed: [0.984, 0.9901, 0.8946]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.halfcheetah.0.2:
    label: BC, HalfCheetah, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.2 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.989767, std: 0.004834}
    per_seed: [0.994, 0.9845, 0.9908]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.halfcheetah.0.3:
    label: BC, HalfCheetah, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.3 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.975667, std: 0.002031}
    per_seed: [0.978, 0.9743, 0.9747]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.bc.halfcheetah.0.4:
    label: BC, HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.919667, std: 0.058757}
    per_seed: [0.975, 0.858, 0.926]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  grid.rilco_ap.walker2d.0:
    label: RIL-Co (AP), Walker2d, noise 0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.903467, std: 0.159859}
    per_seed: [0.7202, 1.0142, 0.976]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8945, 0.9117, 0.9258]
      value: {mean: 0.910667, std: 0.015676}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1949.8
    tags: [slow]
  grid.rilco_ap.walker2d.0.1:
    label: RIL-Co (AP), Walker2d, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.1 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9075, std: 0.088296}
    per_seed: [0.8061, 0.9674, 0.949]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8802, 1.0091, 0.7891]
      value: {mean: 0.8928, std: 0.11054}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1065.5
    tags: [slow]
  grid.rilco_ap.walker2d.0.2:
    label: RIL-Co (AP), Walker2d, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.2 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.991167, std: 0.078987}
    per_seed: [0.915, 0.9858, 1.0727]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9122, 0.9738, 0.927]
      value: {mean: 0.937667, std: 0.032155}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1159.3
    tags: [slow]
  grid.rilco_ap.walker2d.0.3:
    label: RIL-Co (AP), Walker2d, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.3 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.847767, std: 0.173436}
    per_seed: [0.6503, 0.9176, 0.9754]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7198, 0.7803, 0.8817]
      value: {mean: 0.793933, std: 0.081806}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1124.4
    tags: [slow]
  grid.rilco_ap.walker2d.0.4:
    label: RIL-Co (AP), Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.717833, std: 0.228871}
    per_seed: [0.8841, 0.4568, 0.8126]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7048, 0.4819, 0.8699]
      value: {mean: 0.685533, std: 0.194716}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1080.8
    tags: [slow]
  grid.gail_logistic.walker2d.0:
    label: GAIL (logistic), Walker2d, noise 0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.8455, std: 0.066038}
    per_seed: [0.9189, 0.8267, 0.7909]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6136, 0.8099, 0.7405]
      value: {mean: 0.721333, std: 0.099544}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1253.7
    tags: [slow]
  grid.gail_logistic.walker2d.0.1:
    label: GAIL (logistic), Walker2d, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.1 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9013, std: 0.035963}
    per_seed: [0.8769, 0.9426, 0.8844]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8238, 0.5631, 0.6842]
      value: {mean: 0.690367, std: 0.130459}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1007.6
    tags: [slow]
  grid.gail_logistic.walker2d.0.2:
    label: GAIL (logistic), Walker2d, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.2 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.580033, std: 0.334512}
    per_seed: [0.8758, 0.217, 0.6473]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8535, 0.8973, 0.6962]
      value: {mean: 0.815667, std: 0.105754}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1072.6
    tags: [slow]
  grid.gail_logistic.walker2d.0.3:
    label: GAIL (logistic), Walker2d, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.3 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.645733, std: 0.260485}
    per_seed: [0.7728, 0.8183, 0.3461]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7573, 0.581, 0.7763]
      value: {mean: 0.704867, std: 0.107692}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1038.7
    tags: [slow]
  grid.gail_logistic.walker2d.0.4:
    label: GAIL (logistic), Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.778967, std: 0.087483}
    per_seed: [0.6944, 0.7734, 0.8691]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6927, 0.7571, 0.8539]
      value: {mean: 0.7679, std: 0.081141}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1001.2
    tags: [slow]
  grid.gail_ap.walker2d.0:
    label: GAIL (AP), Walker2d, noise 0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.6644, std: 0.064276}
    per_seed: [0.6822, 0.5931, 0.7179]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.5452, 0.4767, 0.5743]
      value: {mean: 0.532067, std: 0.050108}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1312.2
    tags: [slow]
  grid.gail_ap.walker2d.0.1:
    label: GAIL (AP), Walker2d, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.1 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.793767, std: 0.097297}
    per_seed: [0.7497, 0.9053, 0.7263]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8131, 0.7587, 0.5894]
      value: {mean: 0.7204, std: 0.116664}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1520.5
    tags: [slow]
  grid.gail_ap.walker2d.0.2:
    label: GAIL (AP), Walker2d, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.2 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.823633, std: 0.04473}
    per_seed: [0.8746, 0.8054, 0.7909]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8448, 0.8766, 0.7399]
      value: {mean: 0.820433, std: 0.071533}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1052.0
    tags: [slow]
  grid.gail_ap.walker2d.0.3:
    label: GAIL (AP), Walker2d, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.3 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.611667, std: 0.194596}
    per_seed: [0.5387, 0.8322, 0.4641]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.5675, 0.7804, 0.5338]
      value: {mean: 0.627233, std: 0.133712}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1176.5
    tags: [slow]
  grid.gail_ap.walker2d.0.4:
    label: GAIL (AP), Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.562933, std: 0.333786}
    per_seed: [0.9134, 0.5266, 0.2488]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8813, 0.4458, 0.7915]
      value: {mean: 0.7062, std: 0.229939}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1576.7
    tags: [slow]
  grid.fairl.walker2d.0:
    label: FAIRL, Walker2d, noise 0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.6967, std: 0.026782}
    per_seed: [0.6952, 0.6707, 0.7242]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6736, 0.587, 0.6691]
      value: {mean: 0.643233, std: 0.048751}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1330.0
    tags: [slow]
  grid.fairl.walker2d.0.1:
    label: FAIRL, Walker2d, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.1 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.684833, std: 0.111445}
    per_seed: [0.8123, 0.6058, 0.6364]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7291, 0.5391, 0.6293]
      value: {mean: 0.6325, std: 0.09504}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1544.7
    tags: [slow]
  grid.fairl.walker2d.0.2:
    label: FAIRL, Walker2d, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.2 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.4458, std: 0.260897}
    per_seed: [0.16, 0.5062, 0.6712]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.3579, 0.4458, 0.6684]
      value: {mean: 0.4907, std: 0.160046}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1055.3
    tags: [slow]
  grid.fairl.walker2d.0.3:
    label: FAIRL, Walker2d, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.3 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.590867, std: 0.066669}
    per_seed: [0.5213, 0.6542, 0.5971]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.516, 0.6495, 0.5681]
      value: {mean: 0.577867, std: 0.067284}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1172.1
    tags: [slow]
  grid.fairl.walker2d.0.4:
    label: FAIRL, Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.546867, std: 0.006134}
    per_seed: [0.5535, 0.5457, 0.5414]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.4376, 0.5011, 0.5625]
      value: {mean: 0.5004, std: 0.062453}
    tolerance: 0.1
    commit: 380749f
    duration_s: 1209.1
    tags: [slow]
  grid.bc.walker2d.0:
    label: BC, Walker2d, noise 0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.950033, std: 0.045407}
    per_seed: [0.9051, 0.9959, 0.9491]
    tolerance: 0.1
    commit: 380749f
    duration_s: 187.6
    tags: [slow]
  grid.bc.walker2d.0.1:
    label: BC, Walker2d, noise 0.1
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.1 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0.1/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.918367, std: 0.074344}
    per_seed: [0.8392, 0.9292, 0.9867]
    tolerance: 0.1
    commit: 380749f
    duration_s: 105.3
    tags: [slow]
  grid.bc.walker2d.0.2:
    label: BC, Walker2d, noise 0.2
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.2 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0.2/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.8766, std: 0.092992}
    per_seed: [0.7981, 0.8524, 0.9793]
    tolerance: 0.1
    commit: 380749f
    duration_s: 108.7
    tags: [slow]
  grid.bc.walker2d.0.3:
    label: BC, Walker2d, noise 0.3
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.3 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0.3/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.7092, std: 0.254786}
    per_seed: [0.4162, 0.8787, 0.8327]
    tolerance: 0.1
    commit: 380749f
    duration_s: 107.0
    tags: [slow]
  grid.bc.walker2d.0.4:
    label: BC, Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.591833, std: 0.305024}
    per_seed: [0.2507, 0.8383, 0.6865]
    tolerance: 0.1
    commit: 380749f
    duration_s: 112.7
    tags: [slow]
  cap.rilco_ap.hopper:
    label: RIL-Co (AP), Hopper, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.03878, std: 0.045915}
    per_seed: [1.098, 1.0258, 0.9717, 1.0447, 1.0537]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0654, 1.0659, 1.0037, 1.0483, 0.9882]
      value: {mean: 1.0343, std: 0.036136}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1125.3
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0, 1, 2]
      per_seed: [0.34643, 1.01218, 1.01236]
    tags: [slow]
  cap.rilco_logistic.hopper:
    label: RIL-Co (logistic), the ablation, Hopper, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/rilco_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.00258, std: 0.04088}
    per_seed: [1.0449, 1.0096, 0.938, 0.9935, 1.0269]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0375, 0.998, 0.993, 0.667, 0.8278]
      value: {mean: 0.90466, std: 0.155365}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1126.8
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.gail_logistic.hopper:
    label: GAIL (logistic), Hopper, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.96372, std: 0.105924}
    per_seed: [1.032, 0.777, 1.0017, 1.0223, 0.9856]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9502, 0.8794, 0.8221, 0.8522, 0.8424]
      value: {mean: 0.86926, std: 0.049726}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1113.6
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [0.909338]
    tags: [slow]
  cap.gail_ap.hopper:
    label: GAIL (AP), Hopper, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.79394, std: 0.293106}
    per_seed: [0.9632, 0.3118, 0.9727, 0.7168, 1.0052]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9685, 0.5876, 0.9972, 0.8715, 0.6961]
      value: {mean: 0.82418, std: 0.177044}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1103.4
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.fairl.hopper:
    label: FAIRL, Hopper, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.6059, std: 0.069659}
    per_seed: [0.6795, 0.541, 0.5972]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.696, 0.5138, 0.6127]
      value: {mean: 0.6075, std: 0.091211}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 636.2
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.bc.hopper:
    label: BC (no cap), Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.70818, std: 0.323575}
    per_seed: [0.988, 0.823, 0.472, 0.2691, 0.9888]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  cap.rilco_ap_nocap.hopper:
    label: RIL-Co (AP) without the cap, Hopper, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.90684, std: 0.286672}
    per_seed: [1.058, 1.057, 0.971, 1.05, 0.3982]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  cap0.rilco_ap.hopper:
    label: RIL-Co (AP), Hopper, noise 0, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.997067, std: 0.058545}
    per_seed: [1.0164, 1.0435, 0.9313]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9463, 1.0075, 0.606]
      value: {mean: 0.853267, std: 0.216315}
    tolerance: 0.1
    commit: 62653dc
    duration_s: 1160.3
    tags: [slow]
  cap.rilco_ap.halfcheetah:
    label: RIL-Co (AP), HalfCheetah, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.99696, std: 0.032746}
    per_seed: [0.9951, 1.0082, 0.9415, 1.0233, 1.0167]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9474, 0.988, 0.89, 1.0128, 1.0058]
      value: {mean: 0.9688, std: 0.050845}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1950.6
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [0.978673]
    tags: [slow]
  cap.rilco_logistic.halfcheetah:
    label: RIL-Co (logistic), the ablation, HalfCheetah, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.94926, std: 0.047798}
    per_seed: [0.9872, 0.9874, 0.9143, 0.883, 0.9744]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9638, 0.8912, 0.9053, 0.8822, 0.9426]
      value: {mean: 0.91702, std: 0.034854}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1958.5
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.gail_logistic.halfcheetah:
    label: GAIL (logistic), HalfCheetah, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.9293, std: 0.050627}
    per_seed: [0.9087, 0.9826, 0.8703, 0.9822, 0.9027]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9929, 0.9698, 0.9021, 0.983, 0.9103]
      value: {mean: 0.95162, std: 0.042364}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1609.1
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [1.00021]
    tags: [slow]
  cap.gail_ap.halfcheetah:
    label: GAIL (AP), HalfCheetah, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.8143, std: 0.186664}
    per_seed: [0.9101, 0.6098, 0.6133, 0.9722, 0.9661]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.8961, 0.8157, 0.7426, 0.9262, 0.9466]
      value: {mean: 0.86544, std: 0.084827}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1613.1
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.fairl.halfcheetah:
    label: FAIRL, HalfCheetah, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods fairl
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.393733, std: 0.357614}
    per_seed: [-0.017, 0.5622, 0.636]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [-0.008, 0.5285, 0.6107]
      value: {mean: 0.377067, std: 0.336001}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 857.6
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.bc.halfcheetah:
    label: BC (no cap), HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.90222, std: 0.048333}
    per_seed: [0.975, 0.858, 0.926, 0.8849, 0.8672]
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  cap.rilco_ap_nocap.halfcheetah:
    label: RIL-Co (AP) without the cap, HalfCheetah, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.91302, std: 0.05147}
    per_seed: [0.922, 0.954, 0.969, 0.8668, 0.8533]
    robust: {k: 5, curve: eval/normalized_return}
    tolerance: 0.1
    commit: 1a8ab53
    note: Some seeds' values were transcribed from earlier tables; their run folders were not kept.
    tags: [slow]
  cap0.rilco_ap.halfcheetah:
    label: RIL-Co (AP), HalfCheetah, noise 0, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.03683, std: 0.006735}
    per_seed: [1.0333, 1.0326, 1.0446]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0298, 1.0107, 1.0231]
      value: {mean: 1.0212, std: 0.009691}
    tolerance: 0.1
    commit: 62653dc
    duration_s: 1354.2
    tags: [slow]
  cap.rilco_ap.walker2d:
    label: RIL-Co (AP), Walker2d, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.94758, std: 0.051159}
    per_seed: [0.8773, 1.0134, 0.9245, 0.9733, 0.9494]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.784, 0.9442, 0.8669, 0.8061, 0.7989]
      value: {mean: 0.84002, std: 0.066249}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 2037.6
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [0.857489]
    tags: [slow]
  cap.rilco_logistic.walker2d:
    label: RIL-Co (logistic), the ablation, Walker2d, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Walker2d-v5/rilco_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.76786, std: 0.224408}
    per_seed: [0.82, 0.9545, 0.8068, 0.3802, 0.8778]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7186, 0.8401, 0.7755, 0.6181, 0.7424]
      value: {mean: 0.73894, std: 0.081544}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 2023.8
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.gail_logistic.walker2d:
    label: GAIL (logistic), Walker2d, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2, 3]
    metric:
      file: runs/gym_Walker2d-v5/gail_logistic/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.794975, std: 0.113344}
    per_seed: [0.8403, 0.9009, 0.8025, 0.6362]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.6551, 0.609, 0.6457, 0.6478]
      value: {mean: 0.6394, std: 0.020663}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 2294.0
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    spot_checks:
    - commit: bb2d78a
      seeds: [0]
      per_seed: [0.625892]
    tags: [slow]
  cap.gail_ap.walker2d:
    label: GAIL (AP), Walker2d, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods gail_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/gail_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.737933, std: 0.164098}
    per_seed: [0.6951, 0.9192, 0.5995]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.5625, 0.8655, 0.4431]
      value: {mean: 0.6237, std: 0.217749}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1614.6
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.fairl.walker2d:
    label: FAIRL, Walker2d, noise 0.4, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods fairl --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/fairl/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.5139, std: 0.154392}
    per_seed: [0.3378, 0.626, 0.5779]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.5233, 0.5669, 0.5831]
      value: {mean: 0.557767, std: 0.030929}
    tolerance: 0.1
    commit: b0af266..62653dc
    duration_s: 1180.7
    note: Measured one cell at a time between commits b0af266 and 62653dc.
    tags: [slow]
  cap.bc.walker2d:
    label: BC (no cap), Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods bc --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2, 3, 4]
    metric:
      file: runs/gym_Walker2d-v5/bc/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.60376, std: 0.233279}
    per_seed: [0.2507, 0.8383, 0.6865, 0.4981, 0.7452]
    tolerance: 0.1
    commit: 380749f
    duration_s: 192.0
    tags: [slow]
  cap.rilco_ap_nocap.walker2d:
    label: RIL-Co (AP) without the cap, Walker2d, noise 0.4
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0.4 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25
    seeds: [0, 1, 2, 3, 4, 5, 6, 7]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0.4/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.7172, std: 0.262399}
    per_seed: [0.8841, 0.4568, 0.8126, 0.6729, 0.9997, 0.6721, 0.9901, 0.2493]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.7048, 0.4819, 0.8699, 0.5952, 1.0011, 0.4681, 0.8807, 0.7608]
      value: {mean: 0.720313, std: 0.194542}
    tolerance: 0.1
    commit: 380749f
    duration_s: 2783.3
    tags: [slow]
  cap0.rilco_ap.walker2d:
    label: RIL-Co (AP), Walker2d, noise 0, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Walker2d-v5 --noise-rates 0 --seeds {seed} --methods rilco_ap
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=0 eval_every=25 policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Walker2d-v5/rilco_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.970333, std: 0.099457}
    per_seed: [1.0349, 1.0203, 0.8558]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [0.9595, 0.939, 0.7703]
      value: {mean: 0.8896, std: 0.103824}
    tolerance: 0.1
    commit: 62653dc
    duration_s: 1123.8
    tags: [slow]
  cap0.gail_logistic.halfcheetah:
    label: GAIL (logistic), HalfCheetah, noise 0, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:HalfCheetah-v5 --noise-rates 0 --seeds {seed} --methods gail_logistic
      --out {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=1001472 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_HalfCheetah-v5/gail_logistic/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 1.0126, std: 0.005285}
    per_seed: [1.0133, 1.007, 1.0175]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0166, 1.018, 1.0012]
      value: {mean: 1.01193, std: 0.009322}
    tolerance: 0.1
    commit: 62653dc
    duration_s: 1155.0
    tags: [slow]
  cap0.gail_ap.hopper:
    label: GAIL (AP), Hopper, noise 0, policy.max_scale=1.0
    command: python experiments/rilco/compare.py --envs gym:Hopper-v5 --noise-rates 0 --seeds {seed} --methods gail_ap --out
      {run_dir} --bc-overrides normalize=true policy.hidden_sizes=[256,256] policy.activation=relu batch_size=256 updates=10000
      eval_every=2500 -- normalize=true total_frames=622592 ppo.entropy_coeff=0.0 bc_warm_start.updates=5000 eval_every=25
      policy.max_scale=1.0
    seeds: [0, 1, 2]
    metric:
      file: runs/gym_Hopper-v5/gail_ap/noise0/seed{seed}/metrics.json
      key: normalized_return
    value: {mean: 0.997167, std: 0.029094}
    per_seed: [0.9776, 0.9833, 1.0306]
    robust:
      k: 5
      curve: eval/normalized_return
      per_seed: [1.0021, 0.8284, 0.99]
      value: {mean: 0.940167, std: 0.096982}
    tolerance: 0.1
    commit: 62653dc
    duration_s: 982.7
    tags: [slow]
tables:
  grid:
    columns:
    - {header: env, template: '{line.env}', empty: ''}
    - {header: method, template: '{line.method}'}
    - header: '0'
      field: mean
      format: .3f
      of: '.0'
      align: right
    - header: '0.1'
      field: mean
      format: .3f
      of: .0.1
      align: right
    - header: '0.2'
      field: mean
      format: .3f
      of: .0.2
      align: right
    - header: '0.3'
      field: mean
      format: .3f
      of: .0.3
      align: right
    - header: '0.4'
      field: mean
      format: .3f
      of: .0.4
      align: right
    - header: mean of the last 5 evaluations at 0.4
      field: robust.mean
      format: .3f
      of: .0.4
      empty: —
      align: right
    - {header: measured at, field: commit, of: '.0'}
    rows:
    - row: grid.rilco_ap.hopper
      cells: {env: Hopper, method: RIL-Co (AP)}
    - row: grid.gail_logistic.hopper
      cells: {env: '', method: GAIL (logistic)}
    - row: grid.gail_ap.hopper
      cells: {env: '', method: GAIL (AP)}
    - row: grid.fairl.hopper
      cells: {env: '', method: FAIRL}
    - row: grid.bc.hopper
      cells: {env: '', method: BC}
    - row: grid.rilco_ap.halfcheetah
      cells: {env: HalfCheetah, method: RIL-Co (AP)}
    - row: grid.gail_logistic.halfcheetah
      cells: {env: '', method: GAIL (logistic)}
    - row: grid.gail_ap.halfcheetah
      cells: {env: '', method: GAIL (AP)}
    - row: grid.fairl.halfcheetah
      cells: {env: '', method: FAIRL}
    - row: grid.bc.halfcheetah
      cells: {env: '', method: BC}
    - row: grid.rilco_ap.walker2d
      cells: {env: Walker2d, method: RIL-Co (AP)}
    - row: grid.gail_logistic.walker2d
      cells: {env: '', method: GAIL (logistic)}
    - row: grid.gail_ap.walker2d
      cells: {env: '', method: GAIL (AP)}
    - row: grid.fairl.walker2d
      cells: {env: '', method: FAIRL}
    - row: grid.bc.walker2d
      cells: {env: '', method: BC}
  cap:
    columns:
    - {header: 'noise 0.4, `policy.max_scale=1.0`', template: '{line.method}'}
    - header: HalfCheetah
      template: '{mean:.3f} ± {std:.3f} [{robust.mean:.3f}]; {n_seeds}'
      otherwise: '{mean:.3f} ± {std:.3f}; {n_seeds}'
      of: .halfcheetah
    - header: Hopper
      template: '{mean:.3f} ± {std:.3f} [{robust.mean:.3f}]; {n_seeds}'
      otherwise: '{mean:.3f} ± {std:.3f}; {n_seeds}'
      of: .hopper
    - header: Walker2d
      template: '{mean:.3f} ± {std:.3f} [{robust.mean:.3f}]; {n_seeds}'
      otherwise: '{mean:.3f} ± {std:.3f}; {n_seeds}'
      of: .walker2d
    rows:
    - row: cap.rilco_ap
      cells: {method: RIL-Co (AP)}
    - row: cap.rilco_logistic
      cells: {method: 'RIL-Co (logistic), the ablation'}
    - row: cap.gail_logistic
      cells: {method: GAIL (logistic)}
    - row: cap.gail_ap
      cells: {method: GAIL (AP)}
    - row: cap.fairl
      cells: {method: FAIRL}
    - row: cap.bc
      cells: {method: BC (no cap)}
    - row: cap.rilco_ap_nocap
      cells: {method: RIL-Co (AP) without the cap}
  cap-noise0:
    columns:
    - {header: env, template: '{line.env}'}
    - {header: 'RIL-Co (AP) with the cap, noise 0', template: '{line.rilco}', align: right}
    - {header: the best baseline, template: '{line.baseline}'}
    - {header: its score, template: '{line.score}', align: right}
    rows:
    - cells:
        env: HalfCheetah
        rilco: '{rilco:cap0.rilco_ap.halfcheetah.mean:.3f} ± {rilco:cap0.rilco_ap.halfcheetah.std:.3f}'
        baseline: GAIL (logistic), with the cap
        score: '{rilco:cap0.gail_logistic.halfcheetah.mean:.3f} ± {rilco:cap0.gail_logistic.halfcheetah.std:.3f}'
    - cells:
        env: Hopper
        rilco: '{rilco:cap0.rilco_ap.hopper.mean:.3f} ± {rilco:cap0.rilco_ap.hopper.std:.3f}'
        baseline: GAIL (AP), with the cap
        score: '{rilco:cap0.gail_ap.hopper.mean:.3f} ± {rilco:cap0.gail_ap.hopper.std:.3f}'
    - cells:
        env: Walker2d
        rilco: '{rilco:cap0.rilco_ap.walker2d.mean:.3f} ± {rilco:cap0.rilco_ap.walker2d.std:.3f}'
        baseline: BC
        score: '{rilco:grid.bc.walker2d.0.mean:.3f} ± {rilco:grid.bc.walker2d.0.std:.3f}'
  spot:
    columns:
    - {header: row, field: label}
    - {header: recorded seeds, field: seeds}
    - {header: 'recorded, per seed', field: per_seed, format: .3f}
    - {header: measured at, field: commit}
    - {header: re-run on later code, template: 'seed {spot.seeds}: {spot.per_seed:.3f}'}
    - {header: re-run at, field: spot.commit}
    rows:
    - cap.rilco_ap.hopper
    - cap.gail_logistic.hopper
    - cap.rilco_ap.halfcheetah
    - cap.gail_logistic.halfcheetah
    - cap.rilco_ap.walker2d
    - cap.gail_logistic.walker2d
