study: tabular
title: Tabular rates
defaults:
  tags: [tabular]
rows:
  bc.reset_cliff.lower_bound.n:
    label: 'bc, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.bc.n_slope
      ci_key: fits.reset_cliff/lower_bound.bc.n_slope_interval
    value: {mean: -0.973461, std: 0.0}
    ci: [-1.01234, -0.935501]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  bc.reset_cliff.lower_bound.h:
    label: 'bc, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.bc.h_exponent
      ci_key: fits.reset_cliff/lower_bound.bc.h_exponent_interval
    value: {mean: 1.88416, std: 0.0}
    ci: [1.8411, 1.93512]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  bc.reset_cliff.uniform.h:
    label: 'bc, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.bc.h_exponent
      ci_key: fits.reset_cliff/uniform.bc.h_exponent_interval
    value: {mean: 1.88806, std: 0.0}
    ci: [1.68136, 2.16729]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  bc.standard_imitation.lower_bound.n:
    label: 'bc, standard_imitation, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/lower_bound.bc.n_slope
      ci_key: fits.standard_imitation/lower_bound.bc.n_slope_interval
    value: {mean: -0.917148, std: 0.0}
    ci: [-1.04575, -0.781829]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  bc.standard_imitation.lower_bound.h:
    label: 'bc, standard_imitation, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/lower_bound.bc.h_exponent
      ci_key: fits.standard_imitation/lower_bound.bc.h_exponent_interval
    value: {mean: 0.949387, std: 0.0}
    ci: [0.79651, 1.11174]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  vail_worst.standard_imitation.uniform.n:
    label: 'vail_worst, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.vail_worst.n_slope
      ci_key: fits.standard_imitation/uniform.vail_worst.n_slope_interval
    value: {mean: -0.518231, std: 0.0}
    ci: [-0.592465, -0.451458]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  vail_worst.standard_imitation.uniform.h:
    label: 'vail_worst, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.vail_worst.h_exponent
      ci_key: fits.standard_imitation/uniform.vail_worst.h_exponent_interval
    value: {mean: 1.05695, std: 0.0}
    ci: [0.992895, 1.12438]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  vail_worst.reset_cliff.uniform.n:
    label: 'vail_worst, reset_cliff, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.vail_worst.n_slope
      ci_key: fits.reset_cliff/uniform.vail_worst.n_slope_interval
    value: {mean: -0.420413, std: 0.0}
    ci: [-0.498844, -0.330292]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  vail_worst.reset_cliff.uniform.h:
    label: 'vail_worst, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.vail_worst.h_exponent
      ci_key: fits.reset_cliff/uniform.vail_worst.h_exponent_interval
    value: {mean: 0.0172286, std: 0.0}
    ci: [-0.0649298, 0.10317]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  fem.standard_imitation.uniform.n:
    label: 'fem, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.fem.n_slope
      ci_key: fits.standard_imitation/uniform.fem.n_slope_interval
    value: {mean: -0.508593, std: 0.0}
    ci: [-0.580374, -0.433891]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  gtal.standard_imitation.uniform.n:
    label: 'gtal, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.gtal.n_slope
      ci_key: fits.standard_imitation/uniform.gtal.n_slope_interval
    value: {mean: -0.475537, std: 0.0}
    ci: [-0.54774, -0.402673]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  fem.standard_imitation.uniform.h:
    label: 'fem, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.fem.h_exponent
      ci_key: fits.standard_imitation/uniform.fem.h_exponent_interval
    value: {mean: 1.05771, std: 0.0}
    ci: [0.985218, 1.13028]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  gtal.standard_imitation.uniform.h:
    label: 'gtal, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.gtal.h_exponent
      ci_key: fits.standard_imitation/uniform.gtal.h_exponent_interval
    value: {mean: 1.05547, std: 0.0}
    ci: [0.980554, 1.1233]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_vail.standard_imitation.uniform.n:
    label: 'error_vail, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.error_vail.n_slope
      ci_key: fits.standard_imitation/uniform.error_vail.n_slope_interval
    value: {mean: -0.518231, std: 0.0}
    ci: [-0.590362, -0.442493]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_vail.reset_cliff.uniform.n:
    label: 'error_vail, reset_cliff, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.error_vail.n_slope
      ci_key: fits.reset_cliff/uniform.error_vail.n_slope_interval
    value: {mean: -0.499704, std: 0.0}
    ci: [-0.520533, -0.479428]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_vail.standard_imitation.uniform.h:
    label: 'error_vail, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.error_vail.h_exponent
      ci_key: fits.standard_imitation/uniform.error_vail.h_exponent_interval
    value: {mean: 1.05695, std: 0.0}
    ci: [0.983113, 1.12518]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_vail.reset_cliff.uniform.h:
    label: 'error_vail, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.error_vail.h_exponent
      ci_key: fits.reset_cliff/uniform.error_vail.h_exponent_interval
    value: {mean: 1.00274, std: 0.0}
    ci: [0.98544, 1.02298]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_mimic_md.reset_cliff.lower_bound.n:
    label: 'error_mimic_md, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.error_mimic_md.n_slope
      ci_key: fits.reset_cliff/lower_bound.error_mimic_md.n_slope_interval
    value: {mean: -0.980843, std: 0.0}
    ci: [-1.05533, -0.896472]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  error_mimic_md.reset_cliff.lower_bound.h:
    label: 'error_mimic_md, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.error_mimic_md.h_exponent
      ci_key: fits.reset_cliff/lower_bound.error_mimic_md.h_exponent_interval
    value: {mean: 1.26944, std: 0.0}
    ci: [1.18001, 1.35914]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  mimic_md_worst.reset_cliff.lower_bound.n:
    label: 'mimic_md_worst, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.mimic_md_worst.n_slope
      ci_key: fits.reset_cliff/lower_bound.mimic_md_worst.n_slope_interval
    value: {mean: -0.966308, std: 0.0}
    ci: [-1.12781, -0.79002]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  tail.reset_cliff.lower_bound.n:
    label: 'tail, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.tail.n_slope
      ci_key: fits.reset_cliff/lower_bound.tail.n_slope_interval
    value: {mean: -1.00049, std: 0.0}
    ci: [-1.13135, -0.849405]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  mimic_md_worst.reset_cliff.lower_bound.h:
    label: 'mimic_md_worst, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.mimic_md_worst.h_exponent
      ci_key: fits.reset_cliff/lower_bound.mimic_md_worst.h_exponent_interval
    value: {mean: 0.16687, std: 0.0}
    ci: [-0.0305042, 0.361084]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  tail.reset_cliff.lower_bound.h:
    label: 'tail, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.tail.h_exponent
      ci_key: fits.reset_cliff/lower_bound.tail.h_exponent_interval
    value: {mean: -0.0942209, std: 0.0}
    ci: [-0.278334, 0.111325]
    tolerance: 0.02
    commit: 8f88a85
    duration_s: 472.8
    tags: [cheap]
  maxent-cells:
    label: MaxEnt IRL on Doors, cells features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 10.3258, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 27.8
    cells: {features: '`cells` (the 225 cells)', K: '225'}
    tags: [cheap]
  maxent-cells.std:
    label: 'MaxEnt IRL on Doors, cells features: std over the 15 starts'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_std}
    value: {mean: 3.68607, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 27.8
    tags: [cheap]
  maxent-cells.normalised:
    label: 'MaxEnt IRL on Doors, cells features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.572727, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 27.8
    tags: [cheap]
  maxent-cells.greedy:
    label: 'MaxEnt IRL on Doors, cells features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 9.33349, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 27.8
    tags: [cheap]
  maxent-cells.greedy_std:
    label: 'MaxEnt IRL on Doors, cells features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 4.74874, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 27.8
    tags: [cheap]
  maxent-goal_offset:
    label: MaxEnt IRL on Doors, goal_offset features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 16.3322, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 33.9
    cells:
      features: '`goal_offset` (the cell''s offset from the goal)'
      K: '435'
    tags: [cheap]
  maxent-goal_offset.std:
    label: 'MaxEnt IRL on Doors, goal_offset features: std over the 15 starts'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_std}
    value: {mean: 1.97084, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 33.9
    tags: [cheap]
  maxent-goal_offset.normalised:
    label: 'MaxEnt IRL on Doors, goal_offset features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.999911, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 33.9
    tags: [cheap]
  maxent-goal_offset.greedy:
    label: 'MaxEnt IRL on Doors, goal_offset features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 16.3335, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 33.9
    tags: [cheap]
  maxent-goal_offset.greedy_std:
    label: 'MaxEnt IRL on Doors, goal_offset features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 1.97076, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 33.9
    tags: [cheap]
  maxent-cells-goal_offset:
    label: MaxEnt IRL on Doors, cells+goal_offset features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 16.3305, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 28.8
    cells: {features: '`cells+goal_offset` (default)', K: '660'}
    tags: [cheap]
  maxent-cells-goal_offset.std:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: std over the 15 starts'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_std}
    value: {mean: 1.96856, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 28.8
    tags: [cheap]
  maxent-cells-goal_offset.normalised:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.999791, std: 0.0}
    tolerance: 0.005
    commit: 8f88a85
    duration_s: 28.8
    tags: [cheap]
  maxent-cells-goal_offset.greedy:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 16.3335, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 28.8
    tags: [cheap]
  maxent-cells-goal_offset.greedy_std:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 1.97076, std: 0.0}
    tolerance: 0.01
    commit: 8f88a85
    duration_s: 28.8
    tags: [cheap]
