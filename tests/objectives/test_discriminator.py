"""DiscriminatorLoss and its functional math: closed forms, symmetry, stability, gradient penalty,
contract, and an "it learns" test."""

import math

import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from linear_discriminator import linear  # tests/objectives, on pytest's path
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn
from torch.nn import functional as F
from torchrl.data import Categorical

from ilrl.modules.discriminators import make_discriminator
from ilrl.objectives import functional as Fn
from ilrl.objectives.discriminator import DiscriminatorLoss

LOSSES = sorted(Fn.MARGIN_LOSSES)
SYMMETRIC = {"unhinged", "sigmoid", "ramp", "normalized_logistic", "ap", "wasserstein"}


def softplus64(x):
    return math.log1p(math.exp(-abs(x))) + max(x, 0.0)


def naive(name, m):
    """Each loss from its textbook formula, in float64 Python math."""
    sig = 1 / (1 + math.exp(-m))
    if name == "logistic":
        return -math.log(sig)
    if name == "unhinged":
        return 1 - m
    if name == "sigmoid":
        return 1 - sig
    if name == "ramp":
        return min(max(0.5 - 0.5 * m, 0.0), 1.0)
    if name == "normalized_logistic":
        return math.log(sig) / (math.log(sig) + math.log(1 - sig))
    if name == "ap":
        return 0.5 * naive("normalized_logistic", m) + 0.5 * naive("sigmoid", m)
    if name == "wasserstein":
        return -m
    raise KeyError(name)


# -- functional ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name, expected",
    [
        ("logistic", math.log(2)),
        ("unhinged", 1.0),
        ("sigmoid", 0.5),
        ("ramp", 0.5),
        ("normalized_logistic", 0.5),
        ("ap", 0.5),
        ("wasserstein", 0.0),
    ],
)
def test_margin_losses_at_zero(name, expected):
    assert Fn.margin_loss(torch.zeros(()), name).item() == pytest.approx(expected, abs=1e-7)


@pytest.mark.parametrize("name", LOSSES)
@pytest.mark.parametrize("m", [-7.0, -2.5, -1.0, -0.3, 0.4, 1.0, 2.0, 6.0])
def test_margin_losses_match_closed_forms(name, m):
    got = Fn.margin_loss(torch.tensor(m, dtype=torch.float64), name).item()
    assert got == pytest.approx(naive(name, m), rel=1e-10, abs=1e-12)


def test_specific_closed_forms():
    assert Fn.ramp_loss(torch.tensor(3.0)).item() == 0.0
    assert Fn.ramp_loss(torch.tensor(-3.0)).item() == 1.0
    assert Fn.normalized_logistic_loss(torch.tensor(2.0)).item() == pytest.approx(
        softplus64(-2) / (softplus64(-2) + softplus64(2)), rel=1e-6
    )
    assert Fn.unhinged_loss(torch.tensor(2.0)).item() == -1.0


def test_symmetric_losses_on_a_grid():
    m = torch.linspace(-60, 60, 2401, dtype=torch.float64)
    for name in LOSSES:
        total = Fn.margin_loss(m, name) + Fn.margin_loss(-m, name)
        if name in SYMMETRIC:
            assert torch.allclose(total, torch.full_like(m, Fn.SYMMETRIC_LOSS_CONSTANTS[name]), atol=1e-12), (
                name
            )
        else:
            assert total.max() - total.min() > 50, name  # logistic: |m| + 2 softplus(-|m|)
    assert set(Fn.SYMMETRIC_LOSS_CONSTANTS) == SYMMETRIC
    assert "logistic" not in Fn.SYMMETRIC_LOSS_CONSTANTS


@settings(max_examples=200, deadline=None)
@given(st.floats(min_value=-80, max_value=80, allow_nan=False), st.sampled_from(sorted(SYMMETRIC)))
def test_symmetry_property(m, name):
    m = torch.tensor(m, dtype=torch.float64)
    total = Fn.margin_loss(m, name) + Fn.margin_loss(-m, name)
    assert total.item() == pytest.approx(Fn.SYMMETRIC_LOSS_CONSTANTS[name], abs=1e-9)


@pytest.mark.parametrize("name", LOSSES)
def test_stable_at_large_logits(name):
    z = torch.tensor([-200.0, -100.0, 100.0, 200.0], requires_grad=True)
    value = Fn.margin_loss(z, name)
    value.sum().backward()
    assert torch.isfinite(value).all() and torch.isfinite(z.grad).all()


