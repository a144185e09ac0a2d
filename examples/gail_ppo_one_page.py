"""GAIL (Ho & Ermon 2016, "Generative Adversarial Imitation Learning") on PPO in one page: ilrl's
env, expert demonstrations, discriminator loss and reward transform, with TorchRL's ClipPPOLoss,
GAE and Collector.

    python examples/gail_ppo_one_page.py                   # InvertedPendulum-v5, 10 trajectories
    python examples/gail_ppo_one_page.py --frames 4096     # a smoke run
"""

import argparse

import torch
from tensordict import TensorDict
from torchrl.collectors import Collector
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE

from ilrl.envs import make_env
from ilrl.evaluation import evaluate
from ilrl.experts import expert_demonstrations, reference_returns
from ilrl.modules import make_actor, make_discriminator, make_value
from ilrl.objectives import DiscriminatorLoss
from ilrl.rewards import DiscriminatorReward

parser = argparse.ArgumentParser()
parser.add_argument("--env", default="gym:InvertedPendulum-v5")
parser.add_argument("--frames", type=int, default=200_000)
parser.add_argument("--seed", type=int, default=0)
args = parser.parse_args()
torch.manual_seed(args.seed)
torch.set_num_threads(1)  # small networks gain nothing from a second thread; a busy CPU makes it slower
frames_per_batch, minibatch, epochs = 2048, 256, 4

env, eval_env = make_env(args.env, num_envs=8, seed=args.seed), make_env(args.env, num_envs=5, seed=args.seed + 1000)
obs_dim, spec = env.observation_spec["observation"].shape[-1], env.action_spec_unbatched
expert = expert_demonstrations(args.env, 10)[:]  # [N] expert transitions

# The discriminator D(s, a) (logit high = expert), its logistic loss, and the reward -log(1 - D).
disc = make_discriminator(obs_dim, spec, input="state_action")
disc_loss = DiscriminatorLoss(disc, loss="logistic")
disc_optim = torch.optim.Adam(disc.parameters(), lr=3e-4)
reward = DiscriminatorReward(disc, reward="gail")

# The policy and the value, PPO's clipped loss and GAE.
actor = make_actor(obs_dim, spec, distribution="tanh_normal")
critic = make_value(obs_dim)
ppo_loss = ClipPPOLoss(actor, critic, clip_epsilon=0.2, entropy_coeff=0.0, normalize_advantage=True)
gae = GAE(gamma=0.99, lmbda=0.95, value_network=critic, average_gae=False)
ppo_optim = torch.optim.Adam(ppo_loss.parameters(), lr=3e-4)

collector = Collector(env, actor, frames_per_batch=frames_per_batch, total_frames=args.frames,
                      auto_register_policy_transforms=False)  # the actor keeps no state between steps
for iteration, batch in enumerate(collector):
    flat = batch.reshape(-1)
    # 1. The discriminator: expert transitions against this batch's, a few steps.
    for _ in range(4):
        pair = TensorDict({"expert": expert[torch.randint(len(expert), (minibatch,))],
                           "policy": flat[torch.randint(len(flat), (minibatch,))]}, [])
        losses = disc_loss(pair)
        disc_optim.zero_grad()
        sum(v for k, v in losses.items() if k.startswith("loss_")).backward()
        disc_optim.step()
    # 2. Reward the batch with the updated discriminator; the advantages from that reward.
    with torch.no_grad():
        reward(batch)
        gae(batch)
    # 3. PPO epochs over minibatches of the rewarded batch.
    flat = batch.reshape(-1)
    for _ in range(epochs):
        for index in torch.randperm(len(flat)).split(minibatch):
            losses = ppo_loss(flat[index])
            ppo_optim.zero_grad()
            (losses["loss_objective"] + losses["loss_critic"] + losses["loss_entropy"]).backward()
            torch.nn.utils.clip_grad_norm_(ppo_loss.parameters(), 0.5)
            ppo_optim.step()
    collector.update_policy_weights_()
    if (iteration + 1) % 10 == 0 or (iteration + 1) * frames_per_batch >= args.frames:
        metrics = evaluate(actor, eval_env, 5, seed=args.seed + 1000, **reference_returns(args.env))
        print(f"env steps {(iteration + 1) * frames_per_batch}: return {metrics['return_mean']:.1f}, "
              f"normalised {metrics['normalized_return']:.3f}", flush=True)
collector.shutdown()
