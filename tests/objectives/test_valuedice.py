"""ValueDICELoss: closed forms on a tiny batch, the gradient penalty, sign conventions, an it-learns test."""

import math
from types import SimpleNamespace

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torchrl.data import Bounded

from ilrl.modules import make_actor, make_state_action_value
from ilrl.objectives import ValueDICELoss
from ilrl.objectives.training import adam, optimizer_step


class HalfActor(torch.nn.Module):
    """A deterministic 'actor' a = k · s (k = 0.5), with a get_dist whose rsample is differentiable in k."""

    in_keys = ["observation"]

    def __init__(self):
        super().__init__()
        self.k = torch.nn.Parameter(torch.tensor(0.5))

    def get_dist(self, batch):
        return SimpleNamespace(rsample=lambda: self.k * batch["observation"])


class Nu(torch.nn.Module):
    def __init__(self, form):
        super().__init__()
        self.form = form
        self.scale = torch.nn.Parameter(torch.tensor(1.0))

    def forward(self, observation, action):
        return self.scale * self.form(observation, action)


def nu_network(form):
    return TensorDictModule(Nu(form), ["observation", "action"], ["state_action_value"])


def group(s, a, s_next, terminated):
    n = len(s)
    column = lambda values: torch.tensor(values, dtype=torch.float32).reshape(n, 1)  # noqa: E731
    return TensorDict({"observation": column(s), "action": column(a), "next": {
        "observation": column(s_next), "terminated": torch.tensor(terminated).reshape(n, 1)}}, [n])


EXPERT = dict(s=[1.0, 2.0], a=[0.5, -1.0], s_next=[2.0, 0.0], terminated=[False, True])
REPLAY = dict(s=[0.0, 1.0], a=[1.0, 1.0], s_next=[1.0, 3.0], terminated=[False, False])


def linear_nu(s, a):
    return 2 * s + 3 * a


def hand_objective(gamma, alpha, initial, k=0.5):
    """J by hand for ν(s, a) = 2s + 3a and the actor's a = k s."""
    def differences(g):
        return [linear_nu(s, a) - gamma * (0.0 if t else linear_nu(n, k * n))
                for s, a, n, t in zip(g["s"], g["a"], g["s_next"], g["terminated"])]
    expert, replay = differences(EXPERT), differences(REPLAY)
    mix = sum((1 - alpha) / 2 * math.exp(x) for x in expert) + sum(alpha / 2 * math.exp(x) for x in replay)
    initial_nu = sum(linear_nu(s, k * s) for s in initial) / len(initial)
    return math.log(mix) - (1 - alpha) * (1 - gamma) * initial_nu - alpha * sum(replay) / 2


@pytest.mark.parametrize("alpha", [0.0, 0.25])
def test_loss_against_a_hand_computation(alpha):
    loss = ValueDICELoss(HalfActor(), nu_network(linear_nu), gamma=0.9, alpha=alpha, gradient_penalty=10.0)
    batch = TensorDict({"expert": group(**EXPERT), "replay": group(**REPLAY),
                        "initial": TensorDict({"observation": torch.tensor([[1.0], [3.0]])}, [2])}, [])
    out = loss(batch)
    objective = hand_objective(0.9, alpha, initial=[1.0, 3.0])
    assert out["objective"].item() == pytest.approx(objective, rel=1e-5)
    # ν is linear: ‖∇_{s,a} ν‖ = √(2² + 3²) at every interpolate
    assert out["gradient_penalty"].item() == pytest.approx((math.sqrt(13) - 1) ** 2, rel=1e-5)
    assert out["loss_objective"].item() == pytest.approx(objective, rel=1e-5)
    assert out["loss_gradient_penalty"].item() == pytest.approx(10 * (math.sqrt(13) - 1) ** 2, rel=1e-5)
    assert out["loss_orthogonal"].item() == 0.0  # the actor has no hidden layer


def test_initial_states_default_to_the_expert_observations_and_terminated_masks_the_next_value():
    loss = ValueDICELoss(HalfActor(), nu_network(linear_nu), gamma=0.9, alpha=0.0, gradient_penalty=0.0)
    out = loss(TensorDict({"expert": group(**EXPERT)}, []))  # no replay group needed: alpha = 0, no penalty
    assert out["objective"].item() == pytest.approx(hand_objective(0.9, 0.0, initial=EXPERT["s"]), rel=1e-5)
    # the terminated second pair: x = ν(2, -1) = 1 alone; the first: 3.5 - 0.9 · ν(2, 1) = -2.8
    assert out["bellman_difference_expert"].item() == pytest.approx((1.0 - 2.8) / 2, rel=1e-5)


def test_gradient_penalty_against_a_hand_computation_at_fixed_points():
    # identical groups (offline, replay = expert): every interpolate is the point itself, whatever the draw
    loss = ValueDICELoss(HalfActor(), nu_network(lambda s, a: s * a), gamma=0.9, alpha=0.0, gradient_penalty=2.0)
    expert = group(**EXPERT)
    out = loss(TensorDict({"expert": expert, "replay": expert.clone()}, []))
    points = [(s, a) for s, a in zip(EXPERT["s"], EXPERT["a"])] + [(n, 0.5 * n) for n in EXPERT["s_next"]]
    hand = sum((math.hypot(a, s) - 1) ** 2 for s, a in points) / len(points)  # ∇(s·a) = (a, s)
    assert out["gradient_penalty"].item() == pytest.approx(hand, rel=1e-5)
    assert out["loss_gradient_penalty"].item() == pytest.approx(2.0 * hand, rel=1e-5)


