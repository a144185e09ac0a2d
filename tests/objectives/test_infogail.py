"""InfoGAIL's posterior loss and mutual-information bonus: closed forms, sign, contract, learning."""

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torchrl.data import Categorical
from torchrl.envs import TransformedEnv

from ilrl.envs import DoorsEnv
from ilrl.envs.transforms import LatentCodeTransform
from ilrl.modules import make_posterior
from ilrl.objectives import InfoGAILPosteriorLoss
from ilrl.objectives.training import optimizer_step
from ilrl.rewards import MutualInformationBonus


class FixedPosterior(torch.nn.Module):
    """Q's output is the observation itself: hand-set logits / means."""

    def forward(self, observation, action):
        return observation


def fixed(kind="categorical"):
    out_key = "posterior_logits" if kind == "categorical" else "posterior_loc"
    module = TensorDictModule(FixedPosterior(), ["observation", "action"], [out_key])
    module.latent_kind = kind
    return module


def test_categorical_loss_is_the_cross_entropy_by_hand():
    logits = torch.tensor([[2.0, 0.0, -1.0], [0.0, 0.0, 0.0]])
    code = torch.tensor([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    batch = TensorDict({"observation": logits, "action": torch.zeros(2, 1), "latent_code": code}, [2])
    out = InfoGAILPosteriorLoss(fixed())(batch)
    log_z = math.log(math.exp(2) + 1 + math.exp(-1))
    expected = ((log_z - 2.0) + math.log(3)) / 2
    assert out["loss_posterior"].item() == pytest.approx(expected, rel=1e-6)
    assert out["posterior_accuracy"].item() == 0.5  # row 2's argmax (0) is not its code (2)
    assert out["mutual_information"].item() == pytest.approx(math.log(3) - expected, rel=1e-6)


def test_continuous_loss_is_the_unit_gaussian_negative_log_density():
    loc = torch.tensor([[0.5, -1.0]])
    code = torch.tensor([[1.5, 1.0]])
    batch = TensorDict({"observation": loc, "action": torch.zeros(1, 1), "latent_code": code}, [1])
    out = InfoGAILPosteriorLoss(fixed("continuous"))(batch)
    assert out["loss_posterior"].item() == pytest.approx(0.5 * (1.0 + 4.0) + math.log(2 * math.pi), rel=1e-6)
    assert out["posterior_mse"].item() == pytest.approx(5.0)


def test_contract_keys_no_grad_and_set_keys():
    q = make_posterior(4, Categorical(3), latent_dim=2)
    loss = InfoGAILPosteriorLoss(q)
    batch = TensorDict({"observation": torch.randn(8, 4), "action": torch.randint(3, (8,)),
                        "code": torch.eye(2)[torch.randint(2, (8,))]}, [8])
    loss.set_keys(latent_code="code")
    out = loss(batch)
    assert out["loss_posterior"].requires_grad and not out["posterior_accuracy"].requires_grad
    with torch.no_grad():
        assert not loss(batch)["loss_posterior"].requires_grad
    assert not any(isinstance(v, torch.device) for v in vars(loss).values())
    with pytest.raises(ValueError, match="kind"):
        InfoGAILPosteriorLoss(TensorDictModule(FixedPosterior(), ["observation", "action"], ["x"]))


def test_bonus_sign_rewards_the_code_the_posterior_recognises():
    """λ log Q(c|s,a): 0 when Q is sure of the true code, negative otherwise, more so when Q is sure of another."""
    logits = torch.tensor([[20.0, 0.0], [0.0, 0.0], [0.0, 20.0]])
    code = torch.tensor([[1.0, 0.0]]).expand(3, 2)
    batch = TensorDict({"observation": logits, "action": torch.zeros(3, 1), "latent_code": code,
                        "next": {"reward": torch.ones(3, 1)}}, [3])
    bonus = MutualInformationBonus(fixed(), coef=0.5)
    reward = bonus(batch)["next", "reward"].squeeze(-1)
    assert reward[0].item() == pytest.approx(1.0, abs=1e-6)
    assert reward[1].item() == pytest.approx(1.0 - 0.5 * math.log(2), rel=1e-6)
    assert reward[0] > reward[1] > reward[2]


def test_bonus_as_env_transform_adds_to_the_env_reward():
    q = make_posterior(225, DoorsEnv(1).action_spec_unbatched, latent_dim=3)
    env = TransformedEnv(DoorsEnv(3), LatentCodeTransform(3, seed=0))
    plain = env.rollout(5, break_when_any_done=False)
    env.append_transform(MutualInformationBonus(q, coef=2.0))
    torch.manual_seed(0)
    env.base_env.set_seed(0)
    with_bonus = env.rollout(5, break_when_any_done=False)
    expected = 2.0 * InfoGAILPosteriorLoss(q).log_prob(with_bonus).detach().unsqueeze(-1)
    env_reward = with_bonus["next", "reward"] - expected
    assert env_reward.shape == plain["next", "reward"].shape
    assert (with_bonus["next", "reward"] < env_reward + 1e-6).all()  # the bonus is <= 0


def test_posterior_learns_to_identify_codes_when_codes_determine_actions():
    """Toy task: the action is the code's index (plus a random state): Q must reach ~100%."""
    torch.manual_seed(0)
    q = make_posterior(3, Categorical(4), latent_dim=4, hidden_sizes=(32,))
    loss = InfoGAILPosteriorLoss(q)
    optimizer = torch.optim.Adam(loss.parameters(), lr=1e-2)
    for _ in range(300):
        index = torch.randint(4, (128,))
        batch = TensorDict({"observation": torch.randn(128, 3), "action": index, "latent_code": torch.eye(4)[index]}, [128])
        stats = optimizer_step(loss(batch), optimizer)
    assert stats["posterior_accuracy"] > 0.98
    assert stats["mutual_information"] > 0.9 * math.log(4)


def test_centered_bonus_is_zero_when_the_posterior_knows_nothing():
    batch = TensorDict({"observation": torch.zeros(2, 4), "action": torch.zeros(2, 1),
                        "latent_code": torch.eye(4)[[0, 3]], "next": {"reward": torch.ones(2, 1)}}, [2])
    assert torch.allclose(MutualInformationBonus(fixed(), coef=0.7, centered=True)(batch)["next", "reward"],
                          torch.ones(2, 1))
    with pytest.raises(ValueError, match="categorical"):
        MutualInformationBonus(fixed("continuous"), centered=True)


def test_a_posterior_reads_only_the_features_asked():
    """``posterior.features``: Q(c | s) of a flat observation reads those indices alone (the car's
    position on the racetrack); a change in any other feature leaves its logits as they are."""
    from ilrl.builders import build_posterior
    from ilrl.envs import make_env

    env = make_env("lane")
    width = env.observation_spec["observation"].shape[-1]
    posterior = build_posterior({"input": "state", "hidden_sizes": [8], "activation": "tanh", "features": [0]}, env, 2)
    observation = torch.randn(5, width)
    changed = observation.clone()
    changed[:, 1:] += 1.0
    logits = [posterior(TensorDict({"observation": obs}, [5]))["posterior_logits"] for obs in (observation, changed)]
    torch.testing.assert_close(logits[0], logits[1])
    with pytest.raises(ValueError, match="features"):
        build_posterior({"input": "state", "hidden_sizes": [8], "activation": "tanh", "features": [width]}, env, 2)
    with pytest.raises(ValueError, match="features"):
        build_posterior({"input": "state", "hidden_sizes": [8], "activation": "tanh", "features": [0]}, DoorsEnv(), 3)


def test_a_posterior_can_read_its_features_squashed():
    """``posterior.squash``: Q reads tanh(squash · x) of its features, so two observations on the
    same side of 0, far from it, give (nearly) the same logits, and the two sides differ."""
    from ilrl.builders import build_posterior
    from ilrl.envs import make_env

    env = make_env("lane")
    width = env.observation_spec["observation"].shape[-1]
    config = {"input": "state", "hidden_sizes": [8], "activation": "tanh", "features": [0], "squash": 50.0}
    posterior = build_posterior(dict(config), env, 2)

    def logits(x0):
        observation = torch.zeros(1, width)
        observation[0, 0] = x0
        return posterior(TensorDict({"observation": observation}, [1]))["posterior_logits"]

    torch.testing.assert_close(logits(1.0), logits(2.0))
    assert not torch.allclose(logits(1.0), logits(-1.0))
    with pytest.raises(ValueError, match="squash"):
        build_posterior({**config, "squash": -1.0}, env, 2)
    with pytest.raises(ValueError, match="set features"):
        build_posterior({k: v for k, v in config.items() if k != "features"}, env, 2)
