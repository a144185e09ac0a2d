"""IQLearnLoss and ContinuousIQLearnLoss against hand computations on tiny batches (the three value
terms, with and without the χ² regulariser, online and offline, terminal masking), which network
each term trains, and the recovered reward's sign after training."""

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
    elif value == "expert":
        out["loss_value"] = sum(telescoped(*t) for t in expert) / 2
    else:
        out["loss_value"] = (1 - gamma) * sum(V(t[0], tau) for t in expert) / 2
    if regularizer == "chi2":
        out["loss_chi2"] = sum(r(*t) ** 2 for t in expert + policy) / 4 / (4 * chi2_coef)
    return out


@pytest.mark.parametrize("value", ["online", "expert", "v0"])
@pytest.mark.parametrize("regularizer", ["chi2", "tv"])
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
        IQLearnLoss(net, regularizer="kl")
    with pytest.raises(ValueError, match="value"):
        IQLearnLoss(net, value="offline")
    with pytest.raises(ValueError, match="gamma"):
        IQLearnLoss(net, gamma=1.0)


def test_offline_needs_no_policy_group_and_online_names_it():
    net = TensorDictModule(TableQ(Q), ["observation"], ["action_value"])
    expert_only = TensorDict({"expert": batch()["expert"]}, [])
    out = IQLearnLoss(net, gamma=0.9, value="expert", regularizer="chi2")(expert_only)
    r = [Q[0][0] - 0.9 * V(1, 1.0), Q[1][1]]  # the second row terminates
    assert out["loss_chi2"].item() == pytest.approx(sum(x * x for x in r) / 2 / 2, rel=1e-6)
    assert "reward_policy" not in out.keys()
    with pytest.raises(KeyError, match="'policy'.*value='expert'"):
        IQLearnLoss(net)(expert_only)
    with pytest.raises(KeyError, match="'expert'"):
        IQLearnLoss(net, value="v0")(TensorDict({"policy": batch()["policy"]}, []))


# ContinuousIQLearnLoss: a linear critic and an actor whose "sample" is a known function of s, so that
# every term has a closed form.

class LinearQ(torch.nn.Module):
    """Q(s, a) = s · u + a · w."""

    def __init__(self):
        super().__init__()
        self.u = torch.nn.Parameter(torch.tensor([1.0, -2.0]))
        self.w = torch.nn.Parameter(torch.tensor([0.5]))

    def forward(self, observation, action):
        return (observation @ self.u + action @ self.w).unsqueeze(-1)


class PointDistribution:
    """ã = s · m (the actor's parameter m), log π(ã | s) = −ã²."""

    def __init__(self, action):
        self.action = action

    def rsample(self, sample_shape=()):
        return self.action

    def sample(self, sample_shape=()):
        return self.action.detach()

    def log_prob(self, action):
        return -(action ** 2).sum(-1)


class PointActor(torch.nn.Module):
    in_keys = ["observation"]

    def __init__(self):
        super().__init__()
        self.m = torch.nn.Parameter(torch.tensor([[0.3], [0.7]]))

    def get_dist(self, td):
        return PointDistribution(td["observation"] @ self.m)


def continuous_rows(n, seed, terminated_every=0):
    g = torch.Generator().manual_seed(seed)
    terminated = torch.zeros(n, 1, dtype=torch.bool)
    if terminated_every:
        terminated[::terminated_every] = True
    return TensorDict({"observation": torch.randn(n, 2, generator=g), "action": torch.randn(n, 1, generator=g),
                       "next": {"observation": torch.randn(n, 2, generator=g), "terminated": terminated}}, [n])


