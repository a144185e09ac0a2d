"""The adversarial loop's pieces: the discriminator's policy replay buffer, reward augmentation,
the posterior trainer and BC warm-start codes."""

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule

from ilrl.imitation.adversarial import DiscriminatorTrainer, PosteriorTrainer
from ilrl.modules import make_discriminator, make_posterior
from ilrl.objectives import DiscriminatorLoss, InfoGAILPosteriorLoss
from ilrl.rewards import DiscriminatorReward


def transitions(n, offset=0.0):
    return TensorDict({"observation": torch.full((n, 2), offset), "action": torch.zeros(n, 1)}, [n])


def test_policy_buffer_keeps_past_batches_for_the_discriminator():
    disc = make_discriminator(2, 1)
    loss = DiscriminatorLoss(disc)
    trainer = DiscriminatorTrainer(loss, torch.optim.SGD(loss.parameters(), lr=0.0), transitions(8), batch_size=64,
                                   policy_buffer_size=100)
    trainer.observe(transitions(50, offset=1.0))
    trainer.observe(transitions(30, offset=2.0))
    sampled = trainer.history.sample()["observation"][:, 0]
    assert len(trainer.history) == 80 and set(sampled.unique().tolist()) <= {1.0, 2.0}
    assert (sampled == 1.0).any()  # the older batch is still sampled
    trainer.observe(transitions(40, offset=3.0))  # over capacity: the oldest rows go first
    assert len(trainer.history) == 100
    assert (trainer.history[:]["observation"][:, 0] == 1.0).sum() == 30
    assert "loss_discriminator" in trainer.step()


def test_without_buffer_the_latest_batch_is_used():
    disc = make_discriminator(2, 1)
    loss = DiscriminatorLoss(disc)
    trainer = DiscriminatorTrainer(loss, torch.optim.SGD(loss.parameters(), lr=0.0), transitions(8), batch_size=16)
    trainer.step(transitions(10, offset=5.0).reshape(2, 5))
    assert trainer.history is None and (trainer._latest["observation"] == 5.0).all()


def test_steps_without_diagnostics_report_the_loss_terms_only():
    loss = DiscriminatorLoss(make_discriminator(2, 1), gradient_penalty=1.0)
    trainer = DiscriminatorTrainer(loss, torch.optim.SGD(loss.parameters(), lr=0.0), transitions(8), batch_size=16)
    trainer.observe(transitions(10, offset=1.0))
    assert set(trainer.step(diagnostics=False)) == {"loss_discriminator", "loss_gradient_penalty"}
    assert loss.diagnostics  # restored for the next caller
    assert {"expert_accuracy", "gradient_norm"} <= set(trainer.step())


def test_reward_augmentation_adds_eta_times_the_env_reward():
    disc = TensorDictModule(lambda obs: torch.zeros(obs.shape[0], 1), ["observation"], ["logits"])
    batch = TensorDict({"observation": torch.zeros(3, 2), "next": {"reward": torch.tensor([[1.0], [2.0], [-1.0]])}}, [3])
    out = DiscriminatorReward(disc, reward="airl", env_reward_coef=0.5)(batch)
    assert torch.allclose(out["next", "reward"], torch.tensor([[0.5], [1.0], [-0.5]]))
    assert torch.equal(out["next", "env_reward"], torch.tensor([[1.0], [2.0], [-1.0]]))
    with pytest.raises(ValueError, match="env_reward_key"):
        DiscriminatorReward(disc, env_reward_coef=0.5, env_reward_key=None)


def test_posterior_trainer_steps_on_the_fresh_batch():
    torch.manual_seed(0)
    q = make_posterior(2, 3, latent_dim=2)
    loss = InfoGAILPosteriorLoss(q)
    trainer = PosteriorTrainer(loss, torch.optim.Adam(loss.parameters(), lr=1e-2), batch_size=32, updates=50)
    code = torch.eye(2)[torch.randint(2, (4, 16))]
    batch = TensorDict({"observation": code * 3.0, "action": torch.randn(4, 16, 3), "latent_code": code}, [4, 16])
    assert trainer.step(batch)["posterior_accuracy"] == 1.0


