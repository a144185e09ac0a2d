study: infogail
title: InfoGAIL's modes
defaults:
  tags: [infogail]
rows:
  doors-modes:
    label: modes recovered
    command: python recipes/infogail/infogail_ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: modes_recovered}
    value: {mean: 3.0, std: 0.0}
    per_seed: [3.0, 3.0, 3.0, 3.0, 3.0]
    tolerance: 0.5
    commit: a97071c
    duration_s: 1144.6
    cells: {summary: all 3 Doors modes in 5 of 5 seeds}
    tags: [slow]
  doors-accuracy:
    label: mode accuracy
    command: python recipes/infogail/infogail_ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: mode_accuracy}
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0, 1.0, 1.0, 1.0, 1.0]
    tolerance: 0.05
    commit: a97071c
    duration_s: 1144.6
    tags: [slow]
  doors-return:
    label: return (random codes)
    command: python recipes/infogail/infogail_ppo.py seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 12.2751, std: 0.491746}
    per_seed: [12.0801, 11.5617, 12.8668, 12.3335, 12.5335]
    robust:
      k: 5
      curve: eval/averaged_return_mean
      value: {mean: 11.7545, std: 0.504266}
      per_seed: [12.4185, 11.1638, 11.4562, 12.1048, 11.6293]
    tolerance: 1.0
    commit: a97071c
    duration_s: 1144.6
    cells:
      per_code: 13.0 / 9.0 / 12.1; 13.1 / 11.9 / 11.7; 12.7 / 12.2 / 8.6; 10.7 / 10.2 / 12.9; 13.3 / 11.0 / 10.1
      blog: 10.27 ± 4.30 (2 of 3 modes)
      method: InfoGAIL-PPO (1.6M steps, averaged policy)
    note: The final evaluation is the averaged policy's (policy_average_decay=0.98); robust.* is the mean of its last 5 evaluations.
    tags: [slow]
  mm-bc:
    label: BC, egocentric + position encoding
    command: python recipes/bc/bc.py env=doors-multimodal demos.n_transitions=null policy.encoding=egocentric_position seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 16.1202, std: 0.152024}
    per_seed: [16.2668, 15.9335, 16.0002, 16.1335, 16.2668]
    tolerance: 0.1
    commit: 8f88a85
    duration_s: 192.1
    cells: {modes: '0, 0, 0, 0, 0', blog: —, method: 'BC, egocentric + position encoding'}
    tags: [cheap]
  mm-bc.modes:
    label: 'BC on multi-modal Doors: modes recovered'
    command: python recipes/bc/bc.py env=doors-multimodal demos.n_transitions=null policy.encoding=egocentric_position seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0, 0.0, 0.0, 0.0, 0.0]
    tolerance: 0.5
    commit: 8f88a85
    duration_s: 192.1
    tags: [cheap]
  mm-gail:
    label: GAIL-PPO on multi-modal Doors
    command: python recipes/gail/gail_ppo.py env=doors-multimodal demos.n_transitions=null policy.encoding=egocentric_position
      critic.encoding=egocentric_position discriminator.encoding=egocentric_position bc_warm_start.updates=2000 total_frames=1600000
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 14.038, std: 0.197046}
    per_seed: [14.2513, 13.8627, 14.0002]
    robust:
      k: 5
      value: {mean: 12.5641, std: 0.71806}
      per_seed: [12.735, 11.7761, 13.1814]
    tolerance: 1.0
    commit: d89406e
    duration_s: 194.1
    cells: {method: GAIL-PPO}
    tags: [slow]
  mm-gail.modes:
    label: 'GAIL-PPO on multi-modal Doors: modes recovered'
    command: python recipes/gail/gail_ppo.py env=doors-multimodal demos.n_transitions=null policy.encoding=egocentric_position
      critic.encoding=egocentric_position discriminator.encoding=egocentric_position bc_warm_start.updates=2000 total_frames=1600000
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0, 0.0, 0.0]
    tolerance: 0.5
    commit: d89406e
    duration_s: 194.1
    tags: [slow]
  lane-styles:
    label: styles recovered
    command: python recipes/infogail/infogail_ppo.py env=lane-multimodal latent.dim=2 policy.encoding=grid critic.encoding=grid
      discriminator.encoding=grid posterior.encoding=grid posterior.input=state num_envs=16 frames_per_batch=2400 eval_every=10
      bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true total_frames=720000 policy_average_decay=null
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: modes_recovered}
    value: {mean: 1.0, std: 1.0}
    per_seed: [1.0, 2.0, 2.0, 0.0, 0.0]
    tolerance: 0.5
    commit: 907d8af
    duration_s: 2342.3
    cells: {summary: both styles in 4 of 5 seeds}
    tags: [slow]
  lane-score:
    label: score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=lane-multimodal latent.dim=2 policy.encoding=grid critic.encoding=grid
      discriminator.encoding=grid posterior.encoding=grid posterior.input=state num_envs=16 frames_per_batch=2400 eval_every=10
      bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true total_frames=720000 policy_average_decay=null
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 224.182, std: 1.81953}
    per_seed: [225.0, 220.927, 225.0, 225.0, 224.982]
    robust:
      k: 5
      value: {mean: 223.233, std: 2.93086}
      per_seed: [225.0, 218.102, 224.661, 224.907, 223.495]
    tolerance: 5.0
    commit: 907d8af
    duration_s: 2342.3
    tags: [slow]
  lane-bc:
    label: BC on the lane demonstrations
    command: python recipes/bc/bc.py env=lane-multimodal demos.n_transitions=null policy.encoding=grid updates=5000 seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: -172.493, std: 208.068}
    per_seed: [-307.823, -330.087, -54.021, 139.195, -309.729]
    tolerance: 10.0
    commit: 8f88a85
    duration_s: 372.2
    tags: [cheap]
  racetrack-side-styles:
    label: InfoGAIL, Q reads the side of the road, no BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: modes_recovered}
    value: {mean: 2.0, std: 0.0}
    per_seed: [2.0, 2.0, 2.0, 2.0, 2.0]
    tolerance: 0.5
    commit: af0c532
    duration_s: 1725.2
    tags: [slow, highway]
  racetrack-side-lanes:
    label: InfoGAIL, Q reads the side of the road, no BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: mode_accuracy}
    value: {mean: 0.99866, std: 0.00135}
    per_seed: [0.999, 0.9993, 0.9963, 0.999, 0.9997]
    tolerance: 0.2
    commit: af0c532
    duration_s: 1725.2
    tags: [slow, highway]
  racetrack-side-score:
    label: InfoGAIL, Q reads the side of the road, no BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2, 3, 4]
    metric: {key: return_mean}
    value: {mean: 224.929, std: 0.103116}
    per_seed: [225.0, 224.87, 225.0, 224.774, 225.0]
    tolerance: 10.0
    commit: af0c532
    duration_s: 1725.2
    tags: [slow, highway]
  racetrack-offset-scratch-styles:
    label: InfoGAIL, Q reads the offset from the road's centre line, no BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: modes_recovered}
    value: {mean: 2.0, std: 0.0}
    per_seed: [2.0]
    tolerance: 0.5
    commit: af0c532
    duration_s: 329.3
    tags: [slow, highway]
  racetrack-offset-scratch-lanes:
    label: InfoGAIL, Q reads the offset from the road's centre line, no BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: mode_accuracy}
    value: {mean: 0.9993, std: 0.0}
    per_seed: [0.9993]
    tolerance: 0.2
    commit: af0c532
    duration_s: 329.3
    tags: [slow, highway]
  racetrack-offset-scratch-score:
    label: InfoGAIL, Q reads the offset from the road's centre line, no BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 224.87, std: 0.0}
    per_seed: [224.87]
    tolerance: 10.0
    commit: af0c532
    duration_s: 329.3
    tags: [slow, highway]
  racetrack-position-scratch-styles:
    label: InfoGAIL, Q reads the position, no BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0]
    tolerance: 0.5
    commit: af0c532
    duration_s: 326.4
    tags: [slow, highway]
  racetrack-position-scratch-lanes:
    label: InfoGAIL, Q reads the position, no BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: mode_accuracy}
    value: {mean: 0.5, std: 0.0}
    per_seed: [0.5]
    tolerance: 0.2
    commit: af0c532
    duration_s: 326.4
    tags: [slow, highway]
  racetrack-position-scratch-score:
    label: InfoGAIL, Q reads the position, no BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=0 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 224.913, std: 0.0}
    per_seed: [224.913]
    tolerance: 10.0
    commit: af0c532
    duration_s: 326.4
    tags: [slow, highway]
  racetrack-styles:
    label: InfoGAIL, Q reads the position, BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0, 0.0, 0.0]
    tolerance: 0.5
    commit: c4dbbcd
    tags: [slow, highway]
  racetrack-lanes:
    label: InfoGAIL, Q reads the position, BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: mode_accuracy}
    value: {mean: 0.5333, std: 0.0289}
    per_seed: [0.55, 0.55, 0.5]
    tolerance: 0.2
    commit: c4dbbcd
    tags: [slow, highway]
  racetrack-score:
    label: InfoGAIL, Q reads the position, BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[0,1]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0, 225.0, 225.0]
    tolerance: 10.0
    commit: c4dbbcd
    duration_s: 682.4
    tags: [slow, highway]
  racetrack-roadoff-styles:
    label: InfoGAIL, Q reads the offset from the road's centre line, BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0]
    tolerance: 0.5
    commit: 907d8af
    tags: [slow, highway]
  racetrack-roadoff-lanes:
    label: InfoGAIL, Q reads the offset from the road's centre line, BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: mode_accuracy}
    value: {mean: 0.55, std: 0.0}
    per_seed: [0.55]
    tolerance: 0.2
    commit: 907d8af
    tags: [slow, highway]
  racetrack-roadoff-score:
    label: InfoGAIL, Q reads the offset from the road's centre line, BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true
      posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 224.936, std: 0.0}
    per_seed: [224.936]
    tolerance: 10.0
    commit: 907d8af
    tags: [slow, highway]
  racetrack-squash-styles:
    label: InfoGAIL, Q reads the side of the road, BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6
      infogail.centered=true posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0]
    tolerance: 0.5
    commit: af0c532
    tags: [slow, highway]
  racetrack-squash-lanes:
    label: InfoGAIL, Q reads the side of the road, BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6
      infogail.centered=true posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: mode_accuracy}
    value: {mean: 0.55, std: 0.0}
    per_seed: [0.55]
    tolerance: 0.2
    commit: af0c532
    tags: [slow, highway]
  racetrack-squash-score:
    label: InfoGAIL, Q reads the side of the road, BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state posterior.features=[8]
      posterior.squash=5.0 num_envs=16 frames_per_batch=2400 eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6
      infogail.centered=true posterior_optim.updates_per_iteration=20 total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 225.0, std: 0.0}
    per_seed: [225.0]
    tolerance: 10.0
    commit: af0c532
    tags: [slow, highway]
  racetrack-fullq-styles:
    label: InfoGAIL, Q reads the whole observation, BC warm start, styles recovered
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state num_envs=16 frames_per_batch=2400
      eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true posterior_optim.updates_per_iteration=20
      total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0]
    tolerance: 0.5
    commit: 860bcd0
    tags: [slow, highway]
  racetrack-fullq-lanes:
    label: InfoGAIL, Q reads the whole observation, BC warm start, share of steps in the code's lane
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state num_envs=16 frames_per_batch=2400
      eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true posterior_optim.updates_per_iteration=20
      total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: mode_accuracy}
    value: {mean: 0.5, std: 0.0}
    per_seed: [0.5]
    tolerance: 0.2
    commit: 860bcd0
    tags: [slow, highway]
  racetrack-fullq-score:
    label: InfoGAIL, Q reads the whole observation, BC warm start, score (random codes)
    command: python recipes/infogail/infogail_ppo.py env=highway:racetrack-multimodal normalize=true latent.dim=2 policy.encoding=grid
      critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid posterior.input=state num_envs=16 frames_per_batch=2400
      eval_every=10 bc_warm_start.updates=2000 infogail.mi_coef=0.6 infogail.centered=true posterior_optim.updates_per_iteration=20
      total_frames=360000 policy_average_decay=null seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 224.908, std: 0.0}
    per_seed: [224.908]
    tolerance: 10.0
    commit: 860bcd0
    duration_s: 1099.9
    tags: [slow, highway]
  racetrack-bc-styles:
    label: BC, styles recovered
    command: python recipes/bc/bc.py env=highway:racetrack-multimodal normalize=true demos.n_transitions=null updates=5000
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: modes_recovered}
    value: {mean: 0.0, std: 0.0}
    per_seed: [0.0, 0.0, 0.0]
    tolerance: 0.5
    commit: 8f88a85
    duration_s: 529.2
    tags: [cheap, highway]
  racetrack-bc-lanes:
    label: BC, share of steps in the code's lane
    command: python recipes/bc/bc.py env=highway:racetrack-multimodal normalize=true demos.n_transitions=null updates=5000
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: mode_accuracy}
    value: {mean: 0.498742, std: 0.0144558}
    per_seed: [0.511801, 0.483209, 0.501217]
    tolerance: 0.2
    commit: 8f88a85
    duration_s: 529.2
    tags: [cheap, highway]
  racetrack-bc-score:
    label: BC, score
    command: python recipes/bc/bc.py env=highway:racetrack-multimodal normalize=true demos.n_transitions=null updates=5000
      seed={seed}
    run_args: run_dir={run_dir} progress=false
    seeds: [0, 1, 2]
    metric: {key: return_mean}
    value: {mean: -245.838, std: 12.8432}
    per_seed: [-257.553, -247.856, -232.105]
    tolerance: 60.0
    commit: 8f88a85
    duration_s: 529.2
    tags: [cheap, highway]