def continuous_by_hand(expert, policy, gamma, alpha, value, regularizer, chi2_coef, chi2_actions="replay"):
    u, w, m = torch.tensor([1.0, -2.0]), torch.tensor([0.5]), torch.tensor([[0.3], [0.7]])

    def q(s, a):
        return s @ u + a @ w

    def v(s):
        a = s @ m
        return q(s, a) + alpha * (a ** 2).sum(-1)

    def terms(rows):
        alive = (~rows["next", "terminated"].reshape(-1)).float()
        nv = gamma * alive * v(rows["next", "observation"])
        return q(rows["observation"], rows["action"]) - nv, v(rows["observation"]), nv

    groups = [terms(expert)] + ([terms(policy)] if policy is not None else [])
    out = {"loss_expert": -groups[0][0].mean()}
    if value == "online":
        out["loss_value"] = torch.cat([v_ - nv for _, v_, nv in groups]).mean()
    elif value == "expert":
        out["loss_value"] = (groups[0][1] - groups[0][2]).mean()
    else:
        out["loss_value"] = (1 - gamma) * groups[0][1].mean()
    if regularizer == "chi2":
        rewards = [r for r, _, _ in groups]
        if chi2_actions == "actor" and policy is not None:  # Q at the actor's action ã = s · m
            rewards[1] = q(policy["observation"], policy["observation"] @ m) - groups[1][2]
        out["loss_chi2"] = torch.cat(rewards).pow(2).mean() / (4 * chi2_coef)
    states = torch.cat([expert["observation"]] + ([policy["observation"]] if policy is not None else []))
    a = states @ m
    out["loss_actor"] = (alpha * -(a ** 2).sum(-1) - q(states, a)).mean()
    return out


def continuous_loss(**kwargs):
    from ilrl.objectives import ContinuousIQLearnLoss

    critic = TensorDictModule(LinearQ(), ["observation", "action"], ["state_action_value"])
    return ContinuousIQLearnLoss(PointActor(), critic, **kwargs)


@pytest.mark.parametrize("value,online", [("online", True), ("expert", True), ("expert", False), ("v0", False)])
@pytest.mark.parametrize("regularizer", ["chi2", "tv"])
@pytest.mark.parametrize("chi2_actions", ["replay", "actor"])
def test_continuous_loss_matches_a_hand_computation(value, online, regularizer, chi2_actions):
    expert, policy = continuous_rows(6, 0, terminated_every=3), continuous_rows(5, 1)
    loss = continuous_loss(gamma=0.9, temperature=0.2, regularizer=regularizer, chi2_coef=0.5, value=value,
                           chi2_actions=chi2_actions)
    data = {"expert": expert, "policy": policy} if online else {"expert": expert}
    out = loss(TensorDict(data, []))
    expected = continuous_by_hand(expert, policy if online else None, 0.9, 0.2, value, regularizer, 0.5,
                                  chi2_actions)
    assert sorted(k for k in out.keys() if k.startswith("loss")) == sorted(expected)
    for key, target in expected.items():
        assert out[key].item() == pytest.approx(target.item(), rel=1e-5, abs=1e-6), key


def test_continuous_terms_train_their_own_network():
    """The critic's terms reach the critic only (ã and log π detached); the actor's term the actor only."""
    loss = continuous_loss(gamma=0.9, temperature=0.2)
    out = loss(TensorDict({"expert": continuous_rows(4, 0), "policy": continuous_rows(4, 1)}, []))
    critic, actor = list(loss.qvalue_network.parameters()), list(loss.actor_network.parameters())
    critic_terms = out["loss_expert"] + out["loss_value"] + out["loss_chi2"]
    assert all(g is None for g in torch.autograd.grad(critic_terms, actor, retain_graph=True, allow_unused=True))
    assert all(g is not None for g in torch.autograd.grad(critic_terms, critic, retain_graph=True))
    assert all(g is None for g in torch.autograd.grad(out["loss_actor"], critic, retain_graph=True, allow_unused=True))
    assert all(g is not None for g in torch.autograd.grad(out["loss_actor"], actor))


