"""AIRLLoss: the f-function against a hand computation (terminal masking included), state-only
rewards, log π without gradient, the reward modules, and a small "it learns" test."""

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn

from ilrl.modules.discriminators import AIRLDiscriminator, make_airl_reward_net, make_airl_shaping_net
from ilrl.objectives import functional as Fn
from ilrl.objectives.airl import AIRLLoss

GAMMA = 0.9


class Affine(nn.Module):
    """w·concat(inputs) + b."""

    def __init__(self, w, b=0.0):
        super().__init__()
        self.w = nn.Parameter(torch.as_tensor(w, dtype=torch.float32))
        self.b = nn.Parameter(torch.tensor(float(b)))

    def forward(self, *inputs):
        return (torch.cat(inputs, -1) * self.w).sum(-1, keepdim=True) + self.b


W_G = torch.tensor([1.0, -2.0, 0.5])  # g(s, a) on s (2 dims) and a (1 dim)
W_H = torch.tensor([0.3, 4.0])  # h(s)
B_H = 0.25


def nets(state_only=False):
    if state_only:
        g = TensorDictModule(Affine(W_G[:2], 0.1), ["observation"], ["g"])
    else:
        g = TensorDictModule(Affine(W_G, 0.1), ["observation", "action"], ["g"])
    h = TensorDictModule(Affine(W_H, B_H), ["observation"], ["h"])
    return g, h


def transitions(n=4, terminated=None, truncated=None, seed=0):
    gen = torch.Generator().manual_seed(seed)
    terminated = torch.zeros(n, 1, dtype=torch.bool) if terminated is None else terminated
    truncated = torch.zeros(n, 1, dtype=torch.bool) if truncated is None else truncated
    return TensorDict(
        {
            "observation": torch.randn(n, 2, generator=gen),
            "action": torch.randn(n, 1, generator=gen),
            "action_log_prob": torch.randn(n, generator=gen),
            "next": {
                "observation": torch.randn(n, 2, generator=gen),
                "terminated": terminated,
                "truncated": truncated,
                "done": terminated | truncated,
            },
        },
        [n],
    )


def hand_f(td, state_only=False):
    s, a, s2 = td["observation"], td["action"], td["next", "observation"]
    g = (s * W_G[:2]).sum(-1) + (0.0 if state_only else (a * W_G[2:]).sum(-1)) + 0.1
    h = (s * W_H).sum(-1) + B_H
    h2 = (s2 * W_H).sum(-1) + B_H
    alive = (~td["next", "terminated"]).float().squeeze(-1)
    return (g + GAMMA * alive * h2 - h).unsqueeze(-1)


def test_f_and_logit_match_a_hand_computation():
    g, h = nets()
    td = transitions(6, terminated=torch.tensor([[True], [False], [True], [False], [False], [False]]))
    f = AIRLDiscriminator(g, h, GAMMA, output="f")(td.clone())["logits"]
    assert torch.allclose(f, hand_f(td), atol=1e-6)
    logit = AIRLDiscriminator(g, h, GAMMA)(td.clone())["logits"]
    assert torch.allclose(logit, hand_f(td) - td["action_log_prob"].unsqueeze(-1), atol=1e-6)
    g_only = AIRLDiscriminator(g, h, GAMMA, output="g")(td.clone())["logits"]
    assert torch.allclose(
        g_only.squeeze(-1), (td["observation"] * W_G[:2]).sum(-1) + td["action"][:, 0] * W_G[2] + 0.1
    )


def test_termination_masks_h_next_but_truncation_does_not():
    g, h = nets()
    disc = AIRLDiscriminator(g, h, GAMMA, output="f")
    flags = torch.ones(3, 1, dtype=torch.bool)
    terminated = disc(transitions(3, terminated=flags))["logits"]
    truncated = disc(transitions(3, truncated=flags))["logits"]
    alive = disc(transitions(3))["logits"]
    td = transitions(3)
    h_next = (td["next", "observation"] * W_H).sum(-1, keepdim=True) + B_H
    assert torch.allclose(alive - terminated, GAMMA * h_next, atol=1e-6)  # only termination drops γh(s')
    assert torch.allclose(truncated, alive)  # a time limit leaves f unchanged


def test_state_only_reward():
    g, h = nets(state_only=True)
    td = transitions(5, terminated=torch.tensor([[False], [True], [False], [True], [False]]))
    loss = AIRLLoss(g, h, gamma=GAMMA, state_only=True)
    f = loss.reward_module("f")(td.clone())["logits"]
    assert torch.allclose(f, hand_f(td, state_only=True), atol=1e-6)
    other = td.clone()
    other["action"] = other["action"] + 10.0
    assert torch.equal(
        loss.reward_module("g")(other)["logits"], loss.reward_module("g")(td.clone())["logits"]
    )
    assert "action" not in loss.reward_module("g").in_keys
    with pytest.raises(ValueError, match="state_only=True"):
        AIRLLoss(*nets(), gamma=GAMMA, state_only=True)
    with pytest.raises(ValueError, match="pass state_only=True"):
        AIRLLoss(*nets(state_only=True), gamma=GAMMA)


