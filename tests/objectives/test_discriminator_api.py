"""DiscriminatorLoss's public building blocks (groups, logits, margin_loss, risks, penalty_points,
gradient_penalty_loss, logit_diagnostics): their contracts, their error messages, and their
agreement with ``forward``'s fused pass; the callable margin loss; and RILCoLoss built on them."""

import inspect
import math
import re

import pytest
import torch
from linear_discriminator import linear  # tests/objectives, on pytest's path
from tensordict import TensorDict
from torchrl.data import Categorical

from ilrl.modules.discriminators import make_airl_reward_net, make_airl_shaping_net, make_discriminator
from ilrl.objectives import AIRLLoss, DiscriminatorLoss, RILCoLoss, rilco
from ilrl.objectives import functional as Fn

LOSSES = sorted(Fn.MARGIN_LOSSES)


def group(*shape, obs_dim=3, act_dim=2, shift=0.0):
    return TensorDict({"observation": torch.randn(*shape, obs_dim) + shift,
                       "action": torch.randn(*shape, act_dim) + shift}, list(shape))


def data(expert, policy):
    return TensorDict({"expert": expert, "policy": policy}, [])


# -- groups: missing, malformed and empty groups and keys ---------------------------------------


def test_a_missing_group_is_named_with_the_groups_and_keys_the_loss_reads():
    loss = DiscriminatorLoss(make_discriminator(3, 2, input="state_action_next"))
    with pytest.raises(KeyError) as error:
        loss(TensorDict({"expert": group(4)}, []))
    message = error.value.args[0]
    assert "lacks 'policy'" in message and "'expert' and 'policy'" in message
    assert "['observation', 'action', ('next', 'observation')]" in message  # the keys each group must hold
    assert "it holds ['expert']" in message
    with pytest.raises(KeyError, match="lacks 'expert' and 'policy'"):
        loss(TensorDict({"demos": group(4)}, []))
    loss.set_keys(expert="demos", policy="learner")
    with pytest.raises(KeyError, match="'demos' and 'learner'.*lacks 'learner'"):
        loss(TensorDict({"demos": group(4)}, []))


@pytest.mark.parametrize("method", ["forward", "risks", "groups"])
def test_malformed_or_empty_groups_are_value_errors(method):
    loss = DiscriminatorLoss(make_discriminator(3, 2))
    call = getattr(loss, method)
    with pytest.raises(ValueError, match="'policy' is a Tensor"):
        call(TensorDict({"expert": group(4), "policy": torch.zeros(4, 3)}, []))
    with pytest.raises(ValueError, match=r"'expert' holds no transition \(batch size \[0\]\)"):
        call(data(group(0), group(4)))
    with pytest.raises(KeyError, match="lacks 'policy'"):
        call(TensorDict({"expert": group(4)}, []))


def test_a_missing_input_key_is_named_with_its_group():
    loss = DiscriminatorLoss(make_discriminator(3, 2, input="state_action"), gradient_penalty=1.0)
    no_action = TensorDict({"observation": torch.randn(4, 3)}, [4])
    with pytest.raises(KeyError) as error:
        loss(data(group(4), no_action))
    message = error.value.args[0]
    assert "the 'policy' group lacks 'action'" in message
    assert "it reads ['observation', 'action']" in message and "the group holds ['observation']" in message
    with pytest.raises(KeyError, match="the 'expert' group lacks 'action'"):
        loss.penalty_points(no_action, group(4))
    with pytest.raises(KeyError, match="a group lacks 'action'"):
        loss.logits(no_action)
    with pytest.raises(KeyError, match="lacks 'action'"):
        loss.risks(data(no_action, group(4)))


def test_airl_and_rilco_name_a_missing_group_too():
    g, h = make_airl_reward_net(3, 2), make_airl_shaping_net(3)
    with pytest.raises(KeyError, match="lacks 'policy'"):
        AIRLLoss(g, h, gamma=0.99)(TensorDict({"expert": group(4)}, []))
    loss = RILCoLoss(make_discriminator(3, 2), make_discriminator(3, 2))
    with pytest.raises(KeyError, match="lacks 'policy'"):
        loss(TensorDict({"expert": group(2, 4)}, []))
    loss.set_keys(policy="learner")  # the renamed group is the one named
    with pytest.raises(KeyError, match="lacks 'learner'"):
        loss(TensorDict({"expert": group(2, 4), "policy": group(4)}, []))


def test_rilco_names_a_key_missing_from_its_candidates():
    loss = RILCoLoss(make_discriminator(3, 2), make_discriminator(3, 2))
    candidates = TensorDict({"observation": torch.randn(2, 8, 3)}, [2, 8])
    with pytest.raises(KeyError, match="lacks 'action'"):
        loss(TensorDict({"expert": group(2, 4), "candidates": candidates, "policy": group(4)}, []))