def test_naive_log_sigmoid_overflows_where_softplus_does_not():
    z = torch.tensor([-200.0])
    assert torch.isinf(-torch.log(torch.sigmoid(z))).all()  # what "sigmoid then log" gives
    assert Fn.logistic_loss(z).item() == pytest.approx(200.0)
    naive_nl = torch.log(torch.sigmoid(z)) / (torch.log(torch.sigmoid(z)) + torch.log(torch.sigmoid(-z)))
    assert not torch.isfinite(naive_nl).all()
    assert Fn.normalized_logistic_loss(z).item() == pytest.approx(1.0)


def test_balanced_risk_is_bce_with_half_weights():
    z_e, z_p = torch.randn(16), torch.randn(16)
    risk = Fn.balanced_risk(z_e, z_p, "logistic", 0.5, 0.5)
    bce = F.binary_cross_entropy_with_logits(
        torch.cat([z_e, z_p]), torch.cat([torch.ones(16), torch.zeros(16)])
    )
    assert risk.item() == pytest.approx(bce.item(), rel=1e-6)
    # each group is averaged on its own: unequal sizes do not reweight the classes
    risk = Fn.balanced_risk(torch.zeros(3), torch.zeros(100), "unhinged", 2.0, 1.0)
    assert risk.item() == pytest.approx(3.0)
    assert Fn.balanced_risk(
        torch.tensor([2.0, 4.0]), torch.tensor([1.0]), "wasserstein"
    ).item() == pytest.approx(-2.0)


def test_bernoulli_entropy():
    assert Fn.bernoulli_entropy(torch.zeros(())).item() == pytest.approx(math.log(2))
    p = torch.sigmoid(torch.tensor(1.5, dtype=torch.float64))
    expected = -(p * p.log() + (1 - p) * (1 - p).log())
    assert Fn.bernoulli_entropy(torch.tensor(1.5, dtype=torch.float64)).item() == pytest.approx(
        expected.item()
    )
    assert torch.isfinite(Fn.bernoulli_entropy(torch.tensor([-100.0, 100.0]))).all()


def test_gradient_norm_is_per_sample():
    x = torch.tensor([[1.0, 0.0], [0.0, 3.0]], requires_grad=True)
    z = 0.5 * (x**2).sum(-1, keepdim=True)  # ∇z = x: norms 1 and 3
    norm = Fn.gradient_norm(z, [x])
    assert torch.allclose(norm, torch.tensor([1.0, 3.0]))
    assert Fn.gradient_penalty(z, [x], target=1.0).item() == pytest.approx((0 + 4) / 2)


# -- the loss module ----------------------------------------------------------------------------


class Quadratic(nn.Module):
    """z = ½ c ‖s‖²: per-sample gradient norms c‖s_i‖."""

    def __init__(self, c):
        super().__init__()
        self.c = nn.Parameter(torch.tensor(float(c)))

    def forward(self, observation):
        return 0.5 * self.c * observation.pow(2).sum(-1, keepdim=True)


def group(n, obs_dim=3, act_dim=2, shift=0.0):
    return TensorDict(
        {"observation": torch.randn(n, obs_dim) + shift, "action": torch.randn(n, act_dim) + shift}, [n]
    )


def data(expert, policy):
    return TensorDict({"expert": expert, "policy": policy}, [])


@pytest.mark.parametrize("name", LOSSES)
def test_loss_module_closed_form(name):
    # zero weights, bias b: every logit equals b
    disc = linear(torch.zeros(5), b=0.7)
    out = DiscriminatorLoss(disc, loss=name)(data(group(4), group(6)))
    expected = naive(name, 0.7) + naive(name, -0.7)
    assert out["loss_discriminator"].item() == pytest.approx(expected, rel=1e-5, abs=1e-6)
    assert out["expert_accuracy"].item() == 1.0 and out["policy_accuracy"].item() == 0.0
    assert out["expert_logit_mean"].item() == pytest.approx(0.7) and out[
        "policy_logit_mean"
    ].item() == pytest.approx(0.7)


