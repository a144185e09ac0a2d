"""BCLoss: closed-form values, contract, and an "it learns" test."""

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn

from ilrl.data import keys
from ilrl.objectives import BCLoss
from ilrl.objectives import functional as Fn


class Constant(nn.Module):
    """Ignores the input, returns fixed parameters (closed-form checks)."""

    def __init__(self, *values):
        super().__init__()
        self.values = nn.ParameterList([nn.Parameter(v.clone()) for v in values])

    def forward(self, observation):
        out = [v.expand(observation.shape[0], *v.shape) for v in self.values]
        return out[0] if len(out) == 1 else tuple(out)


def test_categorical_closed_form_with_entropy():
    logits = torch.log(torch.tensor([0.5, 0.25, 0.25]))
    net = TensorDictModule(Constant(logits), ["observation"], ["logits"])
    loss = BCLoss(net, distribution="categorical", entropy_coef=0.5)
    batch = TensorDict({"observation": torch.zeros(4, 2), "action": torch.tensor([0, 0, 1, 2])}, [4])
    out = loss(batch)
    expected_nll = -(2 * math.log(0.5) + 2 * math.log(0.25)) / 4
    entropy = -(0.5 * math.log(0.5) + 2 * 0.25 * math.log(0.25))
    assert out["loss_bc"].item() == pytest.approx(expected_nll, rel=1e-6)
    assert out["loss_entropy"].item() == pytest.approx(-0.5 * entropy, rel=1e-6)
    assert out["entropy"].item() == pytest.approx(entropy, rel=1e-6)
    assert out["accuracy"].item() == pytest.approx(0.5)


def test_normal_closed_form():
    loc, scale = torch.tensor([0.0, 1.0]), torch.tensor([1.0, 2.0])
    net = TensorDictModule(Constant(loc, scale), ["observation"], ["loc", "scale"])
    loss = BCLoss(net, distribution="normal")
    action = torch.tensor([[1.0, 1.0]])
    out = loss(TensorDict({"observation": torch.zeros(1, 3), "action": action}, [1]))
    expected = torch.distributions.Normal(loc, scale).log_prob(action).sum()
    assert out["loss_bc"].item() == pytest.approx(-expected.item(), rel=1e-6)
    assert out["entropy"].item() == pytest.approx(torch.distributions.Normal(loc, scale).entropy().sum().item())


def test_tanh_normal_matches_change_of_variables_and_bounds():
    loc, scale = torch.tensor([0.3]), torch.tensor([0.7])
    low, high = torch.tensor([-2.0]), torch.tensor([2.0])
    action = torch.tensor([[1.2]])
    u = torch.atanh(action / 2)
    expected = torch.distributions.Normal(loc, scale).log_prob(u) - torch.log(2 * (1 - torch.tanh(u) ** 2))
    got = Fn.tanh_normal_log_prob(loc, scale, action, low, high)
    assert got.item() == pytest.approx(expected.item(), rel=1e-5)
    # expert actions on (or past) the bounds stay finite: kept inside
    edge = Fn.tanh_normal_log_prob(loc, scale, torch.tensor([[2.0], [-2.5]]), low, high)
    assert torch.isfinite(edge).all()


@pytest.mark.parametrize("distribution", ["categorical", "normal", "tanh_normal"])
def test_mean_loss_is_minus_the_log_prob_diagnostic_bitwise(distribution):
    """loss_bc = -mean log π is computed from the diagnostic's mean: the same value and gradient,
    bit for bit, as the mean of -log π."""
    torch.manual_seed(0)
    out_keys = ["logits"] if distribution == "categorical" else ["loc", "scale"]
    body = nn.Linear(5, 3) if distribution == "categorical" else nn.Linear(5, 4)

    class Params(nn.Module):
        def forward(self, x):
            y = body(x)
            return y if distribution == "categorical" else (y[..., :2], nn.functional.softplus(y[..., 2:]) + 0.1)

    loss = BCLoss(TensorDictModule(Params(), ["observation"], out_keys), distribution=distribution)
    action = torch.randint(3, (257,)) if distribution == "categorical" else torch.rand(257, 2) * 1.8 - 0.9
    batch = TensorDict({"observation": torch.randn(257, 5), "action": action}, [257])
    out = loss(batch)
    assert torch.equal(out["loss_bc"], -out["log_prob"])
    (grad,) = torch.autograd.grad(out["loss_bc"], body.weight)
    loc_scale = Params()(batch["observation"])
    if distribution == "categorical":
        log_prob = Fn.categorical_log_prob(loc_scale, action)
    elif distribution == "normal":
        log_prob = Fn.normal_log_prob(*loc_scale, action)
    else:
        log_prob = Fn.tanh_normal_log_prob(*loc_scale, action)
    (expected,) = torch.autograd.grad((-log_prob).mean(), body.weight)
    assert torch.equal(grad, expected)


def test_contract_keys_and_set_keys():
    net = TensorDictModule(nn.Linear(2, 3), ["observation"], ["my_logits"])
    loss = BCLoss(net)
    loss.set_keys(logits="my_logits", action="expert_action")
    batch = TensorDict({"observation": torch.randn(5, 2), "expert_action": torch.randint(3, (5,))}, [5])
    out = loss(batch)
    assert {"loss_bc", "loss_entropy"} <= set(out.keys())
    for name, value in out.items():
        assert value.requires_grad == name.startswith("loss_bc"), name
    assert loss.tensor_keys.action == "expert_action"
    assert loss.in_keys == ["observation", "expert_action"]
    # a batch holding only those keys gives the same loss (the BC recipe gathers no other field)
    extra = batch.clone().set("reward", torch.randn(5))
    assert torch.equal(loss(extra)["loss_bc"], loss(batch.select(*loss.in_keys))["loss_bc"])