# -- the margin loss: named or callable ----------------------------------------------------------


@pytest.mark.parametrize("name", ["logistic", "ap", "wasserstein", "sigmoid"])
@pytest.mark.parametrize("gp_mode", ["interpolate", "expert"])
def test_a_callable_loss_equals_the_named_loss_with_the_same_function(name, gp_mode):
    disc = make_discriminator(3, 2)
    batch = data(group(8), group(6))
    outs = []
    for loss in (name, Fn.MARGIN_LOSSES[name]):
        torch.manual_seed(0)
        outs.append(DiscriminatorLoss(disc, loss=loss, gradient_penalty=10.0, gp_mode=gp_mode,
                                      entropy_bonus=0.1, policy_weight=0.5)(batch))
    assert list(outs[0].keys()) == list(outs[1].keys())
    for key in outs[0].keys():
        assert torch.equal(outs[0][key], outs[1][key]), key


def test_a_callable_loss_has_its_closed_form():
    """Squared loss ℓ(m) = (1 - m)² on constant logits b: loss = (1 - b)² + (1 + b)²."""
    loss = DiscriminatorLoss(linear(torch.zeros(5), b=0.3), loss=lambda m: (1 - m) ** 2)
    out = loss(data(group(4), group(7)))
    assert out["loss_discriminator"].item() == pytest.approx(0.7**2 + 1.3**2, rel=1e-6)
    assert loss.margin_loss(torch.tensor([2.0])).item() == 1.0
    # RILCoLoss passes a callable on to its per-classifier losses
    square = RILCoLoss(make_discriminator(3, 2), make_discriminator(3, 2), loss=lambda m: (1 - m) ** 2)
    assert square.risks[0].margin_loss(torch.tensor([3.0])).item() == 4.0


@pytest.mark.parametrize("bad", ["hinge", 3, None])
def test_an_unknown_loss_names_the_options(bad):
    with pytest.raises(ValueError) as error:
        DiscriminatorLoss(make_discriminator(3, 2), loss=bad)
    message = str(error.value)
    assert message.startswith("loss must be one of") and "or a callable" in message
    assert all(name in message for name in LOSSES) and repr(bad) in message


# -- logits ---------------------------------------------------------------------------------------


def test_logits_flatten_the_batch_and_match_the_discriminator():
    disc = make_discriminator(3, Categorical(4), input="state_action")
    loss = DiscriminatorLoss(disc)
    policy = TensorDict({"observation": torch.randn(2, 5, 3), "action": torch.randint(4, (2, 5))}, [2, 5])
    z = loss.logits(policy)
    assert z.shape == (10, 1) and z.requires_grad
    torch.testing.assert_close(z, disc(policy.clone())["logits"].reshape(10, 1))
    expert = TensorDict({"observation": torch.randn(7, 3), "action": torch.randint(4, (7,))}, [7])
    z_expert, z_policy = loss.logits(expert, policy)  # one pass over both
    assert z_expert.shape == (7, 1) and z_policy.shape == (10, 1)
    torch.testing.assert_close(z_expert, loss.logits(expert))
    torch.testing.assert_close(z_policy, z)
    assert len(loss.logits(expert, policy, expert)) == 3


# -- risks ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", LOSSES)
@pytest.mark.parametrize("weights", [(1.0, 1.0), (0.3, 2.0)])
def test_risks_recombine_into_loss_discriminator(name, weights):
    torch.manual_seed(0)
    loss = DiscriminatorLoss(make_discriminator(3, 2), loss=name, expert_weight=weights[0], policy_weight=weights[1])
    batch = data(group(9), group(3, 4))
    expert_risk, policy_risk = loss.risks(batch)
    assert expert_risk.shape == () and expert_risk.requires_grad
    torch.testing.assert_close(weights[0] * expert_risk + weights[1] * policy_risk,
                               loss(batch)["loss_discriminator"], rtol=1e-6, atol=1e-7)
    z_expert, z_policy = loss.logits(batch["expert"], batch["policy"])
    torch.testing.assert_close(expert_risk, loss.margin_loss(z_expert).mean())
    torch.testing.assert_close(policy_risk, loss.margin_loss(-z_policy).mean())


