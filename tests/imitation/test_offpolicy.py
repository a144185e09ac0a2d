"""ilrl.imitation.OffPolicySetup: the pieces it builds from a config, with absorbing states on
and off, and what the recipes read from it."""

import pytest
import torch
from omegaconf import OmegaConf
from tensordict import TensorDict

from ilrl.envs.transforms import NEXT_ABSORBING
from ilrl.evaluation import UniformRandomPolicy
from ilrl.imitation import OffPolicySetup


def config(**overrides):
    cfg = {"env": "gym:InvertedPendulum-v5", "seed": 3, "num_envs": 2, "eval_num_envs": 1,
           "max_episode_steps": 50, "absorbing": True, "absorbing_indicator": 10.0, "normalize": False,
           "demos": {"path": None, "n_trajectories": 1}}
    return OmegaConf.create({**cfg, **overrides})


def test_with_absorbing_states_every_piece_carries_the_indicator():
    setup = OffPolicySetup.from_config(config(), expert_batch_size=8)
    assert setup.env.batch_size == torch.Size([2]) and setup.eval_env.batch_size == torch.Size([1])
    assert setup.env.reset()["observation"].shape[-1] == 5 and setup.eval_seed == 1003
    # One absorbing self-loop after each terminated demonstration: the expert set is longer by that many.
    terminated = int(setup.observed["next", "terminated"].sum())
    assert setup.expert.shape[0] == setup.observed.shape[0] + terminated
    assert setup.observed["observation"][:, -1].eq(0).all()
    assert len(setup.expert_buffer) == setup.expert.shape[0] and setup.expert_buffer.sample().shape == (8,)
    assert setup.no_entropy_key() == NEXT_ABSORBING and setup.no_entropy_key(absorbing_entropy=True) is None


def test_without_absorbing_states_the_expert_is_the_observed_set():
    setup = OffPolicySetup.from_config(config(absorbing=False))
    assert setup.absorbing is None and setup.expert is setup.observed
    assert setup.env.reset()["observation"].shape[-1] == 4 and setup.no_entropy_key() is None
    rows = TensorDict({"observation": torch.zeros(3, 4)}, [3])
    assert setup.store(rows) is rows


def test_a_config_without_absorbing_keys_means_absorbing_off():
    cfg = config()
    del cfg["absorbing"], cfg["absorbing_indicator"]
    assert OffPolicySetup.from_config(cfg).absorbing is None


def test_the_absorbing_argument_replaces_the_configs_key():
    """A recipe with absorbing states in one mode only (recipes/valuedice: online) overrides the key."""
    assert OffPolicySetup.from_config(config(), absorbing=False).absorbing is None
    setup = OffPolicySetup.from_config(config(absorbing=False), absorbing=True)
    assert setup.absorbing is not None and setup.env.reset()["observation"].shape[-1] == 5


def test_store_adds_the_absorbing_transition_after_a_termination_only():
    setup = OffPolicySetup.from_config(config())
    steps = setup.env.rollout(60, break_when_any_done=False)[0]  # one env's [T] transitions, random actions
    stored = setup.store(steps)
    assert stored.shape[0] == steps.shape[0] + int(steps["next", "terminated"].sum())
    # ("next", "absorbing") marks the terminating step (its next state is absorbing) and the self-loop.
    assert stored[NEXT_ABSORBING].sum() == 2 * steps["next", "terminated"].sum()


def test_evaluate_normalises_with_the_zoo_only_when_asked_and_the_demos_are_the_zoos():
    setup = OffPolicySetup.from_config(config())
    actor = UniformRandomPolicy(setup.eval_env.action_spec_unbatched)
    assert setup.evaluate(actor, 1)["normalized_return"] is None
    assert setup.evaluate(actor, 1, normalized=True)["expert_return"] == 1000.0  # the zoo's expert
    setup.zoo_demos = False  # demos.path given: no zoo reference returns
    assert setup.evaluate(actor, 1, normalized=True)["normalized_return"] is None


def test_video_env_is_an_eval_env_with_the_same_indicator():
    setup = OffPolicySetup.from_config(config())
    env = setup.video_env(num_envs=1)
    assert env.reset()["observation"].shape == (1, 5)


def test_a_bad_demonstration_request_is_named():
    with pytest.raises(Exception, match="n_trajectories|demos"):
        OffPolicySetup.from_config(config(demos={"path": None, "n_trajectories": -1}))
