"""VILDLoss: a hand computation of every term on a tiny batch, the noise model's closed form, the
truncated importance weights, which parameters each term trains, the reward's sign, the errors
naming missing keys, and "it learns" tests on synthetic 1-d demonstrators."""

import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn

from ilrl.modules import make_clean_action_posterior, make_discriminator
from ilrl.objectives import VILDLoss
from ilrl.objectives import functional as Fn
from ilrl.objectives.vild import demonstrator_frequencies
from ilrl.rewards import DiscriminatorReward


def batch(n=6, obs_dim=3, act_dim=2, k=3, seed=0):
    g = torch.Generator().manual_seed(seed)
    expert = TensorDict({"observation": torch.randn(n, obs_dim, generator=g),
                         "action": torch.rand(n, act_dim, generator=g) * 1.8 - 0.9,
                         "demonstrator": torch.arange(n) % k}, [n])
    policy = TensorDict({"observation": torch.randn(n + 2, obs_dim, generator=g),
                         "action": torch.rand(n + 2, act_dim, generator=g) * 2 - 1}, [n + 2])
    return TensorDict({"expert": expert, "policy": policy}, [])


def vild(k=3, obs_dim=3, act_dim=2, **kwargs):
    torch.manual_seed(1)
    return VILDLoss(make_discriminator(obs_dim, act_dim), make_clean_action_posterior(obs_dim, act_dim, k),
                    n_demonstrators=k, action_dim=act_dim, **kwargs)


def test_every_term_against_a_hand_computation():
    frequencies = torch.tensor([0.5, 0.3, 0.2])
    loss = vild(demonstrator_frequencies=frequencies, posterior_entropy_coef=0.1)
    with torch.no_grad():
        loss.noise_log_variance.copy_(torch.log(torch.tensor([[0.01, 0.04], [0.25, 0.25], [1.0, 0.5]])))
    td = batch()
    torch.manual_seed(7)
    out = loss(td)
    torch.manual_seed(7)
    noise = torch.randn(6, 2)  # the forward's first draw: ã's standard normal

    expert, policy = td["expert"], td["policy"]
    u, k = expert["action"], expert["demonstrator"]
    q = loss.posterior(expert.select("observation", "action", "demonstrator").clone())
    loc, scale = q["clean_action_loc"], q["clean_action_scale"]
    pre = loc + scale * noise
    clean = torch.tanh(pre)
    log_q = (torch.distributions.Normal(loc, scale).log_prob(pre) - torch.log(1 - torch.tanh(pre) ** 2)).sum(-1)
    disc = loss.discriminator
    z_e = disc(TensorDict({"observation": expert["observation"], "action": clean}, [6]))["logits"].squeeze(-1)
    z_p = disc(policy.clone())["logits"].squeeze(-1)
    c = torch.tensor([[0.01, 0.04], [0.25, 0.25], [1.0, 0.5]])
    proposal = 1 / c.mean(-1) / (1 / c.mean(-1)).sum()
    w = torch.minimum(torch.ones(3), proposal / frequencies)[k]
    log_lik = torch.distributions.Normal(clean, c[k].sqrt()).log_prob(u).sum(-1)
    reward = nn.functional.softplus(z_e)  # gail: -log(1 - D)

    expected = {
        "loss_discriminator": (w * nn.functional.softplus(-z_e)).mean() + nn.functional.softplus(z_p).mean(),
        "loss_posterior": -((reward - 0.1 * log_q + log_lik) / 2).mean() * c.min(),
        "loss_noise": -(log_lik / 2).mean(),
        "noise_std_2": c[2].sqrt().mean(),
        "importance_weight_mean": w.mean(),
        "posterior_shift": (clean - u).abs().mean(),
        "expert_logit_mean": z_e.mean(),
        "policy_accuracy": (z_p < 0).float().mean(),
    }
    for name, value in expected.items():
        assert torch.allclose(out[name], value, atol=1e-5), name


def test_noise_term_minimiser_is_the_residual_variance():
    """For fixed ã, -mean log N(u; ã, c) is minimised at c = mean (u - ã)², with value
    ½(1 + log c + log 2π) per dimension."""
    residual = torch.tensor([[0.3], [-0.1], [0.5], [0.2]])
    c_star = residual.pow(2).mean()
    log_c = torch.log(c_star).reshape(1, 1).requires_grad_(True)  # one c shared by the rows
    nll = -Fn.gaussian_noise_log_likelihood(residual, torch.zeros_like(residual), log_c.expand(4, 1)).mean()
    (grad,) = torch.autograd.grad(nll, log_c)
    assert grad.abs().max() < 1e-6
    assert math.isclose(nll.item(), 0.5 * (1 + math.log(c_star) + math.log(2 * math.pi)), rel_tol=1e-5)