def test_continuous_offline_iq_learn_imitates_and_rewards_the_expert():
    """Offline (value="expert"), a 1-D task whose expert plays a = 0.8 s: the actor's mean action
    tracks the expert's, and the recovered reward is higher on expert pairs than on shifted ones."""
    from torchrl.data import Bounded

    from ilrl.modules import make_actor, make_state_action_value
    from ilrl.objectives import ContinuousIQLearnLoss

    torch.manual_seed(0)
    actor = make_actor(1, Bounded(-1.0, 1.0, shape=(1,)), hidden_sizes=[32], activation="relu")
    critic = make_state_action_value(1, 1, hidden_sizes=[64, 64], activation="relu")
    loss = ContinuousIQLearnLoss(actor, critic, gamma=0.9, temperature=0.01, value="expert")
    optimizer = torch.optim.Adam(loss.parameters(), lr=3e-3)
    s = torch.rand(256, 1) * 2 - 1
    expert = TensorDict({"observation": s, "action": 0.8 * s,
                         "next": {"observation": torch.rand(256, 1) * 2 - 1,
                                  "terminated": torch.zeros(256, 1, dtype=torch.bool)}}, [256])
    for _ in range(600):
        out = loss(TensorDict({"expert": expert}, []))
        optimizer.zero_grad()
        sum(out[k] for k in out.keys() if k.startswith("loss")).backward()
        optimizer.step()
    test = torch.linspace(-0.9, 0.9, 19).unsqueeze(-1)
    with torch.no_grad():
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        with set_exploration_type(ExplorationType.DETERMINISTIC):
            mean = actor(TensorDict({"observation": test}, [19]))["action"]
    assert (mean - 0.8 * test).abs().mean() < 0.1
    shifted = expert.clone()
    shifted["action"] = (expert["action"] + 0.5).clamp(-1, 1)
    assert loss.reward(expert).mean() > loss.reward(shifted).mean() + 0.1


def test_continuous_contracts():
    with pytest.raises(ValueError, match="value"):
        continuous_loss(value="offline")
    with pytest.raises(ValueError, match="temperature"):
        continuous_loss(temperature=0.0)
    with pytest.raises(ValueError, match="chi2_actions"):
        continuous_loss(chi2_actions="policy")
    from ilrl.objectives.functional import iq_learn_terms

    r = (torch.ones(2), torch.ones(2), torch.zeros(2))
    with pytest.raises(ValueError, match="offline"):
        iq_learn_terms(r, None, gamma=0.9, value="v0", chi2_policy=torch.ones(2))
    from ilrl.objectives import ContinuousIQLearnLoss

    critic = TensorDictModule(LinearQ(), ["observation", "action"], ["state_action_value"])
    with pytest.raises(TypeError, match="get_dist"):
        ContinuousIQLearnLoss(TensorDictModule(torch.nn.Linear(2, 1), ["observation"], ["action"]), critic)
    with pytest.raises(KeyError, match="'policy'"):
        continuous_loss()(TensorDict({"expert": continuous_rows(3, 0)}, []))


def test_continuous_target_critic_gives_the_next_value_without_gradient_and_follows_by_polyak():
    torch.manual_seed(0)
    loss = continuous_loss(gamma=0.9, temperature=0.2, target_tau=0.5)
    with torch.no_grad():
        loss.qvalue_network.module.u.add_(1.0)  # the critic moves away from its target copy
    rows = continuous_rows(4, 0)
    _, _, next_value = loss._terms(rows)
    assert not next_value.requires_grad  # V(s') from the target: no gradient
    a = rows["next", "observation"] @ torch.tensor([[0.3], [0.7]])
    target_q = rows["next", "observation"] @ torch.tensor([1.0, -2.0]) + a @ torch.tensor([0.5])
    assert torch.allclose(next_value, 0.9 * (target_q + 0.2 * (a ** 2).sum(-1)))
    loss.update_target()
    assert torch.allclose(loss.target_qvalue_network.module.u, torch.tensor([1.5, -1.5]))
    with pytest.raises(ValueError, match="target_tau"):
        continuous_loss(target_tau=0.0)


def test_continuous_soft_value_reads_the_density_at_the_draws_own_preimage():
    """A saturated tanh-Gaussian actor (|loc| = 40, scale 0.1): log π(ã | s) is the density at the
    pre-image ã came from, not at the atanh of the clamped action (which is off by orders of
    magnitude there), so V(s) = Q − α log π stays of the critic's scale."""
    from torchrl.data import Bounded

    from ilrl.modules import make_actor
    from ilrl.objectives import ContinuousIQLearnLoss

    torch.manual_seed(0)
    actor = make_actor(2, Bounded(-1.0, 1.0, shape=(1,)), hidden_sizes=[8], activation="relu")
    last = [m for m in actor.modules() if isinstance(m, torch.nn.Linear)][-1]
    with torch.no_grad():
        last.weight.zero_()
        last.bias.copy_(torch.tensor([40.0, -2.3]))  # loc 40 and a small scale, for every state
    loss = ContinuousIQLearnLoss(actor, TensorDictModule(LinearQ(), ["observation", "action"], ["state_action_value"]))
    action, log_prob = loss._act(torch.randn(64, 2), reparameterise=False)
    dist = actor.get_dist(TensorDict({"observation": torch.randn(64, 2)}, [64]))
    assert torch.isfinite(log_prob).all()
    # the pre-image density of a unit-box tanh-Gaussian is bounded above by the Gaussian's peak
    # plus the log-Jacobian; far below the atanh estimate's order of magnitude
    assert log_prob.abs().max() < 1e3
    assert dist.log_prob(action).abs().max() > 1e3