@pytest.mark.parametrize("mode", ["interpolate", "expert"])
@pytest.mark.parametrize("target", [1.0, 0.0, 2.5])
def test_gradient_penalty_on_a_linear_discriminator(mode, target):
    w = torch.tensor([3.0, 0.0, -4.0, 1.0, 2.0])  # ‖w‖² = 30
    disc = linear(w)
    loss = DiscriminatorLoss(disc, gradient_penalty=10.0, gp_target=target, gp_mode=mode)
    batch = data(group(7), group(5))
    with torch.no_grad():  # evaluation mode still reports the penalty, detached
        evaluated = loss(batch)
    assert not evaluated["loss_gradient_penalty"].requires_grad
    assert evaluated["loss_gradient_penalty"].item() == pytest.approx(
        10.0 * (math.sqrt(30) - target) ** 2, rel=1e-5
    )
    out = loss(batch)
    assert out["loss_gradient_penalty"].item() == pytest.approx(
        10.0 * (math.sqrt(30) - target) ** 2, rel=1e-5
    )
    assert out["gradient_norm"].item() == pytest.approx(math.sqrt(30), rel=1e-6)
    out["loss_gradient_penalty"].backward()
    # d/dw (‖w‖ - t)² = 2(‖w‖ - t) w / ‖w‖
    expected = 10.0 * 2 * (math.sqrt(30) - target) * w / math.sqrt(30)
    assert torch.allclose(disc.module.w.grad, expected, rtol=1e-4)


def test_gradient_penalty_is_per_sample_on_expert_inputs():
    disc = TensorDictModule(Quadratic(2.0), ["observation"], ["logits"])
    expert = TensorDict({"observation": torch.tensor([[1.0, 0.0], [0.0, 2.0], [3.0, 4.0]])}, [3])
    policy = TensorDict({"observation": torch.zeros(3, 2)}, [3])
    out = DiscriminatorLoss(disc, gradient_penalty=1.0, gp_mode="expert")(data(expert, policy))
    norms = torch.tensor([2.0, 4.0, 10.0])
    assert out["loss_gradient_penalty"].item() == pytest.approx(((norms - 1) ** 2).mean().item(), rel=1e-6)
    # a penalty on the batch gradient's norm (or per element) would give another number
    assert out["loss_gradient_penalty"].item() != pytest.approx(((norms.pow(2).sum().sqrt() - 1) ** 2).item())


def test_interpolates_lie_between_expert_and_policy():
    seen = []

    class Recorder(nn.Module):
        def forward(self, observation):
            seen.append(observation.detach().clone())
            return observation.sum(-1, keepdim=True)

    disc = TensorDictModule(Recorder(), ["observation"], ["logits"])
    expert = TensorDict({"observation": torch.ones(50, 1)}, [50])
    policy = TensorDict({"observation": torch.zeros(80, 1)}, [80])
    torch.manual_seed(0)
    DiscriminatorLoss(disc, gradient_penalty=1.0)(data(expert, policy))
    points = seen[0][130:]  # after the 50 expert and 80 policy rows
    assert points.shape == (50, 1)  # min(N_E, N_π) pairs
    assert (points >= 0).all() and (points <= 1).all() and points.std() > 0.1  # one ε per sample


def test_gradient_penalty_with_discrete_actions_interpolates_one_hots():
    disc = make_discriminator(3, Categorical(4), input="state_action", hidden_sizes=())
    linear = disc.module.mlp[0]
    with torch.no_grad():
        linear.weight.copy_(torch.tensor([[1.0, 2.0, 0.0, 0.0, 1.0, -1.0, 2.0]]))
    expert = TensorDict({"observation": torch.randn(6, 3), "action": torch.randint(4, (6,))}, [6])
    policy = TensorDict({"observation": torch.randn(6, 3), "action": torch.randint(4, (6,))}, [6])
    for mode in ("interpolate", "expert"):
        out = DiscriminatorLoss(disc, gradient_penalty=1.0, gp_target=0.0, gp_mode=mode)(data(expert, policy))
        assert out["loss_gradient_penalty"].item() == pytest.approx(1 + 4 + 0 + 0 + 1 + 1 + 4, rel=1e-5)


def test_entropy_bonus_and_weight_decay():
    disc = linear(torch.zeros(5), b=0.0)
    with torch.no_grad():
        disc.module.w.copy_(torch.zeros(5))
    out = DiscriminatorLoss(disc, entropy_bonus=0.1, weight_decay=0.0)(data(group(4), group(4)))
    assert out["loss_entropy"].item() == pytest.approx(-0.1 * math.log(2))
    assert out["entropy"].item() == pytest.approx(math.log(2))
    disc = linear(torch.tensor([1.0, 2.0, 0.0, 0.0, 0.0]), b=3.0)
    out = DiscriminatorLoss(disc, weight_decay=0.2)(data(group(4), group(4)))
    assert out["loss_weight_decay"].item() == pytest.approx(0.5 * 0.2 * (1 + 4 + 9))
    out["loss_weight_decay"].backward()
    assert torch.allclose(disc.module.w.grad, 0.2 * disc.module.w.detach())


