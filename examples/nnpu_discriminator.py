"""A new discriminator loss from DiscriminatorLoss's public building blocks: non-negative PU learning
(nnPU; Kiryo, Niu, du Plessis & Sugiyama 2017, "Positive-Unlabeled Learning with Non-Negative Risk
Estimator"). The expert samples are the positives; the policy samples are unlabelled, a known
fraction ``prior`` of them expert-like: nnPU's negative risk estimates the non-expert class's risk
from the unlabelled samples, clipped at zero so a flexible classifier cannot drive it negative. A
toy: expert N((1, 1), I), policy a mix of the expert's Gaussian and N((-1, -1), I); the script
trains nnPU and the plain balanced (GAIL-style) loss on the same stream and prints, for each, the
held-out accuracy and AUC against every sample's true source.

    python examples/nnpu_discriminator.py              # 500 steps
    python examples/nnpu_discriminator.py --steps 50   # a smoke run
"""

import argparse

import torch
from tensordict import TensorDict

from ilrl.modules import make_discriminator
from ilrl.objectives import DiscriminatorLoss


class NNPULoss(DiscriminatorLoss):
    """R = π·mean_E ℓ(z) + max(0, mean_U ℓ(-z) - π·mean_E ℓ(-z)) on the (expert, policy) groups,
    plus the gradient penalty; when the negative part falls below -beta, the step ascends it
    (gamma times) instead (Kiryo et al.'s Algorithm 1). Diagnostics as DiscriminatorLoss's."""

    def __init__(self, discriminator, *, prior: float, beta: float = 0.0, gamma: float = 1.0, **kwargs):
        super().__init__(discriminator, **kwargs)
        self.prior, self.beta, self.gamma = prior, beta, gamma

    def forward(self, tensordict):
        expert, unlabelled = self.groups(tensordict)
        groups = [expert, unlabelled] + ([self.penalty_points(expert, unlabelled)] if self.gradient_penalty else [])
        z = self.logits(*groups)  # one pass over the groups and the penalty points
        positive = self.prior * self.margin_loss(z[0]).mean()
        negative = self.margin_loss(-z[1]).mean() - self.prior * self.margin_loss(-z[0]).mean()
        out = {"loss_nnpu": positive + negative if negative >= -self.beta else -self.gamma * negative,
               "risk": (positive + negative.clamp_min(0)).detach(), "negative_risk": negative.detach()}
        if self.gradient_penalty:
            out["loss_gradient_penalty"] = self.gradient_penalty_loss(groups[2], z[2])[0]
        return TensorDict({**out, **self.logit_diagnostics(z[0], z[1])}, [])


parser = argparse.ArgumentParser()
parser.add_argument("--steps", type=int, default=500)
parser.add_argument("--prior", type=float, default=0.4, help="the expert-like fraction of the policy samples")
parser.add_argument("--seed", type=int, default=0)
args = parser.parse_args()
torch.manual_seed(args.seed)
EXPERT, OTHER = torch.tensor([1.0, 1.0]), torch.tensor([-1.0, -1.0])


def states(n, expert_fraction):
    is_expert = torch.rand(n) < expert_fraction
    return TensorDict({"observation": torch.randn(n, 2) + torch.where(is_expert[:, None], EXPERT, OTHER)}, [n])


losses = {"nnPU": lambda d: NNPULoss(d, prior=args.prior, loss="sigmoid", gradient_penalty=1.0),
          "balanced (GAIL-style)": lambda d: DiscriminatorLoss(d, loss="sigmoid", gradient_penalty=1.0)}
test_expert, test_other = states(4000, 1.0), states(4000, 0.0)  # held out, with their true sources
for name, build in losses.items():
    torch.manual_seed(args.seed)
    loss = build(make_discriminator(2, input="state", hidden_sizes=(32, 32)))
    optim = torch.optim.Adam(loss.parameters(), lr=3e-3)
    for _ in range(args.steps):
        out = loss(TensorDict({"expert": states(256, 1.0), "policy": states(256, args.prior)}, []))
        optim.zero_grad()
        sum(v for k, v in out.items() if k.startswith("loss_")).backward()
        optim.step()
    with torch.no_grad():
        z_expert, z_other = loss.logits(test_expert, test_other)
    auc = (z_expert > z_other.T).float().mean().item()
    expert_acc, other_acc = (z_expert > 0).float().mean().item(), (z_other < 0).float().mean().item()
    print(f"{name}: accuracy {(expert_acc + other_acc) / 2:.3f} (expert-like {expert_acc:.3f}, "
          f"non-expert {other_acc:.3f}) AUC {auc:.3f} after {args.steps} steps")