tables:
  theorems:
    columns:
    - {header: theorem (lecture), template: '{line.theorem}', empty: ''}
    - {header: measured, template: '{line.measured}'}
    - {header: ρ, template: '{line.rho}'}
    - {header: N-slope (theory), template: '{line.n}'}
    - {header: H-exponent (theory), template: '{line.h}'}
    - header: measured at
      template: '{tabular:bc.reset_cliff.lower_bound.n.commit}'
    rows:
    - cells:
        theorem: 'Thm 1-2 (Rajaraman et al. 2020): BC''s gap ≍ \|S\| H² / N, Reset Cliff'
        measured: BC, Reset Cliff
        rho: lower bound
        n: '**{tabular:bc.reset_cliff.lower_bound.n.mean:+.2f} [{tabular:bc.reset_cliff.lower_bound.n.ci.low:+.2f}, {tabular:bc.reset_cliff.lower_bound.n.ci.high:+.2f}]**
          (-1)'
        h: '**{tabular:bc.reset_cliff.lower_bound.h.mean:+.2f} [{tabular:bc.reset_cliff.lower_bound.h.ci.low:+.2f}, {tabular:bc.reset_cliff.lower_bound.h.ci.high:+.2f}]**
          (+2)'
    - cells:
        theorem: ''
        measured: BC, Reset Cliff
        rho: uniform
        n: -> 0 from N = 128
        h: '{tabular:bc.reset_cliff.uniform.h.mean:+.2f} [{tabular:bc.reset_cliff.uniform.h.ci.low:+.2f}, {tabular:bc.reset_cliff.uniform.h.ci.high:+.2f}]
          (+2)'
    - cells:
        theorem: Thm 1 on Standard Imitation
        measured: BC, Standard Imitation
        rho: lower bound
        n: '**{tabular:bc.standard_imitation.lower_bound.n.mean:+.2f} [{tabular:bc.standard_imitation.lower_bound.n.ci.low:+.2f},
          {tabular:bc.standard_imitation.lower_bound.n.ci.high:+.2f}]** (-1)'
        h: '**{tabular:bc.standard_imitation.lower_bound.h.mean:+.2f} [{tabular:bc.standard_imitation.lower_bound.h.ci.low:+.2f},
          {tabular:bc.standard_imitation.lower_bound.h.ci.high:+.2f}]** (≤ +2)'
    - cells:
        theorem: 'Thm 3 (Xu et al. 2022): VAIL''s gap ≍ H √(\|S\| / N)'
        measured: worst VAIL optimum, Standard Imitation
        rho: uniform
        n: '**{tabular:vail_worst.standard_imitation.uniform.n.mean:+.2f} [{tabular:vail_worst.standard_imitation.uniform.n.ci.low:+.2f},
          {tabular:vail_worst.standard_imitation.uniform.n.ci.high:+.2f}]** (-1/2)'
        h: '**{tabular:vail_worst.standard_imitation.uniform.h.mean:+.2f} [{tabular:vail_worst.standard_imitation.uniform.h.ci.low:+.2f},
          {tabular:vail_worst.standard_imitation.uniform.h.ci.high:+.2f}]** (+1)'
    - cells:
        theorem: 'Thm 4 (Xu et al. 2022): VAIL ≲ √(\|S\| / N) on Reset Cliff, horizon-free'
        measured: worst VAIL optimum, Reset Cliff
        rho: uniform
        n: '**{tabular:vail_worst.reset_cliff.uniform.n.mean:+.2f} [{tabular:vail_worst.reset_cliff.uniform.n.ci.low:+.2f},
          {tabular:vail_worst.reset_cliff.uniform.n.ci.high:+.2f}]** (-1/2)'
        h: '**{tabular:vail_worst.reset_cliff.uniform.h.mean:+.2f} [{tabular:vail_worst.reset_cliff.uniform.h.ci.low:+.2f},
          {tabular:vail_worst.reset_cliff.uniform.h.ci.high:+.2f}]** (0)'
    - cells:
        theorem: 'FEM and GTAL: O(H √(\|S\| / N))'
        measured: FEM / GTAL, Standard Imitation
        rho: uniform
        n: '{tabular:fem.standard_imitation.uniform.n.mean:+.2f} / {tabular:gtal.standard_imitation.uniform.n.mean:+.2f} (-1/2)'
        h: '{tabular:fem.standard_imitation.uniform.h.mean:+.2f} / {tabular:gtal.standard_imitation.uniform.h.mean:+.2f} (+1)'
    - cells:
        theorem: VAIL's estimation error ≲ H √(\|S\| / N)
        measured: '`error_vail`, Standard Imitation / Reset Cliff'
        rho: uniform
        n: '{tabular:error_vail.standard_imitation.uniform.n.mean:+.2f} / {tabular:error_vail.reset_cliff.uniform.n.mean:+.2f}
          (-1/2)'
        h: '{tabular:error_vail.standard_imitation.uniform.h.mean:+.2f} / {tabular:error_vail.reset_cliff.uniform.h.mean:+.2f}
          (+1)'
    - cells:
        theorem: MIMIC-MD's error ≲ min(H^{3/2} \|S\| / N, H √(\|S\| / N))
        measured: '`error_mimic_md`, Reset Cliff'
        rho: lower bound
        n: '{tabular:error_mimic_md.reset_cliff.lower_bound.n.mean:+.2f} [{tabular:error_mimic_md.reset_cliff.lower_bound.n.ci.low:+.2f},
          {tabular:error_mimic_md.reset_cliff.lower_bound.n.ci.high:+.2f}] (-1)'
        h: '**{tabular:error_mimic_md.reset_cliff.lower_bound.h.mean:+.2f} [{tabular:error_mimic_md.reset_cliff.lower_bound.h.ci.low:+.2f},
          {tabular:error_mimic_md.reset_cliff.lower_bound.h.ci.high:+.2f}]** (≤ +3/2)'
    - cells:
        theorem: MIMIC-MD and TAIL horizon-free on Reset Cliff
        measured: worst MIMIC-MD / TAIL, Reset Cliff
        rho: lower bound
        n: '{tabular:mimic_md_worst.reset_cliff.lower_bound.n.mean:+.2f} / {tabular:tail.reset_cliff.lower_bound.n.mean:+.2f}'
        h: '**{tabular:mimic_md_worst.reset_cliff.lower_bound.h.mean:+.2f} [{tabular:mimic_md_worst.reset_cliff.lower_bound.h.ci.low:+.2f},
          {tabular:mimic_md_worst.reset_cliff.lower_bound.h.ci.high:+.2f}] / {tabular:tail.reset_cliff.lower_bound.h.mean:+.2f}
          [{tabular:tail.reset_cliff.lower_bound.h.ci.low:+.2f}, {tabular:tail.reset_cliff.lower_bound.h.ci.high:+.2f}]**
          (0)'
  maxent:
    columns:
    - {header: features, field: cells.features}
    - {header: K, field: cells.K, align: right}
    - {header: return over the 15 starts, template: '{mean:.2f} ± {line.std}', align: right}
    - header: normalised
      field: mean
      format: .3f
      of: .normalised
      align: right
    - {header: greedy policy, template: '{mean:.2f} ± {line.greedy_std}', of: .greedy, align: right}
    - {header: measured at, field: commit}
    rows:
    - row: maxent-cells
      cells:
        std: '{tabular:maxent-cells.std.mean:.2f}'
        greedy_std: '{tabular:maxent-cells.greedy_std.mean:.2f}'
    - row: maxent-goal_offset
      cells:
        std: '{tabular:maxent-goal_offset.std.mean:.2f}'
        greedy_std: '{tabular:maxent-goal_offset.greedy_std.mean:.2f}'
    - row: maxent-cells-goal_offset
      cells:
        std: '{tabular:maxent-cells-goal_offset.std.mean:.2f}'
        greedy_std: '{tabular:maxent-cells-goal_offset.greedy_std.mean:.2f}'