def test_contract_loss_terms_require_grad_and_diagnostics_are_detached():
    disc = make_discriminator(3, 2)
    loss = DiscriminatorLoss(
        disc, gradient_penalty=1.0, entropy_bonus=0.01, weight_decay=1e-3, input="state_action"
    )
    out = loss(data(group(8), group(8)))
    names = set(out.keys())
    assert {"loss_discriminator", "loss_gradient_penalty", "loss_entropy", "loss_weight_decay"} <= names
    for name in names:
        value = out[name]
        assert value.shape == ()
        assert value.requires_grad == name.startswith("loss_"), name
    # terms that are off are absent, not zeros without a graph
    assert set(DiscriminatorLoss(disc)(data(group(2), group(2))).keys()) == {
        "loss_discriminator",
        "expert_accuracy",
        "policy_accuracy",
        "expert_logit_mean",
        "policy_logit_mean",
    }


def test_without_diagnostics_the_loss_terms_are_the_same():
    disc = make_discriminator(3, 2)
    options = dict(gradient_penalty=1.0, entropy_bonus=0.01, weight_decay=1e-3)
    batch = data(group(8), group(8))
    torch.manual_seed(3)
    full = DiscriminatorLoss(disc, **options)(batch)
    torch.manual_seed(3)  # the same interpolation coefficients
    lean = DiscriminatorLoss(disc, diagnostics=False, **options)(batch)
    assert set(lean.keys()) == {"loss_discriminator", "loss_gradient_penalty", "loss_entropy", "loss_weight_decay"}
    for name in lean.keys():
        assert torch.equal(lean[name], full[name]), name


def test_inputs_are_not_modified_and_batch_shapes_may_differ():
    disc = make_discriminator(3, Categorical(4), input="state_action_next")
    expert = TensorDict(
        {
            "observation": torch.randn(10, 3),
            "action": torch.randint(4, (10,)),
            "next": {"observation": torch.randn(10, 3)},
            "logits": torch.randn(10, 4),
        },
        [10],
    )
    policy = TensorDict(
        {
            "observation": torch.randn(2, 5, 3),
            "action": torch.randint(4, (2, 5)),
            "next": {"observation": torch.randn(2, 5, 3)},
        },
        [2, 5],
    )
    batch = data(expert, policy)
    before = batch.clone()
    out = DiscriminatorLoss(disc, gradient_penalty=10.0)(batch)
    assert torch.isfinite(out["loss_gradient_penalty"])
    assert (batch == before).all()  # the policy's own "logits" entry and the int actions survive


def test_set_keys_and_input_validation():
    disc = make_discriminator(3, 2, input="state_action", observation_key="obs")
    with pytest.raises(ValueError, match="discriminator reads"):
        DiscriminatorLoss(disc, input="state_action")
    loss = DiscriminatorLoss(disc)  # input=None: whatever the discriminator reads
    loss.set_keys(expert="demos", policy="learner", observation="obs")

    def g(n):
        return TensorDict({"obs": torch.randn(n, 3), "action": torch.randn(n, 2)}, [n])

    out = loss(TensorDict({"demos": g(4), "learner": g(4)}, []))
    assert torch.isfinite(out["loss_discriminator"])
    checked = DiscriminatorLoss(make_discriminator(3, 2), input="state_action")
    with pytest.raises(ValueError, match="discriminator reads"):
        checked.set_keys(observation="obs")  # the discriminator still reads "observation"
    with pytest.raises(ValueError, match="loss must be one of"):
        DiscriminatorLoss(disc, loss="hinge")
    with pytest.raises(ValueError, match="gp_mode"):
        DiscriminatorLoss(disc, gp_mode="policy")


