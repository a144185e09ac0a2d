"""AbsorbingSACLoss against torchrl's SACLoss: identical without absorbing states, no entropy term at them."""

import copy

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded
from torchrl.objectives import SACLoss, SoftUpdate, ValueEstimators

from ilrl.envs import ABSORBING, NEXT_ABSORBING
from ilrl.modules import make_actor, make_state_action_value
from ilrl.objectives import AbsorbingSACLoss

SPEC = Bounded(-1.0, 1.0, shape=(2,))
N = 16


def batch(absorbing: bool = False, next_absorbing: bool = False) -> TensorDict:
    g = torch.Generator().manual_seed(0)
    return TensorDict({
        "observation": torch.randn(N, 4, generator=g), "action": torch.rand(N, 2, generator=g) * 2 - 1,
        ABSORBING: torch.full((N, 1), absorbing),
        "next": {"observation": torch.randn(N, 4, generator=g), "reward": torch.randn(N, 1, generator=g),
                 "done": torch.zeros(N, 1, dtype=torch.bool), "terminated": torch.zeros(N, 1, dtype=torch.bool),
                 "absorbing": torch.full((N, 1), next_absorbing)},
    }, [N])


def pair(log_alpha: float | None = None, **kwargs):
    torch.manual_seed(0)
    actor, critic = make_actor(4, SPEC), make_state_action_value(4, 2)
    stock = SACLoss(actor, critic, action_spec=SPEC, alpha_init=0.5, loss_function="l2", **kwargs)
    ours = AbsorbingSACLoss(copy.deepcopy(actor), copy.deepcopy(critic), action_spec=SPEC, alpha_init=0.5,
                            loss_function="l2", **kwargs)
    ours.load_state_dict(stock.state_dict())
    for loss in (stock, ours):
        loss.make_value_estimator(gamma=0.99)
        if log_alpha is not None:
            with torch.no_grad():
                loss.log_alpha.fill_(log_alpha)
    return stock, ours


def outputs(loss, data, seed=1):
    torch.manual_seed(seed)
    out = loss(data.clone())
    grads = torch.autograd.grad(out["loss_actor"] + out["loss_qvalue"] + out["loss_alpha"], list(loss.parameters()),
                                allow_unused=True)
    return out, grads


def test_identical_to_sacloss_when_no_state_is_absorbing():
    stock, ours = pair()
    for (a, ga), (b, gb) in [(outputs(stock, batch()), outputs(ours, batch()))]:
        for key in ("loss_actor", "loss_qvalue", "loss_alpha", "alpha", "entropy"):
            assert torch.equal(a[key], b[key]), key
        for x, y in zip(ga, gb):
            assert (x is None and y is None) or torch.equal(x, y)


def test_no_entropy_term_at_absorbing_states():
    # With every state and next state absorbing, the losses are SACLoss's at α -> 0 (the entropy terms gone).
    stock, _ = pair(log_alpha=-60.0)
    _, ours = pair()
    a, _ = outputs(stock, batch(True, True))
    b, _ = outputs(ours, batch(True, True))
    assert torch.allclose(a["loss_actor"], b["loss_actor"], atol=1e-6)
    assert torch.allclose(a["loss_qvalue"], b["loss_qvalue"], atol=1e-6)
    assert b["loss_alpha"].item() == 0.0  # absorbing states neither raise nor lower α
    plain, _ = outputs(pair()[0], batch(True, True))
    assert not torch.allclose(plain["loss_qvalue"], b["loss_qvalue"])


def test_only_the_next_state_flag_changes_the_critic_target():
    _, ours = pair()
    base, _ = outputs(ours, batch())
    into, _ = outputs(ours, batch(next_absorbing=True))
    assert torch.equal(base["loss_actor"], into["loss_actor"])
    assert not torch.equal(base["loss_qvalue"], into["loss_qvalue"])


def test_works_with_torchrl_value_estimators_and_soft_update():
    _, ours = pair()
    ours.make_value_estimator(ValueEstimators.TD0, gamma=0.9)
    target = SoftUpdate(ours, tau=0.1)
    out = ours(batch(next_absorbing=True))
    (out["loss_actor"] + out["loss_qvalue"]).backward()
    torch.optim.SGD(ours.parameters(), lr=0.1).step()  # the online critic moves away from its target copy
    before = ours.target_qvalue_network_params.clone()
    target.step()
    assert not torch.equal(before.get(("module", "net", "0", "weight")),
                           ours.target_qvalue_network_params.get(("module", "net", "0", "weight")))


def test_missing_or_bad_flags_are_named():
    _, ours = pair()
    data = batch()
    del data[ABSORBING]
    with pytest.raises(KeyError, match="absorbing"):
        ours(data)
    data = batch()
    del data[NEXT_ABSORBING]
    with pytest.raises(KeyError, match="'next', 'absorbing'"):
        ours(data)
    data = batch()
    data[ABSORBING] = torch.zeros(N, 1)
    with pytest.raises(TypeError, match="bool"):
        ours(data)
    ours.set_keys(absorbing="is_absorbing")
    data = batch().rename_key_(ABSORBING, "is_absorbing")
    assert ours(data)["loss_actor"].isfinite()
    with pytest.raises(ValueError, match="value network"):
        AbsorbingSACLoss(make_actor(4, SPEC), make_state_action_value(4, 2), make_state_action_value(4, 2))