def test_risks_closed_form_on_a_tiny_case():
    """z = s₀ + a₀ on two expert and one policy sample; the unhinged loss ℓ(m) = 1 - m:
    expert_risk = mean(1 - z_E), policy_risk = 1 + z_π."""
    loss = DiscriminatorLoss(linear([1.0, 0.0, 1.0]), loss="unhinged")
    expert = TensorDict({"observation": torch.tensor([[1.0, 5.0], [2.0, -1.0]]),
                         "action": torch.tensor([[0.5], [-1.5]])}, [2])  # z = 1.5, 0.5
    policy = TensorDict({"observation": torch.tensor([[-1.0, 0.0]]), "action": torch.tensor([[0.25]])}, [1])  # z = -.75
    expert_risk, policy_risk = loss.risks(data(expert, policy))
    assert expert_risk.item() == pytest.approx(1 - 1.0)
    assert policy_risk.item() == pytest.approx(1 - 0.75)
    logistic = DiscriminatorLoss(linear([1.0, 0.0, 1.0]), loss="logistic")
    expert_risk, policy_risk = logistic.risks(data(expert, policy))
    assert expert_risk.item() == pytest.approx((math.log1p(math.exp(-1.5)) + math.log1p(math.exp(-0.5))) / 2)
    assert policy_risk.item() == pytest.approx(math.log1p(math.exp(-0.75)))


# -- penalty points and the gradient penalty ------------------------------------------------------


