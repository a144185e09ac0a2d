"""Reward forms: closed forms, signs/shapes, clipping, stability, registry."""

import math

import pytest
import torch

from ilrl.objectives import functional as Fn
from ilrl.rewards import (
    REWARDS,
    airl_reward,
    ap_reward,
    fairl_reward,
    gail_reward,
    log_d_reward,
    reward_function,
)

Z = torch.linspace(-20, 20, 4001, dtype=torch.float64)


def test_closed_forms_in_terms_of_d():
    z = torch.tensor([-3.0, -0.5, 0.0, 0.7, 4.0], dtype=torch.float64)
    d = torch.sigmoid(z)
    assert torch.allclose(gail_reward(z), -torch.log(1 - d))
    assert torch.allclose(airl_reward(z), torch.log(d) - torch.log(1 - d))
    assert torch.allclose(log_d_reward(z), torch.log(d))
    ratio = d / (1 - d)  # e^z, the density ratio at the optimal discriminator
    assert torch.allclose(fairl_reward(z), -ratio * torch.log(ratio))
    assert gail_reward(torch.zeros(())).item() == pytest.approx(math.log(2))
    assert log_d_reward(torch.zeros(())).item() == pytest.approx(-math.log(2))
    # RIL-Co's code rewards ℓ(-z) with the classifier's own loss: the logistic one is GAIL's reward
    assert torch.allclose(Fn.margin_loss(-z, "logistic"), gail_reward(z))
    normalized = torch.log(1 - d) / (torch.log(1 - d) + torch.log(d))
    assert torch.allclose(ap_reward(z), 0.5 * normalized + 0.5 * d)
    assert ap_reward(torch.zeros(())).item() == 0.5


@pytest.mark.parametrize("name", ["gail", "airl", "log_d", "ap"])
def test_monotone_rewards_increase_with_the_logit(name):
    r = REWARDS[name](Z)
    assert (r.diff() > 0).all()


def test_signs():
    assert (gail_reward(Z) > 0).all()  # survival bonus
    assert (log_d_reward(Z) < 0).all()  # per-step cost
    assert (airl_reward(Z).sign() == Z.sign()).all()
    assert ((ap_reward(Z) > 0) & (ap_reward(Z) < 1)).all()  # a bounded survival bonus
    assert torch.allclose(ap_reward(Z) + ap_reward(-Z), torch.ones_like(Z))  # the AP loss is symmetric


def test_fairl_shape_is_not_monotone():
    r = fairl_reward(Z)
    peak = Z[r.argmax()].item()
    assert peak == pytest.approx(-1.0, abs=1e-2)
    assert r.max().item() == pytest.approx(math.exp(-1), rel=1e-6)
    assert (r[Z < -1].diff() > 0).all() and (r[Z > -1].diff() < 0).all()
    assert (r[Z < 0] > 0).all() and (r[Z > 0] < 0).all() and fairl_reward(torch.zeros(())).item() == 0.0
    assert fairl_reward(torch.tensor(-60.0, dtype=torch.float64)).item() == pytest.approx(60 * math.exp(-60))


def test_clip():
    z = torch.tensor([-5.0, 0.0, 5.0])
    assert torch.equal(airl_reward(z, clip=(-1.0, 2.0)), torch.tensor([-1.0, 0.0, 2.0]))
    assert torch.equal(airl_reward(z, clip=(None, 2.0)), torch.tensor([-5.0, 0.0, 2.0]))
    assert gail_reward(z, clip=(None, 1.0)).max().item() == 1.0
    with pytest.raises(ValueError, match="low must be"):
        airl_reward(z, clip=(1.0, 0.0))


def test_stable_at_large_logits():
    z = torch.tensor([-100.0, 100.0])
    for name in ("gail", "airl", "log_d", "ap"):
        assert torch.isfinite(REWARDS[name](z)).all(), name
    assert gail_reward(z)[1].item() == pytest.approx(100.0) and log_d_reward(z)[0].item() == pytest.approx(
        -100.0
    )
    # FAIRL's e^z overflows float32 above z ≈ 88; clipping keeps it finite
    assert torch.isfinite(fairl_reward(z[:1])).all()
    assert torch.isinf(fairl_reward(z[1:])).all()
    clipped = fairl_reward(z, clip=(-10.0, 10.0))
    assert clipped[1].item() == -10.0 and 0 < clipped[0].item() < 1e-40


def test_airl_reward_does_not_alias_its_input():
    z = torch.zeros(3)
    airl_reward(z).add_(1.0)
    assert torch.equal(z, torch.zeros(3))


def test_registry():
    assert set(REWARDS) == {"gail", "airl", "log_d", "fairl", "ap"}
    assert reward_function("fairl") is fairl_reward
    custom = lambda z: 2 * z  # noqa: E731
    assert reward_function(custom) is custom
    with pytest.raises(ValueError, match="reward must be one of"):
        reward_function("wail")