def test_loss_noise_gradient_vanishes_at_each_demonstrators_residual_variance():
    loss = vild()
    td = batch()
    torch.manual_seed(3)
    clean, _, _ = loss.sample_clean_actions(td["expert"])
    k = td["expert", "demonstrator"]
    residual = (td["expert", "action"] - clean.detach()).pow(2)
    with torch.no_grad():
        for j in range(3):
            loss.noise_log_variance[j] = residual[k == j].mean(0).log()
    torch.manual_seed(3)
    (grad,) = torch.autograd.grad(loss(td)["loss_noise"], loss.noise_log_variance)
    assert grad.abs().max() < 1e-5


def test_truncated_weights_match_the_resampled_expectation():
    """Uniform draws weighted min(1, p̃/p) have the expectation of VILD's code, which draws k from
    p̃ and weights min(1, p/p̃): Σ_k min(p_k, p̃_k) ℓ_k."""
    c = torch.tensor([[0.01], [0.2], [0.5], [2.0]])
    p = torch.tensor([0.4, 0.3, 0.2, 0.1])
    proposal = (1 / c.squeeze(-1)) / (1 / c.squeeze(-1)).sum()
    risk = torch.tensor([1.0, 2.0, 3.0, 4.0])
    weights = Fn.demonstrator_importance_weights(c, p)
    assert torch.allclose((p * weights * risk).sum(), (torch.minimum(p, proposal) * risk).sum())
    assert weights.max() <= 1 and weights[0] == 1 and (weights[1:] < 1).all()
    assert torch.equal(vild(importance_weighting=False).importance_weights(), torch.ones(3))


def test_each_term_trains_only_its_own_part():
    loss = vild(gradient_penalty=10.0)
    out = loss(batch())
    parts = loss.networks
    for term, owner in [("loss_discriminator", "discriminator"), ("loss_gradient_penalty", "discriminator"),
                        ("loss_posterior", "posterior"), ("loss_noise", "noise")]:
        for name, params in parts.items():
            grads = torch.autograd.grad(out[term], params, retain_graph=True, allow_unused=True)
            touched = any(g is not None and g.abs().sum() > 0 for g in grads)
            assert touched == (name == owner), (term, name)


def test_diagnostics_are_detached_scalars_and_out_keys_match():
    loss = vild(gradient_penalty=1.0)
    out = loss(batch())
    assert sorted(out.keys()) == sorted(loss.out_keys)
    for name in loss.out_keys:
        assert out[name].shape == () and (name.startswith("loss_") or not out[name].requires_grad), name


def test_set_keys_renames_what_it_reads():
    disc = make_discriminator(3, 2)
    posterior = TensorDictModule(make_clean_action_posterior(3, 2, 3).module, ["observation", "action", "who"],
                                 ["clean_action_loc", "clean_action_scale"])
    loss = VILDLoss(disc, posterior, n_demonstrators=3, action_dim=2)
    loss.set_keys(demonstrator="who", expert="demos")
    td = batch()
    expert = td.pop("expert")
    expert.rename_key_("demonstrator", "who")
    td["demos"] = expert
    assert torch.isfinite(loss(td)["loss_discriminator"])


def test_errors_name_the_missing_keys():
    loss = vild()
    td = batch()
    del td["expert", "demonstrator"]
    with pytest.raises(KeyError, match="demonstrator.*label_demonstrators=True"):
        loss(td)
    with pytest.raises(KeyError, match="'policy'"):
        loss(TensorDict({"expert": batch()["expert"]}, []))
    td = batch()
    td["expert", "demonstrator"] = torch.full((6,), 3)
    with pytest.raises(ValueError, match=r"demonstrator ids must be in \[0, 3\)"):
        loss(td)
    with pytest.raises(ValueError, match="reads the action"):
        VILDLoss(make_discriminator(3, 2, input="state"), make_clean_action_posterior(3, 2, 3), n_demonstrators=3,
                 action_dim=2)
    with pytest.raises(ValueError, match="demonstrator_frequencies"):
        vild(demonstrator_frequencies=torch.tensor([0.5, 0.5]))
    with pytest.raises(ValueError, match=r"demonstrator\(s\) \[1\] have no transition"):
        demonstrator_frequencies(torch.tensor([0, 2]))


def synthetic(n_per=300, stds=(0.05, 0.2, 0.6), seed=0):
    """1-d states s ~ U(-1, 1), the clean action a* = 0.5 s, demonstrator k records
    u = clip(a* + σ_k ε, -1, 1)."""
    g = torch.Generator().manual_seed(seed)
    s = torch.rand(len(stds) * n_per, 1, generator=g) * 2 - 1
    k = torch.arange(len(stds)).repeat_interleave(n_per)
    clean = 0.5 * s
    u = (clean + torch.tensor(stds)[k].unsqueeze(-1) * torch.randn(clean.shape, generator=g)).clamp(-1, 1)
    return TensorDict({"observation": s, "action": u, "demonstrator": k}, [len(k)]), clean