def test_bc_warm_start_codes_are_constant_per_demonstration():
    from ilrl.envs import make_env
    from ilrl.experts import expert_demonstrations
    from ilrl.imitation.adversarial import ImitationSetup

    demos = expert_demonstrations("doors-multimodal")
    setup = ImitationSetup(demos, None, demos[:], make_env("doors-multimodal", num_envs=2),
                           make_env("doors-multimodal", num_envs=2))
    assert setup.bc_demonstrations() is demos  # no code: the demonstrations as they are
    setup.add_latent(3, seed=0)
    coded = setup.bc_demonstrations()[:]
    codes = coded["latent_code"].argmax(-1)
    for episode in coded["episode"].unique():
        assert codes[coded["episode"] == episode].unique().numel() == 1
    assert codes.unique().numel() == 3 and "latent_code" not in demos[:].keys()


def test_ppo_anneal_lr_falls_linearly_to_zero_and_resumes():
    from torchrl.collectors import Collector

    from ilrl.envs import DoorsEnv
    from ilrl.modules import make_actor, make_value
    from ilrl.rl.ppo import PPOUpdater

    env = DoorsEnv(4)
    actor, critic = make_actor(225, env.action_spec_unbatched), make_value(225)
    ppo = PPOUpdater(actor, critic, epochs=1, minibatch_size=64, lr=1e-3, anneal_lr=True, total_updates=4)
    batch = next(iter(Collector(env, actor, frames_per_batch=64, total_frames=-1, auto_register_policy_transforms=False)))
    lrs = []
    for _ in range(4):
        ppo.update(batch.clone())
        lrs.append(ppo.optimizer.param_groups[0]["lr"])
    assert lrs == pytest.approx([7.5e-4, 5e-4, 2.5e-4, 0.0])
    again = PPOUpdater(actor, critic, lr=1e-3, anneal_lr=True, total_updates=4)
    again.load_state_dict(ppo.state_dict())
    assert again.optimizer.param_groups[0]["lr"] == 0.0
    with pytest.raises(ValueError, match="total_updates"):
        PPOUpdater(actor, critic, anneal_lr=True)


def test_ppo_critic_only_update_leaves_the_policy_and_trains_the_critic():
    from torchrl.collectors import Collector

    from ilrl.envs import DoorsEnv
    from ilrl.modules import make_actor, make_value
    from ilrl.rl.ppo import PPOUpdater

    env = DoorsEnv(4)
    actor, critic = make_actor(225, env.action_spec_unbatched), make_value(225)
    ppo = PPOUpdater(actor, critic, epochs=2, minibatch_size=32, lr=1e-2)
    batch = next(iter(Collector(env, actor, frames_per_batch=64, total_frames=-1, auto_register_policy_transforms=False)))
    policy_before = [p.detach().clone() for p in actor.parameters()]
    critic_before = [p.detach().clone() for p in critic.parameters()]
    stats = ppo.update(batch.clone(), critic_only=True)
    assert all(torch.equal(a, b) for a, b in zip(policy_before, actor.parameters()))
    assert any(not torch.equal(a, b) for a, b in zip(critic_before, critic.parameters()))
    assert "loss_critic" in stats and "loss_objective" not in stats
    ppo.update(batch.clone())  # then both train
    assert any(not torch.equal(a, b) for a, b in zip(policy_before, actor.parameters()))


