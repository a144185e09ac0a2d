"""ContinuousIQLearnLoss's direct network calls (ilrl.fast.iq_learn, the default) compute what its
stock path computes (``direct=False``: every network as its TensorDictModule, TorchRL's TanhNormal,
detached critic copies by ``to_module``): bitwise equal losses, gradients, updates and targets under
the same seed, and the stock path for layouts the direct calls do not cover."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torchrl.data import Bounded

from ilrl.modules import make_actor, make_state_action_value
from ilrl.objectives import ContinuousIQLearnLoss
from ilrl.objectives.training import optimizer_step

OBS, ACT, N = 5, 2, 32


def rows(gen: torch.Generator, absorbing: bool = False) -> TensorDict:
    def observation():
        x = torch.randn(N, OBS, generator=gen)
        if absorbing:  # the last feature is the absorbing indicator, set on a few rows
            x[:, -1] = (torch.rand(N, generator=gen) < 0.2).float()
        return x

    return TensorDict({"observation": observation(), "action": torch.rand(N, ACT, generator=gen) * 2 - 1,
                       "next": {"observation": observation(),
                                "terminated": torch.rand(N, 1, generator=gen) < 0.2}}, [N])


def batch(seed: int, absorbing: bool = False) -> TensorDict:
    gen = torch.Generator().manual_seed(seed)
    return TensorDict({"expert": rows(gen, absorbing), "policy": rows(gen, absorbing)}, [])


def loss_pair(critic_factory=None, absorbing: bool = False, **kwargs):
    losses = []
    for direct in (True, False):
        torch.manual_seed(0)
        actor = make_actor(OBS, Bounded(-1.0, 1.0, shape=(ACT,)), hidden_sizes=(16, 16), activation="relu")
        critic = (critic_factory() if critic_factory is not None
                  else make_state_action_value(OBS, ACT, hidden_sizes=(16, 16), absorbing=absorbing))
        losses.append(ContinuousIQLearnLoss(actor, critic, direct=direct, **kwargs))
    return losses


def run(loss: ContinuousIQLearnLoss, data: TensorDict, seed: int) -> TensorDict:
    torch.manual_seed(seed)
    return loss(data)


CONFIGS = [
    dict(value="online"),
    dict(value="v0", num_qvalue_nets=2, target_tau=0.005),
    dict(value="expert", num_qvalue_nets=2, chi2_actions="actor"),
    dict(value="online", target_tau=0.01, chi2_actions="actor", regularizer="tv"),
]


@pytest.mark.parametrize("kwargs", CONFIGS, ids=lambda k: ",".join(f"{a}={b}" for a, b in k.items()))
@pytest.mark.parametrize("absorbing", [False, True])
def test_direct_losses_and_gradients_equal_the_stock_path(kwargs, absorbing):
    direct, stock = loss_pair(absorbing=absorbing, **kwargs)
    assert direct._direct(direct.actor_network) is not None
    assert all(direct._direct(net) is not None for net in direct.critics())
    data = batch(1, absorbing)
    out_direct, out_stock = run(direct, data.clone(), 7), run(stock, data.clone(), 7)
    assert set(out_direct.keys()) == set(out_stock.keys())
    for key in out_stock.keys():
        assert torch.equal(out_direct[key], out_stock[key]), key
    for out in (out_direct, out_stock):
        sum(value for name, value in out.items() if name.startswith("loss_")).backward()
    for (name, a), b in zip(direct.named_parameters(), stock.parameters()):
        assert (a.grad is None) == (b.grad is None), name
        if a.grad is not None:
            assert torch.equal(a.grad, b.grad), name


@pytest.mark.parametrize("kwargs", CONFIGS[:2], ids=["online", "v0-twin-target"])
def test_direct_updates_and_targets_equal_the_stock_path(kwargs):
    direct, stock = loss_pair(**kwargs)
    optimizers = {}
    for loss in (direct, stock):
        optimizers[id(loss)] = [torch.optim.Adam(loss.critic_parameters(), lr=1e-3),
                                torch.optim.Adam(loss.actor_network.parameters(), lr=1e-3)]
    for step in range(4):
        data = batch(10 + step)
        for loss in (direct, stock):
            optimizer_step(run(loss, data.clone(), step), optimizers[id(loss)], step=step)
            loss.update_target()
    for (name, a), b in zip(direct.state_dict().items(), stock.state_dict().values()):
        assert torch.equal(a, b), name
    with torch.no_grad():
        torch.manual_seed(3)
        reward_direct = direct.reward(batch(99)["expert"])
        torch.manual_seed(3)
        assert torch.equal(reward_direct, stock.reward(batch(99)["expert"]))


def test_target_step_follows_replaced_parameters():
    direct, stock = loss_pair(target_tau=0.5)
    for loss in (direct, stock):
        loss.update_target()
        # replace the critic's parameters by new tensors: the next step must read them
        fresh = {name: torch.nn.Parameter(p.detach() + 1.0) for name, p in loss.qvalue_network.named_parameters()}
        for name, parameter in fresh.items():
            module_name, _, leaf = name.rpartition(".")
            setattr(loss.qvalue_network.get_submodule(module_name), leaf, parameter)
        loss.update_target()
    for (name, a), b in zip(direct.target_qvalue_network.state_dict().items(),
                            stock.target_qvalue_network.state_dict().values()):
        assert torch.equal(a, b), name


class LinearQ(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.linear = torch.nn.Linear(OBS + ACT, 1)

    def forward(self, observation, action):
        return self.linear(torch.cat([observation, action], -1))


def test_other_critics_take_the_stock_path():
    direct, stock = loss_pair(lambda: TensorDictModule(LinearQ(), ["observation", "action"], ["state_action_value"]),
                              num_qvalue_nets=2, target_tau=0.005)
    assert direct._direct(direct.qvalue_network) is None
    assert direct._direct(direct.actor_network) is not None
    data = batch(2)
    out_direct, out_stock = run(direct, data.clone(), 5), run(stock, data.clone(), 5)
    for key in out_stock.keys():
        assert torch.equal(out_direct[key], out_stock[key]), key
