"""SACUpdater's direct path computes what torchrl's SACLoss computes (``SACUpdater(direct=False)``):
same losses, gradients and updates (same seed), and it falls back to SACLoss for layouts or batches
it does not handle. The Polyak target update's fast path (ForeachSoftUpdate) moves the targets as
SoftUpdate.step() does, for SAC and TD3."""

from __future__ import annotations

import warnings

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torchrl.data import Bounded
from torchrl.modules import MLP, ValueOperator

from ilrl.fast.sac import DirectSACLoss
from ilrl.modules import make_actor, make_state_action_value
from ilrl.rl import SACUpdater

OBS, ACT, N = 5, 3, 64

warnings.filterwarnings("ignore", message="The name target_")


def batch(seed: int = 0, n: int = N, low: float = -1.0, high: float = 1.0) -> TensorDict:
    gen = torch.Generator().manual_seed(seed)
    terminated = torch.rand(n, 1, generator=gen) < 0.3
    return TensorDict(
        {
            "observation": torch.randn(n, OBS, generator=gen),
            "action": low + (high - low) * torch.rand(n, ACT, generator=gen),
            "next": {
                "observation": torch.randn(n, OBS, generator=gen),
                "reward": torch.randn(n, 1, generator=gen),
                "done": terminated.clone(),
                "terminated": terminated,
            },
        },
        [n],
    )


def updater(direct: bool, distribution: str = "tanh_normal", low: float = -1.0, high: float = 1.0, **kwargs):
    torch.manual_seed(0)
    spec = Bounded(low, high, shape=(ACT,))
    actor = make_actor(OBS, spec, hidden_sizes=(32, 32), activation="relu", distribution=distribution)
    qvalue = make_state_action_value(OBS, ACT, hidden_sizes=(32, 32))
    return SACUpdater(actor, qvalue, action_spec=spec, direct=direct, **kwargs)


def assert_close_states(a: dict, b: dict, **tol):
    assert a.keys() == b.keys()
    for key in b:
        torch.testing.assert_close(a[key], b[key], msg=key, **tol)


@pytest.mark.parametrize("low, high", [(-1.0, 1.0), (-2.0, 0.5)])
def test_direct_losses_and_gradients_equal_sacloss(low, high, distribution="tanh_normal"):
    direct, reference = updater(True, distribution, low, high), updater(False, distribution, low, high)
    assert direct.direct is not None and reference.direct is None
    reference.loss.load_state_dict(direct.loss.state_dict())
    data = batch(low=low, high=high)
    torch.manual_seed(7)
    ours = direct.losses(data.clone())
    torch.manual_seed(7)
    theirs = reference.loss(data.clone())
    assert set(ours.keys()) == set(theirs.keys())
    for key in theirs.keys():
        torch.testing.assert_close(ours[key], theirs[key], rtol=1e-5, atol=1e-6)
    for updater_, out in ((direct, ours), (reference, theirs)):
        updater_.loss.zero_grad(set_to_none=True)
        (out["loss_actor"] + out["loss_qvalue"] + out["loss_alpha"]).backward()
    for (name, p), (_, q) in zip(direct.loss.named_parameters(), reference.loss.named_parameters()):
        assert (p.grad is None) == (q.grad is None), name
        if p.grad is not None:
            torch.testing.assert_close(p.grad, q.grad, rtol=1e-4, atol=1e-6, msg=name)


def test_a_normal_actor_fails_as_in_sacloss():
    """torchrl's SACLoss needs a per-sample log-probability (TanhNormal sums over the action); a
    plain Normal actor's per-dimension one fails there, and fails the same way here."""
    for direct in (True, False):
        with pytest.raises(RuntimeError, match="size of tensor"):
            updater(direct, "normal").losses(batch())


def test_direct_writes_the_priority_like_sacloss():
    direct, reference = updater(True), updater(False)
    reference.loss.load_state_dict(direct.loss.state_dict())
    a, b = batch(), batch()
    torch.manual_seed(1)
    direct.losses(a)
    torch.manual_seed(1)
    reference.loss(b)
    torch.testing.assert_close(a["td_error"], b["td_error"], rtol=1e-5, atol=1e-6)


def test_direct_updates_follow_sacloss_updates():
    direct, reference = updater(True), updater(False)
    reference.loss.load_state_dict(direct.loss.state_dict())
    for step in range(5):
        data = batch(seed=step)
        torch.manual_seed(100 + step)
        stats = direct.update(data.clone())
        torch.manual_seed(100 + step)
        expected = reference.update(data.clone())
        assert stats.keys() == expected.keys()
        for key in expected:
            assert stats[key] == pytest.approx(expected[key], rel=1e-4, abs=1e-5), key
    assert_close_states(direct.loss.state_dict(), reference.loss.state_dict(), rtol=1e-4, atol=1e-5)
    # the Polyak targets moved, and identically
    assert not torch.equal(
        direct.loss.target_qvalue_network_params.get(("module", "net", "0", "weight")),
        direct.loss.qvalue_network_params.get(("module", "net", "0", "weight")),
    )