tables:
  doors-seeds:
    columns:
    - {header: figure, field: label}
    - {header: per seed, template: '{line.seeds}'}
    - {header: mean, field: mean, format: .2f, align: right}
    - header: mean of the last 5 evaluations
      field: robust.mean
      format: .2f
      empty: not recorded
      align: right
    - {header: measured at, field: commit}
    rows:
    - row: doors-modes
      cells: {seeds: '{infogail:doors-modes.per_seed:g}'}
    - row: doors-accuracy
      cells: {seeds: '{infogail:doors-accuracy.per_seed:.2f}'}
    - row: doors-return
      cells: {seeds: '{infogail:doors-return.per_seed:.2f}'}
  doors-nocode:
    columns:
    - {header: method, template: '{cells.method}'}
    - {header: command, field: command}
    - {header: seeds, field: seeds}
    - {header: modes recovered, template: '{line.modes}'}
    - {header: return, template: '**{mean:.2f}** ± {std:.2f}', align: right}
    - {header: measured at, field: commit}
    rows:
    - row: mm-bc
      cells: {modes: '{infogail:mm-bc.modes.per_seed:g}'}
    - row: mm-gail
      cells: {modes: '{infogail:mm-gail.modes.per_seed:g}'}
  lane:
    columns:
    - {header: figure, field: label}
    - {header: per seed, template: '{line.seeds}'}
    - {header: mean, field: mean, format: .1f, align: right}
    - {header: measured at, field: commit}
    rows:
    - row: lane-styles
      cells: {seeds: '{infogail:lane-styles.per_seed:g}'}
    - row: lane-score
      cells: {seeds: '{infogail:lane-score.per_seed:.1f}'}
  racetrack:
    columns:
    - {header: figure, field: label}
    - {header: per seed, template: '{line.seeds}'}
    - {header: mean, field: mean, format: .2f, align: right}
    - {header: measured at, field: commit}
    rows:
    - row: racetrack-side-styles
      cells:
        seeds: '{infogail:racetrack-side-styles.per_seed:g}'
    - row: racetrack-side-lanes
      cells:
        seeds: '{infogail:racetrack-side-lanes.per_seed:.3f}'
    - row: racetrack-side-score
      cells:
        seeds: '{infogail:racetrack-side-score.per_seed:.1f}'
    - row: racetrack-offset-scratch-styles
      cells:
        seeds: '{infogail:racetrack-offset-scratch-styles.per_seed:g}'
    - row: racetrack-offset-scratch-lanes
      cells:
        seeds: '{infogail:racetrack-offset-scratch-lanes.per_seed:.3f}'
    - row: racetrack-offset-scratch-score
      cells:
        seeds: '{infogail:racetrack-offset-scratch-score.per_seed:.1f}'
    - row: racetrack-position-scratch-styles
      cells:
        seeds: '{infogail:racetrack-position-scratch-styles.per_seed:g}'
    - row: racetrack-position-scratch-lanes
      cells:
        seeds: '{infogail:racetrack-position-scratch-lanes.per_seed:.3f}'
    - row: racetrack-position-scratch-score
      cells:
        seeds: '{infogail:racetrack-position-scratch-score.per_seed:.1f}'
    - row: racetrack-styles
      cells: {seeds: '{infogail:racetrack-styles.per_seed:g}'}
    - row: racetrack-lanes
      cells: {seeds: '{infogail:racetrack-lanes.per_seed:.2f}'}
    - row: racetrack-score
      cells: {seeds: '{infogail:racetrack-score.per_seed:.1f}'}
    - row: racetrack-fullq-styles
      cells:
        seeds: '{infogail:racetrack-fullq-styles.per_seed:g}'
    - row: racetrack-fullq-lanes
      cells:
        seeds: '{infogail:racetrack-fullq-lanes.per_seed:.2f}'
    - row: racetrack-fullq-score
      cells:
        seeds: '{infogail:racetrack-fullq-score.per_seed:.1f}'
    - row: racetrack-roadoff-styles
      cells:
        seeds: '{infogail:racetrack-roadoff-styles.per_seed:g}'
    - row: racetrack-roadoff-lanes
      cells:
        seeds: '{infogail:racetrack-roadoff-lanes.per_seed:.2f}'
    - row: racetrack-roadoff-score
      cells:
        seeds: '{infogail:racetrack-roadoff-score.per_seed:.1f}'
    - row: racetrack-squash-styles
      cells:
        seeds: '{infogail:racetrack-squash-styles.per_seed:g}'
    - row: racetrack-squash-lanes
      cells:
        seeds: '{infogail:racetrack-squash-lanes.per_seed:.2f}'
    - row: racetrack-squash-score
      cells:
        seeds: '{infogail:racetrack-squash-score.per_seed:.1f}'
    - row: racetrack-bc-styles
      cells:
        seeds: '{infogail:racetrack-bc-styles.per_seed:g}'
    - row: racetrack-bc-lanes
      cells:
        seeds: '{infogail:racetrack-bc-lanes.per_seed:.2f}'
    - row: racetrack-bc-score
      cells:
        seeds: '{infogail:racetrack-bc-score.per_seed:.1f}'
  doors-summary:
    columns:
    - {header: method, field: cells.method}
    - {header: return (mean over seeds), field: mean, format: .2f, align: right}
    - {header: modes recovered per seed, template: '{line.modes}'}
    - {header: the blog post, field: cells.blog, align: right}
    - {header: measured at, field: commit}
    rows:
    - row: mm-bc
      cells: {modes: '{infogail:mm-bc.modes.per_seed:g}'}
    - row: doors-return
      cells: {modes: '{infogail:doors-modes.per_seed:g}'}