class FixedLogit(nn.Module):
    """z(s, a) = -(a - 0.5 s)² / (2·0.1²): a reward that knows the clean action (no parameters)."""

    def forward(self, observation, action):
        return -(action - 0.5 * observation).pow(2).sum(-1, keepdim=True) / 0.02


def test_it_learns_the_order_of_the_demonstrators_noise_and_denoises():
    torch.manual_seed(0)
    demos, clean = synthetic()
    loss = VILDLoss(TensorDictModule(FixedLogit(), ["observation", "action"], ["logits"]),
                    make_clean_action_posterior(1, 1, 3, hidden_sizes=(32,)), n_demonstrators=3, action_dim=1,
                    reward="airl")
    optimizer = torch.optim.Adam([{"params": loss.networks["posterior"], "lr": 3e-3},
                                  {"params": loss.networks["noise"], "lr": 3e-2}])
    policy = TensorDict({"observation": torch.zeros(8, 1), "action": torch.zeros(8, 1)}, [8])
    for _ in range(300):
        index = torch.randint(len(demos), (128,))
        out = loss(TensorDict({"expert": demos[index], "policy": policy}, []))
        optimizer.zero_grad()
        (out["loss_posterior"] + out["loss_noise"]).backward()
        optimizer.step()
    std = loss.noise_std().squeeze(-1)
    assert std[0] < std[1] < std[2], std
    noisiest = demos["demonstrator"] == 2
    denoised = loss.posterior_mode(demos[noisiest])
    assert (denoised - clean[noisiest]).abs().mean() < 0.5 * (demos[noisiest]["action"] - clean[noisiest]).abs().mean()


def test_reward_sign_expert_like_actions_score_higher():
    """Trained by VILDLoss on precise demonstrators' actions against uniformly random policy
    actions, the reward is higher on the clean actions than on random ones."""
    torch.manual_seed(0)
    demos, clean = synthetic(stds=(0.02, 0.05))
    loss = VILDLoss(make_discriminator(1, 1), make_clean_action_posterior(1, 1, 2, hidden_sizes=(32,)),
                    n_demonstrators=2, action_dim=1)
    optimizer = torch.optim.Adam(loss.parameters(), lr=3e-3)
    for _ in range(200):
        policy = TensorDict({"observation": torch.rand(128, 1) * 2 - 1, "action": torch.rand(128, 1) * 2 - 1}, [128])
        out = loss(TensorDict({"expert": demos[torch.randint(len(demos), (128,))], "policy": policy}, []))
        optimizer.zero_grad()
        sum(v for name, v in out.items() if name.startswith("loss_")).backward()
        optimizer.step()
    reward = DiscriminatorReward(loss.discriminator, reward="gail")
    s = torch.rand(256, 1) * 2 - 1

    def rewards(action):
        td = TensorDict({"observation": s, "action": action, "next": {"observation": s, "reward": torch.zeros(256, 1)}},
                        [256])
        return reward(td)["next", "reward"].mean()

    assert rewards(0.5 * s) > rewards(torch.rand(256, 1) * 2 - 1) + 0.5


def test_posterior_cloning_starts_the_posterior_at_the_recorded_actions():
    torch.manual_seed(0)
    demos, _ = synthetic(n_per=100)
    loss = VILDLoss(make_discriminator(1, 1), make_clean_action_posterior(1, 1, 3, hidden_sizes=(32,)),
                    n_demonstrators=3, action_dim=1)
    optimizer = torch.optim.Adam(loss.networks["posterior"], lr=1e-2)
    td = TensorDict({"expert": demos}, [])
    first = loss.posterior_cloning_loss(td)["loss_posterior_cloning"].item()
    for _ in range(200):
        out = loss.posterior_cloning_loss(td)["loss_posterior_cloning"]
        optimizer.zero_grad()
        out.backward()
        optimizer.step()
    assert out.item() < 0.1 * first


def test_demonstrator_frequencies_from_a_labelled_noisy_set():
    from ilrl.experts import noisy_demonstrations

    demos = noisy_demonstrations("gym:Pendulum-v1", noise_rate=0.4, n_expert_samples=600, noise="gaussian",
                                 action_noise_std=(0.1, 0.5), label_demonstrators=True, seed=0)
    data = demos[:]
    assert torch.allclose(demonstrator_frequencies(data["demonstrator"]), torch.tensor([0.6, 0.2, 0.2]))
    unlabelled = noisy_demonstrations("gym:Pendulum-v1", noise_rate=0.4, n_expert_samples=600, noise="gaussian",
                                      action_noise_std=(0.1, 0.5), seed=0)
    assert "demonstrator" not in unlabelled[:].keys()
    assert torch.equal(unlabelled[:]["action"], data["action"])