def test_bc_warm_start_batch_size_reaches_the_clone(tmp_path, component_state):
    """One iteration that trains PPO's critic alone: the saved actor is the warm start's own, and
    ``bc_warm_start.batch_size`` decides it (same seed, same updates, other batches)."""
    from ilrl.recipes import run_recipe

    one_iteration = ["total_frames=2048", "frames_per_batch=2048", "num_envs=64", "eval_every=1",
                     "bc_warm_start.updates=5", "bc_warm_start.critic_iterations=1", "progress=false", "logger=none"]
    actors = {}
    for name, size in (("a", 8), ("b", 8), ("c", 64)):
        run_recipe("gail_ppo", [*one_iteration, f"bc_warm_start.batch_size={size}", f"run_dir={tmp_path / name}"])
        actors[name] = component_state(tmp_path / name, "actor")
    assert all(torch.equal(actors["a"][k], actors["b"][k]) for k in actors["a"])
    assert any(not torch.equal(actors["a"][k], actors["c"][k]) for k in actors["a"])


def test_discriminator_trainer_rejects_bad_input():
    loss = DiscriminatorLoss(make_discriminator(2, 1))
    optimizer = torch.optim.SGD(loss.parameters(), lr=0.0)
    with pytest.raises(ValueError, match="batch_size"):
        DiscriminatorTrainer(loss, optimizer, transitions(8), batch_size=0)
    with pytest.raises(TypeError, match="expert"):
        DiscriminatorTrainer(loss, optimizer, transitions(8).reshape(2, 4), batch_size=4)
    with pytest.raises(RuntimeError, match="observe"):
        DiscriminatorTrainer(loss, optimizer, transitions(8), batch_size=4).step()


def test_iteration_metrics_and_eval_curves_name_what_a_recipe_logs():
    from ilrl.imitation.adversarial import eval_curves, iteration_metrics

    done = torch.tensor([[False, True, False, True]]).unsqueeze(-1)
    batch = TensorDict({"scale": torch.full((1, 4, 1), 0.5),
                        "next": {"done": done, "env_reward": torch.tensor([[1.0, 2.0, 3.0, 5.0]]).unsqueeze(-1)}},
                       [1, 4])
    metrics = iteration_metrics({"loss_critic": 1.0, "kl_approx": 0.1}, batch,
                                {"loss_discriminator": 0.7, "expert_accuracy": 0.9}, {"posterior_accuracy": 1.0})
    assert metrics == {"loss/loss_critic": 1.0, "train/ppo_kl_approx": 0.1, "train/policy_scale_mean": 0.5,
                       "loss/loss_discriminator": 0.7, "train/expert_accuracy": 0.9,
                       "train/posterior_accuracy": 1.0, "train/env_return_mean": 5.5}
    with pytest.raises(KeyError, match="env_reward"):
        iteration_metrics({}, batch.exclude(("next", "env_reward")))
    assert eval_curves({"return_mean": 1.0, "mode_accuracy": None, "returns": [1.0]}) == {"eval/return_mean": 1.0}
    with pytest.raises(TypeError, match="mapping"):
        eval_curves([1.0])


def test_env_options_reach_the_training_and_the_eval_env():
    """``env_options`` go to both envs, ``eval_env_options`` over them to the eval env only, and
    null values are left out (so one config serves envs that do not take a key)."""
    from omegaconf import OmegaConf

    from ilrl.imitation.adversarial import ImitationSetup, env_keywords
    from ilrl.recipes import compose_config

    assert env_keywords(None) == {}
    assert env_keywords(OmegaConf.create({"starts": None, "max_episode_steps": 7})) == {"max_episode_steps": 7}
    cfg = compose_config("gail_ppo", ["env=gym:Pendulum-v1", "demos.n_transitions=null", "demos.n_trajectories=2",
                                      "env_options.max_episode_steps=7", "eval_env_options.max_episode_steps=5",
                                      "num_envs=2", "eval_num_envs=2"])
    setup = ImitationSetup.from_config(cfg)
    for env, steps in ((setup.env, 7), (setup.eval_env, 5)):
        rollout = env.rollout(20, break_when_any_done=True)
        assert rollout.shape[-1] == steps and rollout["next", "truncated"][:, -1].all()