def test_loss_is_the_classification_loss_of_the_airl_logit():
    g, h = nets()
    expert, policy = transitions(5, seed=1), transitions(7, seed=2)
    for name in ("logistic", "ap"):
        loss = AIRLLoss(g, h, gamma=GAMMA, loss=name)
        out = loss(TensorDict({"expert": expert, "policy": policy}, []))
        z_e = hand_f(expert) - expert["action_log_prob"].unsqueeze(-1)
        z_p = hand_f(policy) - policy["action_log_prob"].unsqueeze(-1)
        assert out["loss_discriminator"].item() == pytest.approx(
            Fn.balanced_risk(z_e, z_p, name).item(), rel=1e-5
        )
        assert out["expert_logit_mean"].item() == pytest.approx(z_e.mean().item(), rel=1e-5)
        assert out["policy_accuracy"].item() == pytest.approx((z_p < 0).float().mean().item())


def test_log_prob_gets_no_gradient_and_penalty_ignores_it():
    g, h = nets()
    expert, policy = transitions(4, seed=3), transitions(4, seed=4)
    log_prob = expert["action_log_prob"].clone().requires_grad_(True)
    expert["action_log_prob"] = log_prob
    loss = AIRLLoss(g, h, gamma=GAMMA, gradient_penalty=1.0, gp_target=0.0, gp_mode="expert")
    out = loss(TensorDict({"expert": expert, "policy": policy}, []))
    (out["loss_discriminator"] + out["loss_gradient_penalty"]).backward()
    assert log_prob.grad is None
    # ∂logit/∂s = w_g,s - w_h, ∂/∂a = w_g,a, ∂/∂s' = γ w_h (nothing terminated); not ∂/∂log π = -1
    expected = (W_G[:2] - W_H).pow(2).sum() + W_G[2:].pow(2).sum() + (GAMMA * W_H).pow(2).sum()
    assert out["loss_gradient_penalty"].item() == pytest.approx(expected.item(), rel=1e-5)


def test_reward_modules_share_parameters_with_the_loss():
    g = make_airl_reward_net(2, 1)
    h = make_airl_shaping_net(2)
    loss = AIRLLoss(g, h, gamma=GAMMA)
    reward = loss.reward_module("g")
    td = transitions(8)
    before = reward(td.clone())["logits"].detach()
    optim = torch.optim.SGD(loss.parameters(), lr=0.5)
    out = loss(TensorDict({"expert": transitions(8, seed=5), "policy": transitions(8, seed=6)}, []))
    optim.zero_grad()
    out["loss_discriminator"].backward()
    optim.step()
    assert not torch.allclose(reward(td.clone())["logits"], before)
    assert reward.reward_net is g and loss.discriminator.shaping_net is h
    # saving the recovered reward: g's state_dict round-trips into a fresh net
    fresh = make_airl_reward_net(2, 1)
    fresh.load_state_dict(g.state_dict())
    assert torch.equal(fresh(td.clone())["g"], g(td.clone())["g"])


def test_set_keys():
    g, h = nets()
    loss = AIRLLoss(g, h, gamma=GAMMA)
    loss.set_keys(action_log_prob="sample_log_prob", expert="demos")
    expert, policy = transitions(3, seed=7), transitions(3, seed=8)
    for td in (expert, policy):
        td.rename_key_("action_log_prob", "sample_log_prob")
    out = loss(TensorDict({"demos": expert, "policy": policy}, []))
    assert torch.isfinite(out["loss_discriminator"])
    assert "sample_log_prob" in loss.discriminator.in_keys
    assert "sample_log_prob" in loss.reward_module().in_keys


def test_it_learns():
    torch.manual_seed(0)
    loss = AIRLLoss(make_airl_reward_net(2, 1), make_airl_shaping_net(2), gamma=0.99, gradient_penalty=1.0)
    optim = torch.optim.Adam(loss.parameters(), lr=3e-3)

    def batch(n, shift):
        td = transitions(n, seed=int(torch.randint(10**6, ())))
        td["observation"] += shift
        td["next", "observation"] += shift
        td["action_log_prob"] = torch.full((n,), -math.log(2.0))
        return td

    for _ in range(300):
        out = loss(TensorDict({"expert": batch(64, 1.5), "policy": batch(64, -1.5)}, []))
        optim.zero_grad()
        (out["loss_discriminator"] + out["loss_gradient_penalty"]).backward()
        optim.step()
    with torch.no_grad():
        out = loss(TensorDict({"expert": batch(1000, 1.5), "policy": batch(1000, -1.5)}, []))
    assert out["expert_accuracy"] > 0.9 and out["policy_accuracy"] > 0.9


def test_discrete_actions_with_gradient_penalty():
    from torchrl.data import Categorical

    g = make_airl_reward_net(4, Categorical(3))
    loss = AIRLLoss(g, make_airl_shaping_net(4), gamma=GAMMA, gradient_penalty=10.0)

    def group(n):
        return TensorDict(
            {
                "observation": torch.randn(n, 4),
                "action": torch.randint(3, (n,)),
                "action_log_prob": torch.randn(n),
                "next": {"observation": torch.randn(n, 4), "terminated": torch.rand(n, 1) < 0.3},
            },
            [n],
        )

    out = loss(TensorDict({"expert": group(6), "policy": group(9)}, []))
    assert torch.isfinite(out["loss_gradient_penalty"]) and out["loss_gradient_penalty"].requires_grad
    # interpolates one-hot actions; the int actions of the batch are untouched
    assert loss.discriminator.one_hot_sizes == {"action": 3}
