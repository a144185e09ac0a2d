"""RILCoLoss: co-pseudo-labelling, closed forms, the λ = 0 (GAIL) limit, the λ schedule, the
TorchRL contract, the shared reward network, and an "it learns" test on a toy noisy mixture.

ℓ(z) + ℓ(-z) = const for each symmetric loss is a property test of the functional losses
(tests/objectives/test_discriminator.py::test_symmetry_property); here the property is checked
where RIL-Co relies on it: the risk against the mixture decomposes as the paper's lemma says."""

import math

import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn

from ilrl.modules import make_discriminator
from ilrl.objectives import DiscriminatorLoss, RILCoLoss
from ilrl.objectives import functional as Fn
from ilrl.objectives.rilco import (
    CoClassifierLogits,
    CoTrainingBatches,
    candidate_pool,
    pseudo_label_indices,
    pseudo_label_quality,
)
from ilrl.rewards import DiscriminatorReward, gail_reward

SYMMETRIC = sorted(Fn.SYMMETRIC_LOSS_CONSTANTS)


def linear(weight: float, bias: float, key="observation") -> TensorDictModule:
    """g(s) = weight·s + bias on a 1-d observation: logits we can compute by hand."""
    net = nn.Linear(1, 1)
    with torch.no_grad():
        net.weight.fill_(weight)
        net.bias.fill_(bias)
    return TensorDictModule(net, [key], ["logits"])


def states(*rows) -> TensorDict:
    x = torch.tensor(rows, dtype=torch.float32).unsqueeze(-1)
    return TensorDict({"observation": x}, list(x.shape[:-1]))


def batch(expert, candidates, policy) -> TensorDict:
    return TensorDict({"expert": states(*expert), "candidates": states(*candidates), "policy": states(*policy)}, [])


def group(*shape, dim=2, loc=0.0):
    return TensorDict({"observation": torch.randn(*shape, dim) + loc, "action": torch.randn(*shape, 1)}, list(shape))


# -- co-pseudo-labelling ------------------------------------------------------------------------


def test_pseudo_labels_are_the_most_confident_non_experts():
    scores = torch.tensor([0.3, -2.0, -0.1, -5.0, 1.0, -1.0])
    assert pseudo_label_indices(scores, 2).tolist() == [3, 1]
    assert pseudo_label_indices(scores, 10).tolist() == [3, 1, 5, 2]  # all below 0, lowest first
    assert pseudo_label_indices(scores, 10, threshold=-1.5).tolist() == [3, 1]
    assert pseudo_label_indices(torch.ones(4), 3).numel() == 0


def test_pseudo_labels_on_a_toy_mixture_with_known_labels():
    """A classifier that ranks by x picks non-expert samples (x < 0 region) of a 70/30 mixture:
    with the budget below the non-expert count, every pick is non-expert and they are the lowest."""
    torch.manual_seed(0)
    expert, non_expert = torch.randn(700) * 0.5 + 2.0, torch.randn(300) * 0.5 - 2.0
    x = torch.cat([expert, non_expert])
    labels = torch.cat([torch.ones(700), torch.zeros(300)]).bool()
    index = pseudo_label_indices(x, 128)  # the classifier's logit is x itself
    assert index.numel() == 128 and not labels[index].any()
    assert torch.equal(x[index], x[~labels].sort().values[:128])


