site_name: ilrl
site_description: Imitation learning on TorchRL
repo_name: ilrl
docs_dir: docs
exclude_docs: |
  hooks/
strict: true

hooks:
  - docs/hooks/mkdocs_hooks.py

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.suggest

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.inlinehilite

plugins:
  - search
  - autorefs:
      link_titles: false
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            extensions:
              - docs/hooks/griffe_ilrl.py:IlrlDocstrings
            docstring_style: google
            show_source: false
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
            show_root_heading: false
            show_root_toc_entry: false
            heading_level: 2
            show_symbol_type_heading: true
            show_symbol_type_toc: true
            merge_init_into_class: true
            show_if_no_docstring: false

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - About these docs: about.md
  - Guides:
      - Running recipes: guides/running-recipes.md
      - Configs: guides/configs.md
      - Sweeps: guides/sweeps.md
      - Collecting on workers: guides/distributed.md
      - Demonstration data: guides/data.md
      - The expert zoo: guides/expert-zoo.md
      - Extending ilrl: guides/extending.md
      - Results and ilrl reproduce: guides/results.md
  - Examples: examples.md
  - API reference:
      - ilrl.objectives: api/objectives.md
      - ilrl.rewards: api/rewards.md
      - ilrl.data: api/data.md
      - ilrl.envs: api/envs.md
      - ilrl.modules: api/modules.md
      - ilrl.collectors: api/collectors.md
      - ilrl.evaluation: api/evaluation.md
      - ilrl.rl: api/rl.md
      - ilrl.imitation: api/imitation.md
      - ilrl.experts: api/experts.md
      - ilrl.tabular: api/tabular.md
      - ilrl.config: api/config.md
      - ilrl.run: api/run.md
      - ilrl.fast: api/fast.md
      - ilrl.reproduce: api/reproduce.md
  - Results:
      - Doors (Hands-On Imitation Learning): results/doors.md
      - Tabular rates: results/tabular.md
      - RIL-Co under noise: results/rilco.md
      - InfoGAIL's modes: results/infogail.md
      - DAC's sample efficiency: results/dac.md
      - Offline ValueDICE against BC: results/offline.md
      - BC vs DAgger on lane keeping: results/lane.md
