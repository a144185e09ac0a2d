"""DAC (Kostrikov et al. 2019, "Discriminator-Actor-Critic") from public parts: ilrl's env, absorbing
states, discriminator loss and sample-time reward, with torchrl's SAC pieces, collector and replay buffer.

    python examples/dac_from_parts.py                 # InvertedPendulum-v5, 20k env steps
    python examples/dac_from_parts.py --steps 300     # a smoke run
"""

import argparse

import torch
from tensordict import TensorDict
from torchrl.collectors import Collector
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.objectives import SoftUpdate

from ilrl.envs import AbsorbingStateTransform, make_env
from ilrl.evaluation import evaluate
from ilrl.experts import expert_demonstrations, reference_returns
from ilrl.modules import make_actor, make_discriminator, make_state_action_value
from ilrl.objectives import AbsorbingSACLoss, DiscriminatorLoss
from ilrl.rewards import DiscriminatorReward
from ilrl.rl import optimizer_step, stored_sample

parser = argparse.ArgumentParser()
parser.add_argument("--env", default="gym:InvertedPendulum-v5")
parser.add_argument("--steps", type=int, default=20_000)
parser.add_argument("--seed", type=int, default=0)
parser.add_argument("--eval-every", type=int, default=2000)
args = parser.parse_args()
torch.manual_seed(args.seed)
torch.set_num_threads(1)  # small networks gain nothing from a second thread; a busy CPU makes it slower
random_steps, batch_size, frames = min(1000, args.steps // 2), 256, 8

absorbing = AbsorbingStateTransform()  # indicator 10: far enough from every real state (its docstring)
env, eval_env = make_env(args.env, seed=args.seed), make_env(args.env, num_envs=5, seed=args.seed + 1000)
for e in (env, eval_env):
    e.append_transform(AbsorbingStateTransform())
obs_dim, spec = env.observation_spec["observation"].shape[-1], env.action_spec_unbatched

# Expert transitions, rewritten with absorbing states as the agent's will be.
expert = absorbing.absorb(absorbing.add_indicator(expert_demonstrations(args.env, 10)[:]))
expert_buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(len(expert)), batch_size=batch_size)
expert_buffer.extend(expert)

# Discriminator (high logit = expert) and its reward, computed at sample time: never stale.
disc = make_discriminator(obs_dim, spec, input="state_action")
disc_loss = DiscriminatorLoss(disc, loss="logistic", gradient_penalty=10.0)
disc_optim = torch.optim.Adam(disc.parameters(), lr=3e-4)
buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(1_000_000), batch_size=batch_size,
                                transform=DiscriminatorReward(disc, reward="gail"))

# SAC without the entropy bonus at absorbing states; the critic ignores the action there.
actor = make_actor(obs_dim, spec, hidden_sizes=(256, 256), activation="relu", distribution="tanh_normal")
critic = make_state_action_value(obs_dim, spec.shape[-1], absorbing=True)
sac = AbsorbingSACLoss(actor, critic, action_spec=spec, alpha_init=0.1, loss_function="l2")
sac.make_value_estimator(gamma=0.99)
target, sac_optim = SoftUpdate(sac, tau=0.005), torch.optim.Adam(sac.parameters(), lr=3e-4)

collector = Collector(env, actor, frames_per_batch=frames, total_frames=args.steps, init_random_frames=random_steps,
                      auto_register_policy_transforms=False)  # the actor keeps no state between steps
reference, best = reference_returns(args.env), (float("-inf"), 0)
for i, batch in enumerate(collector):
    buffer.extend(absorbing.absorb(batch))
    steps = (i + 1) * frames
    if steps >= random_steps:
        for _ in range(frames):  # one discriminator and one SAC update per env step
            pair = TensorDict({"expert": stored_sample(expert_buffer), "policy": stored_sample(buffer)}, [])
            optimizer_step(disc_loss(pair), disc_optim)
            optimizer_step(sac(buffer.sample()), sac_optim)
            target.step()
    if steps % args.eval_every == 0 or steps >= args.steps:
        metrics = evaluate(actor, eval_env, 5, seed=args.seed + 1000, **reference)
        score = metrics["normalized_return"]
        best = max(best, (score, -steps))  # the first evaluation at the best score
        print(f"env steps {steps}: return {metrics['return_mean']:.1f}, normalised {score:.3f}", flush=True)
collector.shutdown()
print(f"best normalised return {best[0]:.3f}, first at {-best[1]} env steps; final {score:.3f}")