def test_pseudo_label_quality_on_a_toy_mixture_with_known_labels():
    """Scores -3, -2, -1 on three non-expert samples, -0.5 on an expert one, 1-6 on the rest: four
    are below 0, three of them non-expert; with every candidate drawn the two picks are the two
    lowest, both non-expert. A scorer that inverts the labels picks experts only."""
    scores = torch.tensor([-3.0, -2.0, -1.0, -0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    nonexpert = torch.tensor([True, True, True, False, True] + [False] * 5)
    q = pseudo_label_quality(scores, nonexpert, size=2, candidates=10, draws=3)
    assert q == pytest.approx({"labelled_nonexpert": 0.4, "threshold_precision": 0.75, "threshold_recall": 0.75,
                               "picks": 2.0, "pick_precision": 1.0})
    inverted = pseudo_label_quality(-scores, nonexpert, size=2, candidates=10, draws=3)
    assert inverted["pick_precision"] == 0.0 and inverted["picks"] == 2.0
    none = pseudo_label_quality(scores.abs(), nonexpert, size=2, candidates=10, draws=2)
    assert none["picks"] == 0.0 and math.isnan(none["pick_precision"]) and math.isnan(none["threshold_precision"])
    # partial draws: the picks are still the lowest of each draw, so drawn at random they mix both sources
    partial = pseudo_label_quality(scores, nonexpert, size=1, candidates=5, draws=200,
                                   generator=torch.Generator().manual_seed(0))
    assert 0.6 < partial["pick_precision"] < 1.0 and partial["picks"] <= 1.0
    with pytest.raises(ValueError, match="differ in size"):
        pseudo_label_quality(scores, nonexpert[:3], size=2, candidates=10)
    # where the expert picks lie: the inverted scorer picks the two top experts, 6.0 in the group and 5.0 not
    group = torch.zeros(10, dtype=torch.bool)
    group[9] = True
    assert pseudo_label_quality(-scores, nonexpert, size=2, candidates=10, draws=3,
                                expert_group=group)["expert_picks_in_group"] == 0.5
    assert math.isnan(pseudo_label_quality(scores, nonexpert, size=2, candidates=10, draws=1,
                                           expert_group=group)["expert_picks_in_group"])  # no expert picked
    with pytest.raises(ValueError, match="expert_group has 3"):
        pseudo_label_quality(scores, nonexpert, size=2, candidates=10, expert_group=group[:3])


def test_each_classifier_learns_from_the_other_ones_picks():
    """g1 labels nothing non-expert (constant +1), g2 = -s labels every positive s non-expert:
    only g1's risk gets pseudo-labels (picked by g2 from its candidate row), g2's is plain GAIL."""
    g1, g2 = linear(0.0, 1.0), linear(-1.0, 0.0)
    loss = RILCoLoss(g1, g2, loss="unhinged", mixture=0.5, pseudo_label_size=2)
    out = loss(batch(expert=[[0.0, 0.0], [1.0, 2.0]], candidates=[[5.0, 6.0, 7.0], [3.0, -1.0, 4.0]],
                     policy=[0.5, 1.5]))
    assert out["pseudo_labels1"].item() == 2 and out["pseudo_labels2"].item() == 0
    # g1 is constant, so its risk is ℓ(1) + (1-λ)ℓ(-1) + λℓ(-1) = 0 + 2
    assert out["loss_classifier1"].item() == pytest.approx(2.0)
    # g2's risk without pseudo-labels: mean ℓ(-s_E) + mean ℓ(s_π) with ℓ(m) = 1 - m
    assert out["loss_classifier2"].item() == pytest.approx((2 + 3) / 2 + ((1 - 0.5) + (1 - 1.5)) / 2)
    assert out["candidate_nonexpert_fraction"].item() == pytest.approx((0 + 2 / 3) / 2)


def test_closed_form_on_a_hand_computed_batch():
    """g1(s) = s, g2(s) = 2s - 1, unhinged ℓ(m) = 1 - m, λ = ½, one pseudo-label each.
    g1 scores candidates row 0 [-3, -1, 4]: picks s = -3 for g2; g2 scores row 1 [-2, .25, 1] as
    [-5, -.5, 1]: picks s = -2 for g1.
      R1 = mean ℓ([1, 2]) + ½ mean ℓ(-[-1, 0]) + ½ ℓ(-g1(-2)) = -0.5 + 0.25 - 0.5 = -0.75
      R2 = mean ℓ([0, -3]) + ½ mean ℓ(-[-3, -1]) + ½ ℓ(-g2(-3)) = 2.5 - 0.5 - 3 = -1.0"""
    loss = RILCoLoss(linear(1.0, 0.0), linear(2.0, -1.0), loss="unhinged", mixture=0.5, pseudo_label_size=1)
    out = loss(batch(expert=[[1.0, 2.0], [0.5, -1.0]], candidates=[[-3.0, -1.0, 4.0], [-2.0, 0.25, 1.0]],
                     policy=[-1.0, 0.0]))
    assert out["loss_classifier1"].item() == pytest.approx(-0.75)
    assert out["loss_classifier2"].item() == pytest.approx(-1.0)
    assert out["pseudo_labels1"].item() == 1 and out["pseudo_labels2"].item() == 1
    assert out["candidate_nonexpert_fraction"].item() == pytest.approx(2 / 3)
    assert out["expert_accuracy"].item() == pytest.approx((1.0 + 0.0) / 2)  # g1: [1, 2] > 0; g2: [0, -3]
    assert out["policy_accuracy"].item() == pytest.approx((0.5 + 1.0) / 2)  # g1: [-1, 0] < 0; g2: [-3, -1]
    assert out["mixture"].item() == 0.5


@pytest.mark.parametrize("name", sorted(Fn.MARGIN_LOSSES))
def test_mixture_zero_is_the_discriminator_loss_of_each_half(name):
    torch.manual_seed(0)
    g1, g2 = make_discriminator(2, 1), make_discriminator(2, 1)
    data = TensorDict({"expert": group(2, 16), "candidates": group(2, 40), "policy": group(12)}, [])
    out = RILCoLoss(g1, g2, loss=name, mixture=0.0, gradient_penalty=3.0, gp_mode="expert")(data)
    for k, g in enumerate((g1, g2)):
        gail = DiscriminatorLoss(g, loss=name, gradient_penalty=3.0, gp_mode="expert")(
            TensorDict({"expert": data["expert"][k], "policy": data["policy"]}, []))
        assert out[f"loss_classifier{k + 1}"].item() == gail["loss_discriminator"].item()
        if k == 0:
            penalty = gail["loss_gradient_penalty"]
        else:
            penalty = penalty + gail["loss_gradient_penalty"]
    assert out["loss_gradient_penalty"].item() == pytest.approx(penalty.item(), rel=1e-6)
    # without a candidates group nothing is pseudo-labelled: λ = ½ gives the same plain risks
    plain = RILCoLoss(g1, g2, loss=name, mixture=0.5)(data.exclude("candidates"))
    assert plain["loss_classifier1"].item() == pytest.approx(out["loss_classifier1"].item())
    assert plain["pseudo_labels1"].item() == 0


@settings(max_examples=60, deadline=None)
@given(
    name=st.sampled_from(SYMMETRIC + ["logistic"]),
    alpha=st.floats(0.5, 1.0),
    lam=st.floats(0.0, 0.95),
    seed=st.integers(0, 2**16),
)
def test_mixture_risk_decomposes_for_symmetric_losses(name, alpha, lam, seed):
    """For ℓ(z) + ℓ(-z) = K: R(g; αE + (1-α)N, λN + (1-λ)π) = α E_E ℓ(g) + (λ + α - 1) E_N ℓ(-g)
    + (1-λ) E_π ℓ(-g) + (1-α)K, the identity behind the paper's lemma (ρ_N's positive and
    negative terms merge); it fails for the logistic loss."""
    gen = torch.Generator().manual_seed(seed)
    z_e, z_n, z_p = (torch.randn(n, generator=gen, dtype=torch.float64) * 3 for n in (7, 5, 6))

    def ell(z):
        return Fn.margin_loss(z, name).mean()

    risk = alpha * ell(z_e) + (1 - alpha) * ell(z_n) + lam * ell(-z_n) + (1 - lam) * ell(-z_p)
    decomposed = alpha * ell(z_e) + (lam + alpha - 1) * ell(-z_n) + (1 - lam) * ell(-z_p)
    if name == "logistic":
        assert (risk - decomposed).item() > (1 - alpha) * 2 * 0.6931 - 1e-9  # ℓ(z) + ℓ(-z) >= 2 log 2
    else:
        assert (risk - decomposed).item() == pytest.approx((1 - alpha) * Fn.SYMMETRIC_LOSS_CONSTANTS[name], abs=1e-9)


# -- λ schedule and contract --------------------------------------------------------------------


def test_mixture_schedule_counts_training_updates_only():
    g1, g2 = make_discriminator(2, 1), make_discriminator(2, 1)
    loss = RILCoLoss(g1, g2, mixture=0.5, mixture_warmup_updates=4)
    assert [loss.mixture_at(t) for t in (0, 2, 4, 100)] == [0.0, 0.25, 0.5, 0.5]
    data = TensorDict({"expert": group(2, 4), "candidates": group(2, 8), "policy": group(4)}, [])
    seen = [loss(data)["mixture"].item() for _ in range(3)]
    assert seen == [0.0, 0.125, 0.25]
    with torch.no_grad():
        assert loss(data)["mixture"].item() == 0.375 and int(loss.updates) == 3  # no_grad: no step
    assert "updates" in loss.state_dict()  # checkpointed with the classifiers
    assert RILCoLoss(g1, g2).mixture_at(0) == 0.5  # no warm-up: RIL-Co's code, constant λ


def test_contract_set_keys_no_grad_and_detached_diagnostics():
    g1 = make_discriminator(2, 1, observation_key="obs")
    g2 = make_discriminator(2, 1, observation_key="obs")
    loss = RILCoLoss(g1, g2, gradient_penalty=10.0)
    loss.set_keys(expert="demos", candidates="pool", policy="learner", observation="obs")
    assert ("demos", "obs") in loss.in_keys and ("pool", "action") in loss.in_keys and ("learner", "obs") in loss.in_keys

    def g(*shape):
        return TensorDict({"obs": torch.randn(*shape, 2), "action": torch.randn(*shape, 1)}, list(shape))

    data = TensorDict({"demos": g(2, 8), "pool": g(2, 40), "learner": g(4, 3)}, [])  # policy [B, T]
    before = data.clone()
    out = loss(data)
    assert set(out.keys()) == set(loss.out_keys)
    for name, value in out.items():
        assert value.shape == () and value.requires_grad == name.startswith("loss_"), name
    assert (data == before).all()
    with torch.no_grad():
        quiet = loss(data)
    assert torch.isfinite(quiet["loss_gradient_penalty"]) and not quiet["loss_gradient_penalty"].requires_grad
    assert not any(isinstance(v, torch.device) for v in vars(loss).values())  # no stored device
    with pytest.raises(ValueError, match="batch \\[2, n\\]"):
        loss(TensorDict({"demos": g(8), "learner": g(4)}, []))
    with pytest.raises(ValueError, match="mixture"):
        RILCoLoss(g1, g2, mixture=1.0)
    with pytest.raises(ValueError, match="different keys"):
        RILCoLoss(g1, make_discriminator(2, 1))


def test_reward_module_shares_the_classifiers():
    g1, g2 = make_discriminator(2, 1), make_discriminator(2, 1)
    loss = RILCoLoss(g1, g2, loss="ap")
    td = group(6)
    z1, z2 = g1(td.clone())["logits"], g2(td.clone())["logits"]
    for combine, expected in (("mean", (z1 + z2) / 2), ("min", torch.minimum(z1, z2)), ("first", z1)):
        assert torch.allclose(loss.reward_module(combine)(td.clone())["logits"], expected)
    reward = DiscriminatorReward(loss.reward_module(), reward="gail")
    sample = td.clone().set(("next", "reward"), torch.zeros(6, 1))
    before = reward(sample.clone())["next", "reward"]
    assert torch.allclose(before, gail_reward((z1 + z2) / 2).detach())
    optim = torch.optim.SGD(loss.parameters(), lr=0.5)
    data = TensorDict({"expert": group(2, 8), "candidates": group(2, 16), "policy": group(8)}, [])
    out = loss(data)
    (out["loss_classifier1"] + out["loss_classifier2"]).backward()
    optim.step()
    assert not torch.allclose(reward(sample.clone())["next", "reward"], before)  # the same networks
    with pytest.raises(ValueError, match="combine"):
        CoClassifierLogits(g1, g2, combine="max")


def test_co_training_batches_use_two_disjoint_halves():
    demos = TensorDict({"observation": torch.arange(50.0).unsqueeze(-1)}, [50])
    batches = CoTrainingBatches(demos, batch_size=3, candidate_ratio=2, generator=torch.Generator().manual_seed(0))
    first, second = (set(h["observation"].flatten().tolist()) for h in batches.halves)
    assert not first & second and len(first | second) == 50
    for _ in range(5):
        sample = batches.sample()
        assert sample["expert"].batch_size == (2, 3) and sample["candidates"].batch_size == (2, 6)
        for k, half in enumerate((first, second)):
            rows = sample["expert"][k]["observation"].flatten().tolist() + sample["candidates"][k]["observation"].flatten().tolist()
            assert set(rows) <= half and len(set(rows)) == 9  # without replacement
    again = CoTrainingBatches(demos, batch_size=3, candidate_ratio=2, generator=torch.Generator().manual_seed(0))
    assert torch.equal(again.sample()["expert"]["observation"], CoTrainingBatches(
        demos, batch_size=3, candidate_ratio=2, generator=torch.Generator().manual_seed(0)).sample()["expert"]["observation"])
    pair = batches.fill(TensorDict({"expert": demos[:3], "policy": demos[:3]}, []))
    assert pair["expert"].batch_size == (2, 3) and pair["policy"].batch_size == (3,)


def test_co_training_batches_draw_candidates_from_late_steps_only():
    steps = torch.arange(60).remainder(20).unsqueeze(-1)  # three episodes of 20 steps
    demos = TensorDict({"observation": torch.arange(60.0).unsqueeze(-1), "step_count": steps}, [60])
    batches = CoTrainingBatches(demos, batch_size=4, candidate_ratio=3, candidate_min_step=5,
                                generator=torch.Generator().manual_seed(0))
    expert_steps = set()
    for _ in range(20):
        sample = batches.sample()
        assert sample["candidates"].batch_size == (2, 12)
        assert (sample["candidates"]["step_count"] >= 5).all()
        expert_steps |= set(sample["expert"]["step_count"].flatten().tolist())
        for k, half in enumerate(batches.halves):  # each group still comes from its own half
            rows = set(half["observation"].flatten().tolist())
            assert set(sample["candidates"][k]["observation"].flatten().tolist()) <= rows
            assert set(sample["expert"][k]["observation"].flatten().tolist()) <= rows
    assert expert_steps & set(range(5))  # the expert group still sees the episodes' first steps
    pool = candidate_pool(demos, 5)
    assert pool.sum() == 45 and candidate_pool(demos, 0) is None
    with pytest.raises(KeyError, match="step_count"):
        CoTrainingBatches(demos.exclude("step_count"), batch_size=4, candidate_min_step=5)
    with pytest.raises(ValueError, match="step 20 or later"):
        CoTrainingBatches(demos, batch_size=4, candidate_min_step=20)
    with pytest.raises(ValueError, match=">= 0"):
        candidate_pool(demos, -1)


def test_pseudo_label_quality_draws_from_the_pool_only():
    scores = torch.tensor([-3.0, -2.0, -1.0, 1.0])  # the lowest two lie outside the pool
    nonexpert = torch.tensor([True, True, False, False])
    pool = torch.tensor([False, False, True, True])
    q = pseudo_label_quality(scores, nonexpert, size=1, candidates=4, draws=3, pool=pool)
    assert q["picks"] == 1.0 and q["pick_precision"] == 0.0  # only sample 2 can be picked
    assert pseudo_label_quality(scores, nonexpert, size=1, candidates=4, draws=3)["pick_precision"] == 1.0
    with pytest.raises(ValueError, match="pool has 3"):
        pseudo_label_quality(scores, nonexpert, size=1, candidates=4, pool=pool[:3])


# -- it learns ----------------------------------------------------------------------------------


def train_on_toy_mixture(mixture: float, steps: int = 400):
    """Noisy demonstrations 60% expert N((2, 0)) + 40% non-expert N((0, 0)), a policy far off at
    N((-2, 0)); the non-expert lies between policy and expert, as in the paper's snapshots."""
    torch.manual_seed(0)

    def sample(n, loc):
        return TensorDict({"observation": torch.randn(n, 2) * 0.5 + torch.tensor([loc, 0.0]),
                           "action": torch.zeros(n, 1)}, [n])

    demos = torch.cat([sample(600, 2.0), sample(400, 0.0)])
    labels = torch.cat([torch.ones(600), torch.zeros(400)]).bool()
    g1 = make_discriminator(2, 1, hidden_sizes=(32,))
    g2 = make_discriminator(2, 1, hidden_sizes=(32,))
    loss = RILCoLoss(g1, g2, loss="ap", mixture=mixture)
    batches = CoTrainingBatches(demos, batch_size=64)
    optim = torch.optim.Adam(loss.parameters(), lr=1e-2)
    for _ in range(steps):
        out = loss(batches.fill(TensorDict({"policy": sample(64, -2.0)}, [])))
        optim.zero_grad()
        (out["loss_classifier1"] + out["loss_classifier2"]).backward()
        optim.step()
    with torch.no_grad():
        z = loss.reward_module()(demos.clone())["logits"].flatten()
    picks = pseudo_label_indices(z, 200)  # what the trained classifiers would pseudo-label now
    precision = (~labels[picks]).float().mean().item() if picks.numel() else float("nan")
    return (z[labels] > 0).float().mean().item(), (z[~labels] < 0).float().mean().item(), precision, out


def test_it_learns_to_separate_expert_from_non_expert_demonstrations():
    """In seconds: RIL-Co labels the expert demonstrations expert and (at least) the more
    confident half of the non-expert ones non-expert (the code's budget, one batch of picks out of
    5 batches of candidates, of which 40% are non-expert, covers half of ρ_N), and every sample it
    would pseudo-label is non-expert. λ = 0 (GAIL on each half) calls the non-expert
    demonstrations expert: ρ' holds them and the policy does not."""
    expert_acc, non_expert_acc, precision, out = train_on_toy_mixture(0.5)
    assert expert_acc > 0.95 and non_expert_acc > 0.4 and precision > 0.95, (expert_acc, non_expert_acc, precision)
    assert out["pseudo_labels1"] > 0 and out["pseudo_labels2"] > 0
    _, gail_non_expert_acc, _, _ = train_on_toy_mixture(0.0)
    assert gail_non_expert_acc < 0.2, gail_non_expert_acc