def test_continuous_twin_critics_match_a_hand_computation():
    """num_qvalue_nets=2: V(s) reads the critics' minimum, each critic's own Q(s, a) enters the
    first term and the χ², their means over the critics; the actor's term reads the minimum."""
    expert, policy = continuous_rows(6, 0, terminated_every=3), continuous_rows(5, 1)
    loss = continuous_loss(gamma=0.9, temperature=0.2, value="online", num_qvalue_nets=2)
    second = loss.extra_qvalue_networks[0].module
    with torch.no_grad():
        second.u.copy_(torch.tensor([-0.5, 1.5]))
        second.w.copy_(torch.tensor([2.0]))
    out = loss(TensorDict({"expert": expert, "policy": policy}, []))
    m, alpha, gamma = torch.tensor([[0.3], [0.7]]), 0.2, 0.9
    params = [(torch.tensor([1.0, -2.0]), torch.tensor([0.5])), (torch.tensor([-0.5, 1.5]), torch.tensor([2.0]))]

    def q_each(s, a):
        return torch.stack([s @ u + a @ w for u, w in params])

    def v(s):
        a = s @ m
        return q_each(s, a).min(0).values + alpha * (a ** 2).sum(-1)

    def terms(rows):
        nv = gamma * (~rows["next", "terminated"].reshape(-1)).float() * v(rows["next", "observation"])
        return q_each(rows["observation"], rows["action"]) - nv, v(rows["observation"]), nv

    (r_e, v_e, nv_e), (r_p, v_p, nv_p) = terms(expert), terms(policy)
    states = torch.cat([expert["observation"], policy["observation"]])
    a = states @ m
    expected = {
        "loss_expert": -r_e.mean(),
        "loss_value": torch.cat([v_e - nv_e, v_p - nv_p]).mean(),
        "loss_chi2": torch.cat([r_e.reshape(-1), r_p.reshape(-1)]).pow(2).mean() / 2.0,
        "loss_actor": (alpha * -(a ** 2).sum(-1) - q_each(states, a).min(0).values).mean(),
    }
    for key, target in expected.items():
        assert out[key].item() == pytest.approx(target.item(), rel=1e-5, abs=1e-6), key
    assert len(loss.critic_parameters()) == 4  # u, w of each critic
    critic_grads = torch.autograd.grad(out["loss_expert"] + out["loss_chi2"], loss.critic_parameters())
    assert all(g is not None and g.abs().sum() > 0 for g in critic_grads)


def test_continuous_twin_critics_start_apart_and_their_targets_follow():
    from torchrl.data import Bounded

    from ilrl.modules import make_actor, make_state_action_value
    from ilrl.objectives import ContinuousIQLearnLoss

    torch.manual_seed(0)
    loss = ContinuousIQLearnLoss(make_actor(3, Bounded(-1.0, 1.0, shape=(2,))), make_state_action_value(3, 2),
                                 num_qvalue_nets=2, target_tau=0.5)
    first, second = (list(net.parameters()) for net in loss.critics())
    assert not torch.equal(first[0], second[0])  # initialised afresh, not a copy
    with torch.no_grad():
        for p in loss.critic_parameters():
            p.add_(1.0)
    before = [t.clone() for net in loss.critics(target=True) for t in net.parameters()]
    loss.update_target()
    after = [t for net in loss.critics(target=True) for t in net.parameters()]
    online = loss.critic_parameters()
    for b, a_, o in zip(before, after, online):
        torch.testing.assert_close(a_, b + 0.5 * (o - b))
    with pytest.raises(ValueError, match="num_qvalue_nets"):
        continuous_loss(num_qvalue_nets=0)
