"""IQLearnLoss against a hand computation on a tiny batch (both value terms, with and without the
χ² regulariser, terminal masking), and the recovered reward's sign."""

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule

from ilrl.objectives import IQLearnLoss


class TableQ(torch.nn.Module):
    """Q(s, ·) = the row of a table picked by the one-hot observation."""

    def __init__(self, table):
        super().__init__()
        self.table = torch.nn.Parameter(torch.tensor(table))

    def forward(self, observation):
        return observation @ self.table


Q = [[1.0, 0.0], [0.0, 2.0], [-1.0, 1.0]]  # 3 states, 2 actions


def one_hot(states):
    return torch.eye(3)[states]


def rows(states, actions, next_states, terminated):
    n = len(states)
    return TensorDict({"observation": one_hot(states), "action": torch.tensor(actions),
                       "next": {"observation": one_hot(next_states),
                                "terminated": torch.tensor(terminated).reshape(n, 1),
                                "done": torch.ones(n, 1, dtype=torch.bool)}}, [n])


def V(s, tau):
    return tau * math.log(sum(math.exp(q / tau) for q in Q[s]))


def batch():
    expert = rows([0, 1], [0, 1], [1, 2], [False, True])
    policy = rows([2, 0], [0, 1], [0, 2], [False, False])
    return TensorDict({"expert": expert, "policy": policy}, [])


def by_hand(gamma, tau, value, chi2_coef, regularizer):
    # (s, a, s', terminated) of the expert and the policy rows
    expert = [(0, 0, 1, False), (1, 1, 2, True)]
    policy = [(2, 0, 0, False), (0, 1, 2, False)]

    def r(s, a, s2, term):
        return Q[s][a] - (0.0 if term else gamma * V(s2, tau))

    def telescoped(s, a, s2, term):
        return V(s, tau) - (0.0 if term else gamma * V(s2, tau))

    out = {"loss_expert": -sum(r(*t) for t in expert) / 2}
    if value == "online":
        out["loss_value"] = sum(telescoped(*t) for t in expert + policy) / 4
    else:
        out["loss_value"] = (1 - gamma) * sum(V(t[0], tau) for t in expert) / 2
    if regularizer == "chi2":
        out["loss_chi2"] = sum(r(*t) ** 2 for t in expert + policy) / 4 / (4 * chi2_coef)
    return out


@pytest.mark.parametrize("value", ["online", "v0"])
@pytest.mark.parametrize("regularizer", ["chi2", "none"])
@pytest.mark.parametrize("tau", [1.0, 0.5])
def test_loss_matches_a_hand_computation(value, regularizer, tau):
    net = TensorDictModule(TableQ(Q), ["observation"], ["action_value"])
    loss = IQLearnLoss(net, gamma=0.9, temperature=tau, regularizer=regularizer, chi2_coef=0.5, value=value)
    out = loss(batch())
    expected = by_hand(0.9, tau, value, 0.5, regularizer)
    assert sorted(k for k in out.keys() if k.startswith("loss")) == sorted(expected)
    for key, target in expected.items():
        assert out[key].item() == pytest.approx(target, rel=1e-6), key
    assert not out["reward_expert"].requires_grad
    total = sum(out[k] for k in expected)
    total.backward()
    assert net.module.table.grad.abs().sum() > 0


def test_only_termination_masks_the_next_value():
    """A truncated transition (done, not terminated) bootstraps; a terminated one does not."""
    net = TensorDictModule(TableQ(Q), ["observation"], ["action_value"])
    loss = IQLearnLoss(net, gamma=0.9)
    truncated = rows([0], [0], [1], [False])
    terminated = rows([0], [0], [1], [True])
    assert loss.reward(truncated).item() == pytest.approx(1.0 - 0.9 * V(1, 1.0))
    assert loss.reward(terminated).item() == pytest.approx(1.0)


def test_recovered_reward_is_higher_on_expert_transitions_after_training():
    """A few hundred steps on a 3-state chain: the expert always takes action 1."""
    torch.manual_seed(0)
    net = TensorDictModule(TableQ([[0.0, 0.0]] * 3), ["observation"], ["action_value"])
    loss = IQLearnLoss(net, gamma=0.9)
    optimizer = torch.optim.Adam(net.parameters(), lr=0.05)
    states = torch.randint(3, (64,))
    expert = rows(states.tolist(), [1] * 64, ((states + 1) % 3).tolist(), [False] * 64)
    policy = rows(states.tolist(), torch.randint(2, (64,)).tolist(), ((states + 1) % 3).tolist(), [False] * 64)
    for _ in range(300):
        out = loss(TensorDict({"expert": expert, "policy": policy}, []))
        optimizer.zero_grad()
        sum(out[k] for k in out.keys() if k.startswith("loss")).backward()
        optimizer.step()
    random_actions = rows(states.tolist(), [0] * 64, ((states + 1) % 3).tolist(), [False] * 64)
    assert loss.reward(expert).mean() > loss.reward(random_actions).mean() + 0.5
    assert (net.module.table[:, 1] > net.module.table[:, 0]).all()  # the soft-Q policy picks the expert's action


def test_contracts():
    net = TensorDictModule(TableQ(Q), ["observation"], ["action_value"])
    with pytest.raises(ValueError, match="regularizer"):
        IQLearnLoss(net, regularizer="tv")
    with pytest.raises(ValueError, match="value"):
        IQLearnLoss(net, value="offline")
    with pytest.raises(ValueError, match="gamma"):
        IQLearnLoss(net, gamma=1.0)
