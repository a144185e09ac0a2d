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
    value: {mean: -0.97, std: 0.0}
    per_seed: [-0.97]
    ci: [-1.01, -0.94]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  bc.reset_cliff.lower_bound.h:
    label: 'bc, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.bc.h_exponent
      ci_key: fits.reset_cliff/lower_bound.bc.h_exponent_interval
    value: {mean: 1.88, std: 0.0}
    per_seed: [1.88]
    ci: [1.84, 1.94]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  bc.reset_cliff.uniform.h:
    label: 'bc, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.bc.h_exponent
      ci_key: fits.reset_cliff/uniform.bc.h_exponent_interval
    value: {mean: 1.89, std: 0.0}
    per_seed: [1.89]
    ci: [1.68, 2.17]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  bc.standard_imitation.lower_bound.n:
    label: 'bc, standard_imitation, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/lower_bound.bc.n_slope
      ci_key: fits.standard_imitation/lower_bound.bc.n_slope_interval
    value: {mean: -0.92, std: 0.0}
    per_seed: [-0.92]
    ci: [-1.05, -0.78]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  bc.standard_imitation.lower_bound.h:
    label: 'bc, standard_imitation, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/lower_bound.bc.h_exponent
      ci_key: fits.standard_imitation/lower_bound.bc.h_exponent_interval
    value: {mean: 0.95, std: 0.0}
    per_seed: [0.95]
    ci: [0.8, 1.11]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  vail_worst.standard_imitation.uniform.n:
    label: 'vail_worst, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.vail_worst.n_slope
      ci_key: fits.standard_imitation/uniform.vail_worst.n_slope_interval
    value: {mean: -0.52, std: 0.0}
    per_seed: [-0.52]
    ci: [-0.59, -0.45]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  vail_worst.standard_imitation.uniform.h:
    label: 'vail_worst, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.vail_worst.h_exponent
      ci_key: fits.standard_imitation/uniform.vail_worst.h_exponent_interval
    value: {mean: 1.06, std: 0.0}
    per_seed: [1.06]
    ci: [0.99, 1.12]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  vail_worst.reset_cliff.uniform.n:
    label: 'vail_worst, reset_cliff, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.vail_worst.n_slope
      ci_key: fits.reset_cliff/uniform.vail_worst.n_slope_interval
    value: {mean: -0.42, std: 0.0}
    per_seed: [-0.42]
    ci: [-0.5, -0.33]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  vail_worst.reset_cliff.uniform.h:
    label: 'vail_worst, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.vail_worst.h_exponent
      ci_key: fits.reset_cliff/uniform.vail_worst.h_exponent_interval
    value: {mean: 0.02, std: 0.0}
    per_seed: [0.02]
    ci: [-0.06, 0.1]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  fem.standard_imitation.uniform.n:
    label: 'fem, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.fem.n_slope
      ci_key: fits.standard_imitation/uniform.fem.n_slope_interval
    value: {mean: -0.51, std: 0.0}
    per_seed: [-0.51]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  gtal.standard_imitation.uniform.n:
    label: 'gtal, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.gtal.n_slope
      ci_key: fits.standard_imitation/uniform.gtal.n_slope_interval
    value: {mean: -0.48, std: 0.0}
    per_seed: [-0.48]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  fem.standard_imitation.uniform.h:
    label: 'fem, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.fem.h_exponent
      ci_key: fits.standard_imitation/uniform.fem.h_exponent_interval
    value: {mean: 1.06, std: 0.0}
    per_seed: [1.06]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  gtal.standard_imitation.uniform.h:
    label: 'gtal, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.gtal.h_exponent
      ci_key: fits.standard_imitation/uniform.gtal.h_exponent_interval
    value: {mean: 1.06, std: 0.0}
    per_seed: [1.06]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_vail.standard_imitation.uniform.n:
    label: 'error_vail, standard_imitation, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.error_vail.n_slope
      ci_key: fits.standard_imitation/uniform.error_vail.n_slope_interval
    value: {mean: -0.52, std: 0.0}
    per_seed: [-0.52]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_vail.reset_cliff.uniform.n:
    label: 'error_vail, reset_cliff, uniform ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.error_vail.n_slope
      ci_key: fits.reset_cliff/uniform.error_vail.n_slope_interval
    value: {mean: -0.5, std: 0.0}
    per_seed: [-0.5]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_vail.standard_imitation.uniform.h:
    label: 'error_vail, standard_imitation, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.standard_imitation/uniform.error_vail.h_exponent
      ci_key: fits.standard_imitation/uniform.error_vail.h_exponent_interval
    value: {mean: 1.06, std: 0.0}
    per_seed: [1.06]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_vail.reset_cliff.uniform.h:
    label: 'error_vail, reset_cliff, uniform ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/uniform.error_vail.h_exponent
      ci_key: fits.reset_cliff/uniform.error_vail.h_exponent_interval
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_mimic_md.reset_cliff.lower_bound.n:
    label: 'error_mimic_md, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.error_mimic_md.n_slope
      ci_key: fits.reset_cliff/lower_bound.error_mimic_md.n_slope_interval
    value: {mean: -0.98, std: 0.0}
    per_seed: [-0.98]
    ci: [-1.06, -0.9]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  error_mimic_md.reset_cliff.lower_bound.h:
    label: 'error_mimic_md, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.error_mimic_md.h_exponent
      ci_key: fits.reset_cliff/lower_bound.error_mimic_md.h_exponent_interval
    value: {mean: 1.27, std: 0.0}
    per_seed: [1.27]
    ci: [1.18, 1.36]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  mimic_md_worst.reset_cliff.lower_bound.n:
    label: 'mimic_md_worst, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.mimic_md_worst.n_slope
      ci_key: fits.reset_cliff/lower_bound.mimic_md_worst.n_slope_interval
    value: {mean: -0.97, std: 0.0}
    per_seed: [-0.97]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  tail.reset_cliff.lower_bound.n:
    label: 'tail, reset_cliff, lower_bound ρ: N-slope'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.tail.n_slope
      ci_key: fits.reset_cliff/lower_bound.tail.n_slope_interval
    value: {mean: -1.0, std: 0.0}
    per_seed: [-1.0]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  mimic_md_worst.reset_cliff.lower_bound.h:
    label: 'mimic_md_worst, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.mimic_md_worst.h_exponent
      ci_key: fits.reset_cliff/lower_bound.mimic_md_worst.h_exponent_interval
    value: {mean: 0.17, std: 0.0}
    per_seed: [0.17]
    ci: [-0.03, 0.36]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  tail.reset_cliff.lower_bound.h:
    label: 'tail, reset_cliff, lower_bound ρ: H-exponent'
    command: python recipes/tabular/sample_complexity.py
    run_args: run_dir={run_dir} progress=false
    seeds: [0]
    metric:
      key: fits.reset_cliff/lower_bound.tail.h_exponent
      ci_key: fits.reset_cliff/lower_bound.tail.h_exponent_interval
    value: {mean: -0.09, std: 0.0}
    per_seed: [-0.09]
    ci: [-0.28, 0.11]
    tolerance: 0.02
    commit: 7b84d81
    tags: [cheap]
  maxent-cells:
    label: MaxEnt IRL on Doors, cells features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 10.33, std: 0.0}
    per_seed: [10.33]
    tolerance: 0.01
    commit: 7b84d81
    cells: {features: '`cells` (the 225 cells)', K: '225'}
    tags: [cheap]
  maxent-cells.std:
    label: 'MaxEnt IRL on Doors, cells features: std over the 15 starts'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_std}
    value: {mean: 3.69, std: 0.0}
    per_seed: [3.69]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-cells.normalised:
    label: 'MaxEnt IRL on Doors, cells features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 0.573, std: 0.0}
    per_seed: [0.573]
    tolerance: 0.005
    commit: 7b84d81
    tags: [cheap]
  maxent-cells.greedy:
    label: 'MaxEnt IRL on Doors, cells features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 9.33, std: 0.0}
    per_seed: [9.33]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-cells.greedy_std:
    label: 'MaxEnt IRL on Doors, cells features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 4.75, std: 0.0}
    per_seed: [4.75]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-goal_offset:
    label: MaxEnt IRL on Doors, goal_offset features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 16.33, std: 0.0}
    per_seed: [16.33]
    tolerance: 0.01
    commit: 7b84d81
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
    value: {mean: 1.97, std: 0.0}
    per_seed: [1.97]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-goal_offset.normalised:
    label: 'MaxEnt IRL on Doors, goal_offset features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0]
    tolerance: 0.005
    commit: 7b84d81
    tags: [cheap]
  maxent-goal_offset.greedy:
    label: 'MaxEnt IRL on Doors, goal_offset features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 16.33, std: 0.0}
    per_seed: [16.33]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-goal_offset.greedy_std:
    label: 'MaxEnt IRL on Doors, goal_offset features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 1.97, std: 0.0}
    per_seed: [1.97]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-cells-goal_offset:
    label: MaxEnt IRL on Doors, cells+goal_offset features
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_mean}
    value: {mean: 16.33, std: 0.0}
    per_seed: [16.33]
    tolerance: 0.01
    commit: 7b84d81
    cells: {features: '`cells+goal_offset` (default)', K: '660'}
    tags: [cheap]
  maxent-cells-goal_offset.std:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: std over the 15 starts'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: return_std}
    value: {mean: 1.97, std: 0.0}
    per_seed: [1.97]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-cells-goal_offset.normalised:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: normalised'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: normalized_return}
    value: {mean: 1.0, std: 0.0}
    per_seed: [1.0]
    tolerance: 0.005
    commit: 7b84d81
    tags: [cheap]
  maxent-cells-goal_offset.greedy:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: greedy policy'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_mean}
    value: {mean: 16.33, std: 0.0}
    per_seed: [16.33]
    tolerance: 0.01
    commit: 7b84d81
    tags: [cheap]
  maxent-cells-goal_offset.greedy_std:
    label: 'MaxEnt IRL on Doors, cells+goal_offset features: greedy policy''s std'
    command: python -c "import json, sys; from ilrl.tabular import maxent_doors; json.dump(maxent_doors(features='cells+goal_offset'),
      open(sys.argv[1] + '/metrics.json', 'w'))"
    run_args: '{run_dir}'
    seeds: [0]
    metric: {key: greedy_return_std}
    value: {mean: 1.97, std: 0.0}
    per_seed: [1.97]
    tolerance: 0.01
    commit: 7b84d81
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
