"""Behavioural cloning with your own actor on the expert zoo's HalfCheetah demonstrations.

The actor is plain torch + TorchRL (a network writing loc and scale, a TanhNormal
ProbabilisticActor); ilrl gives the demonstrations, the BC loss and the evaluation.

    python examples/bc_own_actor.py                    # 10 trajectories, 20k updates
    python examples/bc_own_actor.py --updates 200      # a smoke run
"""

import argparse

import torch
from tensordict.nn import NormalParamExtractor, TensorDictModule
from torchrl.modules import ProbabilisticActor, TanhNormal

from ilrl.envs import make_env
from ilrl.evaluation import evaluate
from ilrl.experts import expert_demonstrations, reference_returns
from ilrl.objectives import BCLoss

parser = argparse.ArgumentParser()
parser.add_argument("--env", default="gym:HalfCheetah-v5")
parser.add_argument("--trajectories", type=int, default=10)
parser.add_argument("--updates", type=int, default=20_000)
parser.add_argument("--seed", type=int, default=0)
args = parser.parse_args()
torch.manual_seed(args.seed)
torch.set_num_threads(1)  # small networks gain nothing from a second thread; a busy CPU makes it slower

demos = expert_demonstrations(args.env, args.trajectories)  # a TorchRL replay buffer of transitions
env = make_env(args.env, num_envs=5, seed=args.seed + 1000)
obs_dim, spec = env.observation_spec["observation"].shape[-1], env.action_spec_unbatched
act_dim = spec.shape[-1]

# Your own network: anything that writes loc and scale (here an MLP whose last layer gives both).
network = torch.nn.Sequential(
    torch.nn.Linear(obs_dim, 256), torch.nn.ReLU(), torch.nn.Linear(256, 256), torch.nn.ReLU(),
    torch.nn.Linear(256, 2 * act_dim), NormalParamExtractor(),
)
actor = ProbabilisticActor(
    TensorDictModule(network, in_keys=["observation"], out_keys=["loc", "scale"]),
    in_keys=["loc", "scale"], distribution_class=TanhNormal,
    distribution_kwargs={"low": spec.space.low, "high": spec.space.high}, spec=spec,
)

# Maximum likelihood of the expert's actions under the tanh-Gaussian, in the env's action box.
loss = BCLoss(actor, distribution="tanh_normal", action_low=spec.space.low, action_high=spec.space.high)
optimizer = torch.optim.Adam(loss.parameters(), lr=1e-3)
for update in range(1, args.updates + 1):
    batch = demos.sample(256)
    out = loss(batch)
    optimizer.zero_grad()
    (out["loss_bc"] + out["loss_entropy"]).backward()
    optimizer.step()
    if update % max(1, args.updates // 10) == 0:
        print(f"update {update}: loss_bc {out['loss_bc'].item():.3f}", flush=True)

metrics = evaluate(actor, env, 5, seed=args.seed + 1000, **reference_returns(args.env))
print(f"return {metrics['return_mean']:.1f} ± {metrics['return_std']:.1f}, "
      f"normalised {metrics['normalized_return']:.3f}")
