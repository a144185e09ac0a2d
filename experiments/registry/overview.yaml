study: overview
title: 'The README''s algorithms table: each headline figure is a registry row'
tables:
  algorithms:
    columns:
    - header: algorithm
      template: '{line.a}'
    - header: paper
      template: '{line.p}'
    - header: loss module
      template: '{line.l}'
    - header: recipe
      template: '{line.r}'
    - header: headline figure
      template: '{line.h}'
    rows:
    - cells:
        a: BC
        p: Pomerleau, "Efficient Training of Artificial Neural Networks for Autonomous Navigation", 1991
        l: '`ilrl.objectives.BCLoss`'
        r: '`recipes/bc/bc.py`'
        h: '[Doors {doors:bc-ego.mean:.2f} ± {doors:bc-ego.std:.2f} of 16.33 ({doors:bc-ego.n_seeds} seeds)](docs/results/doors.md)'
    - cells:
        a: DAgger
        p: Ross, Gordon & Bagnell, "A Reduction of Imitation Learning and Structured Prediction to No-Regret Online Learning", 2011
        l: '`ilrl.objectives.BCLoss`'
        r: '`recipes/dagger/dagger.py`'
        h: '[Doors {doors:dagger-ego.mean:.2f}, the expert''s ({doors:dagger-ego.n_seeds} seeds)](docs/results/doors.md); [racetrack {driving:dagger-1.mean:.0f} after one iteration vs BC {driving:bc.mean:.0f}, of 300 ({driving:bc.n_seeds} seeds)](docs/results/lane.md)'
    - cells:
        a: MaxEnt IRL (tabular)
        p: Ziebart, Maas, Bagnell & Dey, "Maximum Entropy Inverse Reinforcement Learning", 2008
        l: '`ilrl.tabular.maxent_irl`'
        r: '`recipes/tabular/`'
        h: '[Doors {doors:maxent-goal.mean:.2f}, exact](docs/results/doors.md)'
    - cells:
        a: VAIL, FEM, GTAL, MIMIC-MD, TAIL (tabular)
        p: '"Imitation Learning: An Introduction" (lecture)'
        l: '`ilrl.tabular`'
        r: '`recipes/tabular/sample_complexity.py`'
        h: '[BC''s gap ∝ N^{tabular:bc.reset_cliff.lower_bound.n.mean:.2f} (theory −1)](docs/results/tabular.md)'
    - cells:
        a: GAIL
        p: Ho & Ermon, "Generative Adversarial Imitation Learning", 2016
        l: '`ilrl.objectives.DiscriminatorLoss`'
        r: '`recipes/gail/gail_ppo.py`'
        h: '[Doors {doors:gail-ego.mean:.2f} ± {doors:gail-ego.std:.2f} ({doors:gail-ego.n_seeds} seeds)](docs/results/doors.md); [Hopper {gail:hopper.mean:.3f} normalised](recipes/gail/README.md)'
    - cells:
        a: AIRL
        p: Fu, Luo & Levine, "Learning Robust Rewards with Adversarial Inverse Reinforcement Learning", 2018
        l: '`ilrl.objectives.AIRLLoss`'
        r: '`recipes/airl/airl_ppo.py`'
        h: '[Doors {doors:airl-ego.mean:.2f} ± {doors:airl-ego.std:.2f} ({doors:airl-ego.n_seeds} seeds)](docs/results/doors.md)'
    - cells:
        a: DAC
        p: 'Kostrikov et al., "Discriminator-Actor-Critic: Addressing Sample Inefficiency and Reward Bias in Adversarial Imitation Learning", 2019'
        l: '`ilrl.objectives.DiscriminatorLoss`, `AbsorbingSACLoss`'
        r: '`recipes/dac/dac_sac.py`'
        h: '[Hopper {dac:hopper.mean:.3f} at 200k steps, {dac:hopper.cells.ratio_short} ({dac:hopper.n_seeds} seeds)](docs/results/dac.md)'
    - cells:
        a: SQIL
        p: 'Reddy, Dragan & Levine, "SQIL: Imitation Learning via Reinforcement Learning with Sparse Rewards", 2020'
        l: '`ilrl.rewards.SQILReward`, `ilrl.imitation.sqil_sampler`'
        r: '`recipes/sqil/sqil_sac.py`, `sqil_dqn.py`'
        h: '[Doors {doors:sqil-ego.mean:.2f} ± {doors:sqil-ego.std:.2f}, egocentric ({doors:sqil-ego.n_seeds} seeds)](recipes/sqil/README.md)'
    - cells:
        a: PWIL
        p: Dadashi, Hussenot, Geist & Pietquin, "Primal Wasserstein Imitation Learning", 2021
        l: '`ilrl.rewards.PWILReward`'
        r: '`recipes/pwil/pwil_sac.py`'
        h: '[InvertedPendulum {offpolicy:pwil-ip.mean:.0f} of 1000 at 20k steps ({offpolicy:pwil-ip.n_seeds} seed)](recipes/pwil/README.md)'
    - cells:
        a: IQ-Learn (discrete, continuous)
        p: 'Garg, Chakraborty, Cundy, Song & Ermon, "IQ-Learn: Inverse soft-Q Learning for Imitation", 2021'
        l: '`ilrl.objectives.IQLearnLoss`, `ContinuousIQLearnLoss`'
        r: '`recipes/iq_learn/iq_learn.py`, `iq_learn_sac.py`'
        h: '[Doors {doors:iq-learn-ego.mean:.2f} ± {doors:iq-learn-ego.std:.2f}, egocentric ({doors:iq-learn-ego.n_seeds} seeds)](recipes/iq_learn/README.md); [Hopper {offpolicy:iq-learn-hopper-twin.mean:.2f} normalised from 1 trajectory at 50k steps, twin critics ({offpolicy:iq-learn-hopper-twin.n_seeds} seeds); HalfCheetah {offpolicy:iq-learn-halfcheetah-twin.mean:.2f}](recipes/iq_learn/README.md)'
    - cells:
        a: InfoGAIL
        p: 'Li, Song & Ermon, "InfoGAIL: Interpretable Imitation Learning from Visual Demonstrations", 2017'
        l: '`ilrl.objectives.InfoGAILPosteriorLoss`'
        r: '`recipes/infogail/infogail_ppo.py`'
        h: '[{infogail:doors-modes.cells.summary}; racetrack driving styles recovered: {infogail:racetrack-side-styles.mean:g} of 2 ({infogail:racetrack-side-styles.n_seeds} seeds)](docs/results/infogail.md)'
    - cells:
        a: RIL-Co
        p: Tangkaratt, Charoenphakdee & Sugiyama, "Robust Imitation Learning from Noisy Demonstrations", 2021
        l: '`ilrl.objectives.RILCoLoss`'
        r: '`recipes/rilco/rilco_ppo.py`'
        h: '[noise 0.4: {rilco:cap.rilco_ap.halfcheetah.mean:.3f} / {rilco:cap.rilco_ap.hopper.mean:.3f} / {rilco:cap.rilco_ap.walker2d.mean:.3f} normalised ({rilco:cap.rilco_ap.hopper.n_seeds} seeds)](docs/results/rilco.md)'
    - cells:
        a: VILD
        p: Tangkaratt, Han, Khan & Sugiyama, "Variational Imitation Learning with Diverse-quality Demonstrations", 2020
        l: '`ilrl.objectives.VILDLoss`'
        r: '`recipes/vild/vild_ppo.py`'
        h: '[Hopper, Gaussian noise 0.4: {vild:hopper-gauss-vild.mean:.0f} vs RIL-Co {vild:hopper-gauss-rilco.mean:.0f}, GAIL {vild:hopper-gauss-gail.mean:.0f} ({vild:hopper-gauss-vild.n_seeds} seeds)](docs/results/rilco.md)'
    - cells:
        a: ValueDICE (offline, online)
        p: Kostrikov, Nachum & Tompson, "Imitation Learning via Off-Policy Distribution Matching", 2020
        l: '`ilrl.objectives.ValueDICELoss`, `ilrl.tabular.valuedice`'
        r: '`recipes/valuedice/valuedice.py`'
        h: '[tabular: offline ValueDICE equals BC on visited states, exactly](docs/results/tabular.md); [Hopper, 10 trajectories, offline: {valuedice:hopper-n10-valuedice.mean:.2f} vs BC {valuedice:hopper-n10-bc.mean:.2f} ({valuedice:hopper-n10-bc.n_seeds} seeds)](docs/results/offline.md)'
    - cells:
        a: PPO, DQN, SAC, TD3 (env reward)
        p: Schulman et al. 2017; Mnih et al. 2015; Haarnoja et al. 2018; Fujimoto et al. 2018
        l: TorchRL's, through `ilrl.rl`
        r: '`recipes/{ppo,dqn,sac,td3}/`'
        h: '[PPO on Doors {doors:ppo.mean:.2f} ({doors:ppo.n_seeds} seeds)](recipes/ppo/README.md)'