def test_one_backward_steps_each_player_with_the_papers_signs():
    actor, nu = HalfActor(), nu_network(linear_nu)
    loss = ValueDICELoss(actor, nu, gamma=0.9, alpha=0.0, gradient_penalty=0.0)
    batch = TensorDict({"expert": group(**EXPERT)}, [])
    # dJ/dν (ν scales linear_nu, so it is J's ν-part over the scale 1) and dJ/dk by central differences
    h = 1e-3
    d_actor = (hand_objective(0.9, 0.0, EXPERT["s"], k=0.5 + h) - hand_objective(0.9, 0.0, EXPERT["s"], k=0.5 - h)) / (2 * h)
    d_nu = torch.autograd.grad(loss(batch)["loss_objective"], [nu.module.scale])[0].item()
    out = loss(batch)
    nu_opt, actor_opt = torch.optim.SGD(nu.parameters(), lr=0.1), torch.optim.SGD(actor.parameters(), lr=0.1)
    optimizer_step(out, [nu_opt, actor_opt])
    # ν descends J, the actor ascends it (its actions reach ν through the gradient reversal)
    assert d_actor != 0.0
    assert nu.module.scale.item() == pytest.approx(1.0 - 0.1 * d_nu, rel=1e-5)
    assert actor.k.item() == pytest.approx(0.5 + 0.1 * d_actor, rel=1e-4)


def test_bad_input_names_the_field():
    actor, nu = HalfActor(), nu_network(linear_nu)
    with pytest.raises(ValueError, match="alpha"):
        ValueDICELoss(actor, nu, alpha=1.0)
    with pytest.raises(ValueError, match="gradient_penalty"):
        ValueDICELoss(actor, nu, gradient_penalty=-1.0)
    with pytest.raises(KeyError, match="replay"):
        ValueDICELoss(actor, nu, alpha=0.1)(TensorDict({"expert": group(**EXPERT)}, []))


def test_orthogonal_regulariser_on_the_actors_hidden_layers():
    spec = Bounded(-1.0, 1.0, shape=(1,))
    actor = make_actor(1, spec, hidden_sizes=(4, 4))
    loss = ValueDICELoss(actor, make_state_action_value(1, 1, hidden_sizes=(8,)), alpha=0.0, gradient_penalty=0.0,
                         orthogonal_regularization=0.5)
    out = loss(TensorDict({"expert": group(**EXPERT)}, []))
    assert out["orthogonal_penalty"] > 0
    assert out["loss_orthogonal"].item() == pytest.approx(0.5 * out["orthogonal_penalty"].item(), rel=1e-5)


def test_it_learns_the_expert_action_offline():
    # A contextual bandit (gamma = 0): J = log E_E[e^ν] - E_{s~E, a~π}[ν] = -KL at ν's minimum.
    # The expert plays a = 0.5 s; the actor starts near a = 0 and moves toward it.
    torch.manual_seed(0)
    spec = Bounded(-1.0, 1.0, shape=(1,))
    actor = make_actor(1, spec, hidden_sizes=(32,), distribution="tanh_normal")
    nu = make_state_action_value(1, 1, hidden_sizes=(64, 64))
    loss = ValueDICELoss(actor, nu, gamma=0.0, alpha=0.0, gradient_penalty=1.0, orthogonal_regularization=0.0)
    nu_opt, actor_opt = adam(nu.parameters(), lr=1e-3), adam(actor.parameters(), lr=1e-3)

    def expert_batch(n=64):
        s = torch.rand(n, 1) * 2 - 1
        return TensorDict({"observation": s, "action": 0.5 * s, "next": {
            "observation": s, "terminated": torch.ones(n, 1, dtype=torch.bool)}}, [n])

    probe = torch.linspace(-1, 1, 21).unsqueeze(-1)

    def error():
        with torch.no_grad():
            mean = actor.get_dist(TensorDict({"observation": probe}, [21])).deterministic_sample
        return (mean - 0.5 * probe).abs().mean().item()

    before = error()
    for _ in range(800):
        optimizer_step(loss(TensorDict({"expert": expert_batch(), "replay": expert_batch()}, [])), [nu_opt, actor_opt])
    after = error()
    assert after < 0.4 * before, (before, after)


def test_set_keys_renames_the_groups():
    loss = ValueDICELoss(HalfActor(), nu_network(linear_nu), gamma=0.9, alpha=0.0, gradient_penalty=0.0)
    loss.set_keys(expert="demonstrations", initial="starts")
    batch = TensorDict({"demonstrations": group(**EXPERT),
                        "starts": TensorDict({"observation": torch.tensor([[1.0], [3.0]])}, [2])}, [])
    assert loss(batch)["objective"].item() == pytest.approx(hand_objective(0.9, 0.0, initial=[1.0, 3.0]), rel=1e-5)