@pytest.mark.parametrize(
    "name, gp", [("logistic", 0.0), ("ap", 1.0), ("unhinged", 0.0), ("wasserstein", 10.0)]
)
def test_it_learns_two_gaussians(name, gp):
    torch.manual_seed(0)
    disc = make_discriminator(2, 2, input="state_action", hidden_sizes=(32,))
    loss = DiscriminatorLoss(disc, loss=name, gradient_penalty=gp)
    optim = torch.optim.Adam(disc.parameters(), lr=1e-2)
    for _ in range(300):
        out = loss(data(group(64, 2, 2, shift=1.0), group(64, 2, 2, shift=-1.0)))
        optim.zero_grad()
        sum(v for k, v in out.items() if k.startswith("loss_")).backward()
        optim.step()
    with torch.no_grad():
        out = loss(data(group(2000, 2, 2, shift=1.0), group(2000, 2, 2, shift=-1.0)))
    # the Bayes accuracy of N(±1, I) in 4 dims is Φ(2) ≈ 0.977
    assert out["expert_accuracy"] > 0.9 and out["policy_accuracy"] > 0.9, (name, out)
    assert out["expert_logit_mean"] > 0 > out["policy_logit_mean"]


def test_gradient_penalty_through_a_non_differentiable_encoder():
    """The Doors egocentric encoder decodes the grid (argmax): no gradient reaches the observation,
    so the penalty covers the action alone, and a state-only discriminator is a clear error."""
    import pytest
    import torch
    from tensordict import TensorDict

    from ilrl.envs import DoorsEnv
    from ilrl.modules import DoorsEgocentricEncoder, make_discriminator
    from ilrl.objectives import DiscriminatorLoss

    env = DoorsEnv(8)
    td = env.rollout(2).reshape(-1)
    pair = TensorDict({"expert": td, "policy": td.clone()}, [])
    state_action = make_discriminator(225, env.action_spec_unbatched, input="state_action",
                                      encoder=DoorsEgocentricEncoder())
    out = DiscriminatorLoss(state_action, gradient_penalty=10.0)(pair)
    assert torch.isfinite(out["loss_gradient_penalty"])
    state_only = make_discriminator(225, input="state", encoder=DoorsEgocentricEncoder())
    with pytest.raises(ValueError, match="non-differentiable"):
        DiscriminatorLoss(state_only, gradient_penalty=10.0)(pair)


@pytest.mark.parametrize("mode", ["interpolate", "expert"])
@pytest.mark.parametrize("grad", [True, False])
@pytest.mark.parametrize("input", ["state_action", "state_action_next"])
def test_concatenated_inputs_path_matches_per_key_columns(mode, grad, input):
    """A make_discriminator network on float inputs is fed one concatenated column (its MLP called
    directly); a hooked copy takes the per-key path: same outputs and parameter gradients."""
    torch.manual_seed(0)
    disc = make_discriminator(4, 2, input=input, hidden_sizes=(16, 16))
    hooked = make_discriminator(4, 2, input=input, hidden_sizes=(16, 16))
    hooked.load_state_dict(disc.state_dict())
    hooked.register_forward_hook(lambda module, args, out: out)

    def group(n, shift):
        return TensorDict({"observation": torch.randn(n, 4) + shift, "action": torch.randn(n, 2),
                           "next": {"observation": torch.randn(n, 4)}}, [n])

    batch = data(group(12, 1.0), group(9, -1.0))
    flat = DiscriminatorLoss(disc, gradient_penalty=10.0, gp_mode=mode, entropy_bonus=0.1)
    per_key = DiscriminatorLoss(hooked, gradient_penalty=10.0, gp_mode=mode, entropy_bonus=0.1)
    assert flat._flat_mlp(flat._prepare(batch["expert"]), flat._prepare(batch["policy"])) is not None
    assert per_key._flat_mlp(per_key._prepare(batch["expert"]), per_key._prepare(batch["policy"])) is None
    outs = []
    for loss in (flat, per_key):
        torch.manual_seed(1)
        with torch.set_grad_enabled(grad):
            out = loss(batch)
        if grad:
            total = sum(v for k, v in out.items() if k.startswith("loss_"))
            total.backward()
        outs.append(out)
    assert set(outs[0].keys()) == set(outs[1].keys())
    for key in outs[1].keys():
        torch.testing.assert_close(outs[0][key], outs[1][key], rtol=1e-5, atol=1e-6)
    if grad:
        for p, q in zip(disc.parameters(), hooked.parameters()):
            torch.testing.assert_close(p.grad, q.grad, rtol=1e-5, atol=1e-6)


def test_in_keys_name_each_group_copy_of_the_discriminator_inputs():
    loss = DiscriminatorLoss(make_discriminator(3, 2, input="state_action_next"))
    reads = [("observation",), ("action",), ("next", "observation")]
    assert loss.in_keys == [("expert", *k) for k in reads] + [("policy", *k) for k in reads]
    loss.set_keys(expert="demo")
    assert loss.in_keys[0] == ("demo", "observation")