def test_normal_params_equal_normal_param_extractor_values_and_gradients():
    from tensordict.nn import NormalParamExtractor

    from ilrl.modules.actors import NormalParams

    x = (torch.randn(64, 8) * 30).requires_grad_(True)  # far into softplus's flat tail as well
    for ours, theirs in [(NormalParams(), NormalParamExtractor()),
                         (NormalParams("exp"), NormalParamExtractor("exp")),  # the parent's forward
                         (NormalParams(scale_lb=0.5), NormalParamExtractor(scale_lb=0.5))]:
        a, b = ours(x), theirs(x)
        assert all(torch.equal(u, v) for u, v in zip(a, b))
        grads = [torch.autograd.grad((out[0] * 2 + out[1] ** 2).sum(), x)[0] for out in (a, b)]
        assert torch.equal(*grads)
    assert NormalParams(scale_lb=0.5)(torch.full((1, 2), -50.0))[1].item() == 0.5  # the clamp kept where it binds


def test_max_scale_caps_the_gaussian_actors_scale():
    from tensordict.nn import InteractionType, set_interaction_type
    from torchrl.data import Bounded, Categorical

    from ilrl.fast.direct import DirectSampler
    from ilrl.modules import make_actor

    spec = Bounded(-1.0, 1.0, shape=(2,))
    obs = TensorDict({"observation": torch.randn(256, 3) * 10, "latent_code": torch.randn(256, 2)}, [256])
    for latent_dim in (0, 2):
        capped = make_actor(3, spec, max_scale=0.3, latent_dim=latent_dim)
        free = make_actor(3, spec, latent_dim=latent_dim)
        free.load_state_dict(capped.state_dict())  # the same weights: the cap is no parameter
        with torch.no_grad():
            for layer in capped.modules():
                if isinstance(layer, nn.Linear):
                    layer.bias.fill_(2.0)  # softplus(2 + b) + 0.01 is above 0.3 everywhere
            free.load_state_dict(capped.state_dict())
            scale_capped, scale_free = capped(obs.clone())["scale"], free(obs.clone())["scale"]
        assert scale_free.min() > 0.3 and torch.equal(scale_capped, torch.full_like(scale_capped, 0.3))
        with set_interaction_type(InteractionType.RANDOM):  # the collectors' fast path caps it too
            assert DirectSampler.wrap(capped)(obs.clone())["scale"].max() == 0.3
    with pytest.raises(ValueError, match="max_scale"):
        make_actor(3, Categorical(4), max_scale=0.3)
    with pytest.raises(ValueError, match="max_scale"):
        make_actor(3, spec, max_scale=0.0)


def test_bad_arguments():
    net = TensorDictModule(nn.Linear(2, 3), ["observation"], ["logits"])
    with pytest.raises(ValueError, match="distribution"):
        BCLoss(net, distribution="beta")
    with pytest.raises(ValueError, match="entropy_coef"):
        BCLoss(net, entropy_coef=-1)


def test_bc_learns_a_linear_rule():
    torch.manual_seed(0)
    observation = torch.randn(512, 4)
    action = (observation[:, 0] > 0).long() + 2 * (observation[:, 1] > 0).long()
    net = TensorDictModule(nn.Sequential(nn.Linear(4, 32), nn.Tanh(), nn.Linear(32, 4)), ["observation"], ["logits"])
    loss = BCLoss(net)
    optimizer = torch.optim.Adam(loss.parameters(), lr=1e-2)
    data = TensorDict({keys.OBSERVATION: observation, keys.ACTION: action}, [512])
    first = loss(data)["loss_bc"].item()
    for _ in range(300):
        out = loss(data[torch.randint(512, (64,))])
        optimizer.zero_grad()
        out["loss_bc"].backward()
        optimizer.step()
    final = loss(data)
    assert final["loss_bc"].item() < 0.25 * first
    assert final["accuracy"].item() > 0.95


def test_bc_warm_start_respects_a_non_unit_action_box():
    """pretrain_bc on a ±2 box: an expert acting 1.5 is cloned as 1.5, not squashed into (-1, 1)."""
    from tensordict import TensorDict
    from torchrl.data import Bounded, LazyTensorStorage, TensorDictReplayBuffer
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from ilrl.modules import make_actor
    from ilrl.objectives.bc import pretrain_bc

    torch.manual_seed(0)
    spec = Bounded(-2.0, 2.0, shape=(1,))
    actor = make_actor(3, spec, hidden_sizes=(16,), distribution="tanh_normal")
    demos = TensorDictReplayBuffer(storage=LazyTensorStorage(256))
    demos.extend(TensorDict({"observation": torch.randn(256, 3), "action": torch.full((256, 1), 1.5)}, [256]))
    pretrain_bc(actor, demos, updates=400, lr=3e-3, action_low=spec.space.low, action_high=spec.space.high)
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        action = actor(TensorDict({"observation": torch.randn(64, 3)}, [64]))["action"]
    assert (action - 1.5).abs().max() < 0.15