def test_state_dict_round_trip_keeps_the_direct_path_in_step():
    first = updater(True)
    for step in range(2):
        first.update(batch(seed=step))
    second = updater(True)
    second.load_state_dict(first.state_dict())
    data = batch(seed=9)
    torch.manual_seed(3)
    a = first.update(data.clone())
    torch.manual_seed(3)
    b = second.update(data.clone())
    assert a == pytest.approx(b)


def test_batches_with_priority_weights_fall_back_to_sacloss():
    sac = updater(True)
    data = batch()
    assert sac.direct.applies_to(data)
    data.set("priority_weight", torch.ones(N))
    assert not sac.direct.applies_to(data)
    sac.update(data)  # SACLoss handles the weights


def test_unknown_critic_layout_falls_back_to_sacloss():
    torch.manual_seed(0)
    spec = Bounded(-1.0, 1.0, shape=(ACT,))
    actor = make_actor(OBS, spec, hidden_sizes=(16,), activation="relu", distribution="tanh_normal")

    class Critic(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.net = MLP(in_features=OBS + ACT, out_features=1, num_cells=[16])

        def forward(self, observation, action):
            return self.net(torch.cat([observation, action], -1))

    qvalue = ValueOperator(Critic(), in_keys=["observation", "action"])
    sac = SACUpdater(actor, qvalue, action_spec=spec)
    assert sac.direct is None
    sac.update(batch())


def test_actor_with_a_wrapped_parameter_module_falls_back():
    torch.manual_seed(0)
    spec = Bounded(-1.0, 1.0, shape=(ACT,))
    actor = make_actor(OBS, spec, hidden_sizes=(16,), activation="relu", distribution="tanh_normal")
    params = actor.module[0]
    params.register_forward_hook(lambda *args: None)
    sac = SACUpdater(actor, make_state_action_value(OBS, ACT, hidden_sizes=(16,)), action_spec=spec)
    assert sac.direct is None
    assert DirectSACLoss.build(sac.loss) is None
    assert isinstance(params, TensorDictModule)


def test_unit_tanh_normal_rsample_is_torchrl_tanh_normal_bitwise():
    from torchrl.modules import TanhNormal

    from ilrl.fast.direct import unit_tanh_normal_rsample

    loc = (3 * torch.randn(50, ACT)).requires_grad_(True)
    scale = (torch.rand(50, ACT) + 0.05).requires_grad_(True)
    torch.manual_seed(5)
    a, lp = TanhNormal(loc, scale, low=-torch.ones(ACT), high=torch.ones(ACT)).rsample_and_log_prob()
    grads = torch.autograd.grad((a.sum() + lp.sum()), [loc, scale])
    torch.manual_seed(5)
    b, lq = unit_tanh_normal_rsample(loc, scale)
    ours = torch.autograd.grad((b.sum() + lq.sum()), [loc, scale])
    assert torch.equal(a, b) and torch.equal(lp, lq)
    assert all(torch.equal(g, h) for g, h in zip(grads, ours))


def test_rsample_log_prob_alone_is_the_rsample_log_prob():
    from ilrl.fast.direct import unit_tanh_normal_rsample, unit_tanh_normal_rsample_log_prob

    loc = (3 * torch.randn(50, ACT)).requires_grad_(True)
    scale = (torch.rand(50, ACT) + 0.05).requires_grad_(True)
    torch.manual_seed(5)
    full = unit_tanh_normal_rsample(loc, scale)[1]
    after_full = torch.rand(3)
    torch.manual_seed(5)
    alone = unit_tanh_normal_rsample_log_prob(loc, scale)
    assert torch.equal(full, alone) and torch.equal(torch.rand(3), after_full)  # the same draw
    assert all(torch.equal(g, h) for g, h in zip(torch.autograd.grad(full.sum(), [loc, scale]),
                                                 torch.autograd.grad(alone.sum(), [loc, scale])))


@pytest.mark.parametrize("kind", ["sac", "td3"])
def test_target_step_is_softupdate_step(kind):
    """ForeachSoftUpdate (direct=True) moves the targets as SoftUpdate.step() (direct=False) does, bitwise."""
    from ilrl.fast.targets import ForeachSoftUpdate
    from ilrl.modules import make_deterministic_actor
    from ilrl.rl import TD3Updater

    def build(direct):
        torch.manual_seed(0)
        spec = Bounded(-1.0, 1.0, shape=(ACT,))
        qvalue = make_state_action_value(OBS, ACT, hidden_sizes=(16,))
        if kind == "sac":
            actor = make_actor(OBS, spec, hidden_sizes=(16,), activation="relu", distribution="tanh_normal")
            return SACUpdater(actor, qvalue, action_spec=spec, direct=direct)
        return TD3Updater(make_deterministic_actor(OBS, spec, hidden_sizes=(16,)), qvalue, action_spec=spec,
                          direct=direct)

    ours, reference = build(True), build(False)
    assert isinstance(ours.foreach_target, ForeachSoftUpdate) and reference.foreach_target is None
    with torch.no_grad():
        for p in ours.loss.parameters():
            p.add_(torch.randn_like(p))
    reference.loss.load_state_dict(ours.loss.state_dict())
    start = {k: v.clone() for k, v in ours.loss.state_dict().items() if k.startswith("target_")}
    assert start
    for _ in range(3):
        ours._target_step()
        reference._target_step()
    assert_close_states(ours.loss.state_dict(), reference.loss.state_dict(), rtol=0, atol=0)
    after = ours.loss.state_dict()
    assert any(not torch.equal(after[k], v) for k, v in start.items())  # the targets moved


def test_td3_updates_follow_the_stock_path_bitwise():
    """TD3Updater's only fast path is the target update: its updates equal direct=False's, bitwise."""
    from ilrl.modules import make_deterministic_actor
    from ilrl.rl import TD3Updater

    def build(direct):
        torch.manual_seed(0)
        spec = Bounded(-1.0, 1.0, shape=(ACT,))
        return TD3Updater(make_deterministic_actor(OBS, spec, hidden_sizes=(16,)),
                          make_state_action_value(OBS, ACT, hidden_sizes=(16,)), action_spec=spec, direct=direct)

    ours, reference = build(True), build(False)
    for step in range(4):
        data = batch(seed=step)
        torch.manual_seed(10 + step)
        stats = ours.update(data.clone())
        torch.manual_seed(10 + step)
        assert stats == reference.update(data.clone())
    assert_close_states(ours.loss.state_dict(), reference.loss.state_dict(), rtol=0, atol=0)


def test_a_value_estimator_set_later_falls_back_to_sacloss():
    from torchrl.objectives import ValueEstimators

    sac = updater(True)
    assert sac.direct.applies_to(batch())
    sac.loss.make_value_estimator(ValueEstimators.TDLambda, gamma=0.9, lmbda=0.5)
    assert not sac.direct.applies_to(batch())


def critic_loss(sac: SACUpdater, data: TensorDict, log_alpha: float) -> float:
    with torch.no_grad():
        sac.loss.log_alpha.fill_(log_alpha)
    torch.manual_seed(1)  # the target's next actions: the same draw for every temperature
    return sac.losses(data.clone())["loss_qvalue"].item()


def test_no_entropy_key_drops_the_bonus_where_the_next_state_is_absorbing():
    sac = updater(True, no_entropy_key=("next", "absorbing"))
    data = batch()
    data["next", "absorbing"] = torch.ones(N, 1, dtype=torch.bool)
    # Every next state absorbing: the target is r + γ min Q', whatever the temperature.
    assert critic_loss(sac, data, 0.0) == pytest.approx(critic_loss(sac, data, 3.0), abs=1e-6)
    data["next", "absorbing"] = torch.zeros(N, 1, dtype=torch.bool)
    # None absorbing: the usual soft target, which the temperature moves, and exactly SACLoss's.
    assert critic_loss(sac, data, 0.0) != pytest.approx(critic_loss(sac, data, 3.0), abs=1e-3)
    plain = updater(True)
    assert critic_loss(sac, data, 0.5) == pytest.approx(critic_loss(plain, data, 0.5), abs=1e-6)


def test_no_entropy_key_needs_the_key_and_the_direct_path():
    with pytest.raises(ValueError, match="direct path"):
        updater(False, no_entropy_key=("next", "absorbing"))
    with pytest.raises(KeyError, match="absorbing"):
        updater(True, no_entropy_key=("next", "absorbing")).losses(batch())


def absorbing_batch() -> TensorDict:
    data = batch()
    for key in ("observation", ("next", "observation")):
        data[key][:, -1] = 0.0
    data["next", "observation"][::4, -1] = 10.0  # a quarter of the transitions lead into it
    data["observation"][::8, -1] = 10.0
    return data


def test_direct_path_equals_sacloss_with_an_absorbing_critic():
    def make(direct):
        torch.manual_seed(0)
        spec = Bounded(-1.0, 1.0, shape=(ACT,))
        actor = make_actor(OBS, spec, hidden_sizes=(32, 32), activation="relu")
        qvalue = make_state_action_value(OBS, ACT, hidden_sizes=(32, 32), absorbing=True)
        return SACUpdater(actor, qvalue, action_spec=spec, direct=direct)
    direct, reference = make(True), make(False)
    assert direct.direct is not None and direct.direct.absorbing_critic
    data = absorbing_batch()
    torch.manual_seed(7)
    ours = direct.losses(data.clone())
    torch.manual_seed(7)
    theirs = reference.loss(data.clone())
    for key in ("loss_actor", "loss_qvalue", "loss_alpha"):
        torch.testing.assert_close(ours[key], theirs[key], rtol=1e-5, atol=1e-6)


def test_absorbing_critic_ignores_the_action_in_the_absorbing_state_only():
    q = make_state_action_value(OBS, ACT, hidden_sizes=(16,), absorbing=True)
    obs = torch.randn(2, OBS)
    obs[0, -1], obs[1, -1] = 10.0, 0.0  # row 0 absorbing, row 1 a real state
    out = [q(TensorDict({"observation": obs, "action": a}, [2]))["state_action_value"]
           for a in (torch.zeros(2, ACT), torch.ones(2, ACT))]
    assert out[0][0] == out[1][0] and out[0][1] != out[1][1]