@pytest.mark.parametrize("gp_mode", ["interpolate", "expert"])
@pytest.mark.parametrize("grad", [True, False])
@pytest.mark.parametrize("hooked", [False, True])  # the fused concatenated path, and the per-key one
def test_gradient_penalty_loss_equals_forwards_term_for_the_same_seed(gp_mode, grad, hooked):
    disc = make_discriminator(3, 2, input="state_action_next", hidden_sizes=(16,))
    if hooked:
        disc.register_forward_hook(lambda module, args, out: out)
    loss = DiscriminatorLoss(disc, gradient_penalty=10.0, gp_target=0.5, gp_mode=gp_mode)
    expert, policy = group(9), group(2, 3)
    for g in (expert, policy):
        g.set(("next", "observation"), torch.randn(*g.batch_size, 3))
    with torch.set_grad_enabled(grad):
        torch.manual_seed(1)
        out = loss(data(expert, policy))
        torch.manual_seed(1)
        points = loss.penalty_points(expert, policy)
        penalty, norm = loss.gradient_penalty_loss(points)
    assert norm.shape == ((9,) if gp_mode == "expert" else (6,))
    assert penalty.requires_grad == grad and norm.requires_grad == grad
    torch.testing.assert_close(penalty, out["loss_gradient_penalty"], rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(norm.mean(), out["gradient_norm"], rtol=1e-5, atol=1e-6)
    if grad:  # it trains the discriminator as forward's term does
        (weight,) = [p for name, p in disc.named_parameters() if name.endswith("0.weight")]
        (ours,) = torch.autograd.grad(penalty, weight)
        (theirs,) = torch.autograd.grad(out["loss_gradient_penalty"], weight)
        torch.testing.assert_close(ours, theirs, rtol=1e-4, atol=1e-6)


def test_gradient_penalty_closed_form_on_a_linear_discriminator():
    """∇_x z = w at every point, so every norm is ‖w‖ = √30."""
    w = torch.tensor([3.0, 0.0, -4.0, 1.0, 2.0])
    loss = DiscriminatorLoss(linear(w), gradient_penalty=10.0, gp_target=2.0)
    points = loss.penalty_points(group(7), group(5))
    penalty, norm = loss.gradient_penalty_loss(points)
    torch.testing.assert_close(norm, torch.full((5,), math.sqrt(30)))
    assert penalty.item() == pytest.approx(10.0 * (math.sqrt(30) - 2.0) ** 2, rel=1e-5)
    # given the points' logits from one pass with the other groups: the same penalty
    z_expert, z_policy, z_points = loss.logits(group(7), group(5), points)
    penalty_again, _ = loss.gradient_penalty_loss(points, z_points)
    assert torch.equal(penalty, penalty_again)
    zero = DiscriminatorLoss(linear(w))  # the coefficient is honoured, 0 included
    assert zero.gradient_penalty_loss(zero.penalty_points(group(3), group(3)))[0].item() == 0.0


def test_penalty_points_interpolate_between_the_groups():
    loss = DiscriminatorLoss(make_discriminator(1, Categorical(3), input="state_action"), gradient_penalty=1.0)
    expert = TensorDict({"observation": torch.ones(50, 1), "action": torch.zeros(50, dtype=torch.long)}, [50])
    policy = TensorDict({"observation": torch.zeros(80, 1), "action": torch.full((80,), 2)}, [80])
    torch.manual_seed(0)
    points = loss.penalty_points(expert, policy)
    assert points.batch_size == (50,)  # min(N_E, N_π) pairs
    eps = points["observation"].detach().squeeze(-1)
    assert (eps >= 0).all() and (eps <= 1).all() and eps.std() > 0.1  # one ε per sample
    # discrete actions are interpolated as one-hot vectors, with the same ε
    expected = torch.stack([eps, torch.zeros(50), 1 - eps], -1)
    torch.testing.assert_close(points["action"].detach(), expected)
    assert points["observation"].requires_grad and points["action"].requires_grad
    torch.manual_seed(0)
    assert torch.equal(loss.penalty_points(expert, policy)["observation"], points["observation"])  # the torch RNG
    at_expert = DiscriminatorLoss(loss.discriminator, gradient_penalty=1.0, gp_mode="expert")
    points = at_expert.penalty_points(expert, policy)
    assert points.batch_size == (50,) and torch.equal(points["observation"].detach(), expert["observation"])
    assert torch.equal(points["action"].detach(), torch.eye(3)[torch.zeros(50, dtype=torch.long)])


def test_airl_penalty_points_keep_log_prob_and_flags_as_data():
    g, h = make_airl_reward_net(3, 2), make_airl_shaping_net(3)
    loss = AIRLLoss(g, h, gamma=0.99, gradient_penalty=10.0)

    def agroup(n, done):
        return TensorDict({"observation": torch.randn(n, 3), "action": torch.randn(n, 2),
                           "action_log_prob": torch.randn(n),
                           "next": {"observation": torch.randn(n, 3),
                                    "terminated": torch.full((n, 1), done)}}, [n])

    expert, policy = agroup(6, True), agroup(6, False)
    torch.manual_seed(2)
    points = loss.penalty_points(expert, policy)
    assert not points["action_log_prob"].requires_grad and points["observation"].requires_grad
    eps = points["action_log_prob"] - policy["action_log_prob"]  # interpolated, as data
    eps = eps / (expert["action_log_prob"] - policy["action_log_prob"])
    assert torch.equal(points["next", "terminated"].squeeze(-1), eps >= 0.5)  # the nearer endpoint's flag
    torch.manual_seed(2)
    out = loss(data(expert, policy))
    torch.manual_seed(2)
    penalty, _ = loss.gradient_penalty_loss(loss.penalty_points(expert, policy))
    torch.testing.assert_close(penalty, out["loss_gradient_penalty"], rtol=1e-5, atol=1e-6)


def test_gradient_penalty_loss_needs_points_requiring_grad():
    loss = DiscriminatorLoss(make_discriminator(3, 2), gradient_penalty=1.0)
    with pytest.raises(ValueError, match="build them with penalty_points"):
        loss.gradient_penalty_loss(group(4))


# -- diagnostics ----------------------------------------------------------------------------------


def test_logit_diagnostics_are_forwards():
    torch.manual_seed(0)
    loss = DiscriminatorLoss(make_discriminator(3, 2), gradient_penalty=1.0)
    batch = data(group(8), group(5))
    out = loss(batch)
    stats = loss.logit_diagnostics(*loss.logits(batch["expert"], batch["policy"]))
    assert list(stats) == ["expert_accuracy", "policy_accuracy", "expert_logit_mean", "policy_logit_mean"]
    for name, value in stats.items():
        assert not value.requires_grad and value.shape == ()
        torch.testing.assert_close(value, out[name])
    stats = loss.logit_diagnostics(torch.tensor([[1.0], [-2.0], [3.0], [4.0]]), torch.tensor([[-1.0], [1.0]]))
    assert {k: v.item() for k, v in stats.items()} == {
        "expert_accuracy": 0.75, "policy_accuracy": 0.5, "expert_logit_mean": 1.5, "policy_logit_mean": 0.0}


# -- a loss written on the public API alone --------------------------------------------------------


def test_forward_is_the_sum_of_its_building_blocks():
    """loss_discriminator and loss_gradient_penalty rebuilt from the public methods, in one pass."""
    torch.manual_seed(0)
    loss = DiscriminatorLoss(make_discriminator(3, 2), loss="ap", gradient_penalty=10.0, expert_weight=0.5)
    batch = data(group(8), group(6))
    torch.manual_seed(3)
    out = loss(batch)
    torch.manual_seed(3)
    expert, policy = loss.groups(batch)
    points = loss.penalty_points(expert, policy)
    z_expert, z_policy, z_points = loss.logits(expert, policy, points)
    risk = 0.5 * loss.margin_loss(z_expert).mean() + loss.margin_loss(-z_policy).mean()
    penalty, norm = loss.gradient_penalty_loss(points, z_points)
    torch.testing.assert_close(risk, out["loss_discriminator"])
    torch.testing.assert_close(penalty, out["loss_gradient_penalty"], rtol=1e-5, atol=1e-6)


def test_rilco_uses_only_the_public_building_blocks():
    source = inspect.getsource(rilco.RILCoLoss)
    assert not re.search(r"risk\._\w+|risks\[\d\]\._\w+", source)
    assert "Fn." not in source and ".pow(2)" not in source  # no second penalty (or risk) block
