"""DAC update throughput (updates/s): ilrl's SAC + discriminator update, wired as
``recipes/dac/dac_sac.py`` wires it (its defaults: ``method=gail``, ``expert_mix=0``), beside ilrl's plain SAC update and beside a single-file PyTorch
SAC + discriminator loop (and that loop's SAC alone), measured side by side in one run.

Updates only, no env stepping: the replay buffers are pre-filled with random transitions of
HalfCheetah's shapes (obs dim 17, action dim 6; ``--shapes hopper`` adds Hopper's 11 / 3), with the
absorbing-state indicator appended as the recipe's ``absorbing: true`` does (so the networks read 18
or 12 observation features). Sizes, losses and optimiser settings come from
``recipes/dac/config.yaml`` (read, never changed): 2x256 ReLU actor and twin critics, batch 256,
SAC with learned temperature (lr 3e-4, gamma 0.99, tau 0.005), a 2x64 tanh state-action
discriminator, logistic loss, interpolated gradient penalty 10, one discriminator step per SAC
update, GAIL reward -log(1 - D) = softplus(logit). Rows:

- plain PyTorch SAC + discriminator: ``nn.Sequential`` MLPs, a tanh-Gaussian actor written inline,
  two Q nets and two target copies (Polyak by ``lerp_``), learned log-alpha, three Adams and one
  backward over the three SAC terms (as ilrl's ``SACUpdater``); a discriminator MLP with the
  logistic loss and the interpolated gradient penalty; batches by indexing preallocated tensors;
  the reward softplus(D(s, a)) computed under ``no_grad`` on the SAC batch; fused Adams, as ilrl's
  (``--plain-default-adam``: PyTorch's default foreach Adam). The baseline.
- ilrl DAC: ``ilrl.builders`` (actor, critic, discriminator on the recipe's env spec),
  ``SACUpdater.from_config``, the agent ``TensorDictReplayBuffer`` with ``DiscriminatorReward`` as its
  sample-time transform, an expert buffer, ``DiscriminatorLoss`` and ``optimizer_step``; one update
  is the recipe's ``update()`` (a discriminator step on an expert and an agent sample drawn by
  ``discriminator_batch``: ``stored_sample`` of the discriminator's input fields, without the reward
  transform; then ``sac.update(MixedBatchSampler.sample())``, the
  agent sample rewarded by the transform). Its Adams are ilrl's (fused).
- plain PyTorch SAC / ilrl SAC: the same two without the discriminator (a buffer of stored rewards;
  ilrl samples it by ``stored_sample``, as the SAC and TD3 recipes do).
- ilrl DAC / SAC with ``SACUpdater(direct=False)``: the SAC update through torchrl's
  ``SACLoss.forward`` (``SACUpdater``'s general path), against its direct path in the same run;
  ``--no-before`` skips them.

A consistency check runs first: with the ilrl networks' weights copied into the plain ones and the
same random seed, the plain loop's SAC losses, discriminator loss (with penalty) and rewards must
equal ilrl's (printed as the largest difference).

Every row is timed in chunks of ``--updates`` updates; the repeats interleave the rows (the order
rotates each repeat), the table reports the median chunk, and ratios divide by a baseline measured
in the same run. Each chunk also records the process's CPU time (``time.process_time``); the CPU-time
ratio moves less when other processes preempt the benchmark on a shared machine.

    python benchmarks/dac_throughput.py                       # ~1 min; markdown table + JSON
    python benchmarks/dac_throughput.py --shapes halfcheetah hopper
    python benchmarks/dac_throughput.py --pieces              # then an update's parts timed alone
    python benchmarks/dac_throughput.py --quick               # smoke test, a few seconds
"""

from __future__ import annotations

import argparse
import copy
import logging
import math
import os
import statistics
import warnings
from collections.abc import Callable
from pathlib import Path

import torch
from omegaconf import OmegaConf
from reporting import command_line, interleaved, machine_note, timed, write_report
from tensordict import TensorDict
from torch import nn
from torch.nn import functional as F
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import build_actor, build_discriminator, build_env, build_state_action_value
from ilrl.data.replay import MixedBatchSampler, stored_sample
from ilrl.envs.transforms import AbsorbingStateTransform
from ilrl.imitation.dac import discriminator_batch
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.training import adam, optimizer_step
from ilrl.rewards import DiscriminatorReward
from ilrl.rl import SACUpdater

REPO = Path(__file__).resolve().parents[1]
RECIPE_CONFIG = REPO / "recipes" / "dac" / "config.yaml"
SHAPES = {"halfcheetah": ("gym:HalfCheetah-v5", 17, 6), "hopper": ("gym:Hopper-v5", 11, 3)}
ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU}
SCALE_MIN = 0.01  # NormalParamExtractor's "biased_softplus_1.0": softplus(x + b) + 0.01, scale 1 at x = 0
SCALE_BIAS = math.log(math.expm1(1.0 - SCALE_MIN))
LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)
LOG_2 = math.log(2.0)
RECIPE_SECTIONS = ("sac", "policy", "critic", "discriminator", "discriminator_loss", "discriminator_optim", "reward")
ROW_PLAIN_DAC = "plain PyTorch SAC + discriminator"
ROW_ILRL_DAC = "ilrl DAC (recipe's update)"
ROW_PLAIN_SAC = "plain PyTorch SAC"
ROW_ILRL_SAC = "ilrl SAC (SACUpdater + TensorDictReplayBuffer)"
ROW_BEFORE_DAC = "ilrl DAC, SACUpdater(direct=False)"
ROW_BEFORE_SAC = "ilrl SAC, SACUpdater(direct=False)"


def recipe_config(path: Path = RECIPE_CONFIG):
    cfg = OmegaConf.load(path)
    if cfg.get("method", "gail") != "gail" or float(cfg.get("expert_mix", 0.0)) != 0.0:
        raise SystemExit(f"{path}: the benchmark times method=gail with expert_mix=0 (the recipe's defaults)")
    if cfg.reward.form != "gail" or cfg.discriminator.input != "state_action":
        raise SystemExit(f"{path}: the plain loop implements reward.form=gail on state_action inputs only")
    if cfg.discriminator_loss.loss != "logistic" or cfg.discriminator_loss.gp_mode != "interpolate":
        raise SystemExit(f"{path}: the plain loop implements the logistic loss with an interpolated penalty only")
    if cfg.discriminator_loss.entropy_bonus or cfg.discriminator_loss.weight_decay or cfg.reward.clip is not None:
        raise SystemExit(f"{path}: the plain loop has no entropy bonus, weight decay or reward clip")
    if cfg.sac.target_entropy != "auto" or cfg.sac.get("max_grad_norm") is not None:
        raise SystemExit(f"{path}: the plain loop uses target_entropy = -action_dim ('auto') and no gradient clipping")
    return cfg


# -- data -------------------------------------------------------------------------------------


def random_transitions(n: int, obs_dim: int, act_dim: int, absorbing: bool, seed: int) -> TensorDict:
    """``n`` random transitions with the keys the recipe stores (after its absorbing preprocessing:
    indicator column appended; no terminations, so no absorbing rows)."""
    gen = torch.Generator().manual_seed(seed)
    flags = torch.zeros(n, 1, dtype=torch.bool)
    batch = TensorDict(
        {
            "observation": torch.randn(n, obs_dim, generator=gen),
            "action": torch.rand(n, act_dim, generator=gen) * 2 - 1,
            "next": {
                "observation": torch.randn(n, obs_dim, generator=gen),
                "reward": torch.randn(n, 1, generator=gen),
                "done": flags.clone(),
                "terminated": flags.clone(),
                "truncated": flags.clone(),
            },
        },
        batch_size=[n],
    )
    if absorbing:
        transform = AbsorbingStateTransform()
        batch = transform.absorb(transform.add_indicator(batch))
    return batch


# -- ilrl, wired as recipes/dac/dac_sac.py ---------------------------------------------------


class IlrlDAC:
    """The recipe's objects and its ``update()``, on pre-filled buffers: the recipe builds them
    in its script (``recipes/dac/dac_sac.py``), next to the env and collector; this repeats the minimal calls of
    its ``method=gail`` path (a discriminator step on an expert sample and an agent sample, then
    the actor-critic update on a rewarded agent sample)."""

    def __init__(self, cfg, env, agent: TensorDict, expert: TensorDict, discriminator: bool = True, seed: int = 0,
                 direct: bool = True):
        torch.manual_seed(seed)
        self.cfg = cfg
        self.with_discriminator = discriminator
        transform = None
        if discriminator:
            self.expert_buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(expert.shape[0]),
                                                        batch_size=cfg.discriminator_optim.batch_size)
            self.expert_buffer.extend(expert)
            self.discriminator = build_discriminator(cfg.discriminator, env)
            self.disc_loss = DiscriminatorLoss(self.discriminator, **cfg.discriminator_loss)
            self.disc_loss.diagnostics = False  # as the recipe: it logs D's loss terms alone
            self.disc_optimizer = adam(self.discriminator.parameters(), lr=cfg.discriminator_optim.lr)
            transform = DiscriminatorReward(self.discriminator, reward=cfg.reward.form, clip=cfg.reward.clip)
        self.buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(agent.shape[0]), batch_size=cfg.batch_size,
                                             transform=transform)
        self.buffer.extend(agent)
        # The recipes' actor-critic batches: MixedBatchSampler (DAC) and stored_sample (plain SAC).
        self.batches = (MixedBatchSampler(self.buffer, self.expert_buffer, batch_size=cfg.batch_size,
                                          expert_fraction=float(cfg.get("expert_mix", 0.0)),
                                          agent_reward=transform, expert_reward=transform)
                        if discriminator else None)
        self.actor = build_actor(cfg.policy, env)
        self.qvalue = build_state_action_value(cfg.critic, env)
        # (``direct`` only when False, so that the script also times an ilrl without that option)
        self.sac = SACUpdater.from_config(self.actor, self.qvalue, cfg.sac, action_spec=env.action_spec_unbatched,
                                          **({} if direct else {"direct": False}))
        if direct and hasattr(self.sac, "direct") and self.sac.direct is None:
            raise AssertionError("SACUpdater did not take its direct path on the recipe's networks")
        self.updates = 0

    def update(self) -> dict:
        stats = {}
        if self.with_discriminator and self.updates % self.cfg.discriminator_optim.every == 0:
            pair = discriminator_batch(self.expert_buffer, self.buffer, self.discriminator.in_keys)
            stats = optimizer_step(self.disc_loss(pair), self.disc_optimizer)
        self.updates += 1
        batch = self.batches.sample() if self.batches is not None else stored_sample(self.buffer)
        return {**self.sac.update(batch), **stats}


# -- the plain single-file PyTorch loop -------------------------------------------------------


def mlp(in_features: int, out_features: int, hidden: list[int], activation: str) -> nn.Sequential:
    layers, width = [], in_features
    for size in hidden:
        layers += [nn.Linear(width, size), ACTIVATIONS[activation]()]
        width = size
    return nn.Sequential(*layers, nn.Linear(width, out_features))


# The plain loop's Adam: fused, the kernel ilrl.objectives.training.adam picks (the same optimiser on
# both sides), or PyTorch's default (foreach) with --plain-default-adam, to read the optimiser's share apart.
PLAIN_ADAM: dict = {"fused": True}


class PlainSAC:
    """SAC with a tanh-Gaussian actor, twin Q + Polyak targets and a learned temperature."""

    def __init__(self, obs_dim: int, act_dim: int, cfg, seed: int = 0):
        torch.manual_seed(seed)
        sac = cfg.sac
        self.actor = mlp(obs_dim, 2 * act_dim, list(cfg.policy.hidden_sizes), cfg.policy.activation)
        self.q1 = mlp(obs_dim + act_dim, 1, list(cfg.critic.hidden_sizes), cfg.critic.activation)
        self.q2 = mlp(obs_dim + act_dim, 1, list(cfg.critic.hidden_sizes), cfg.critic.activation)
        self.q1_target, self.q2_target = copy.deepcopy(self.q1), copy.deepcopy(self.q2)
        for p in [*self.q1_target.parameters(), *self.q2_target.parameters()]:
            p.requires_grad_(False)
        self.q_params = [*self.q1.parameters(), *self.q2.parameters()]
        self.target_params = [*self.q1_target.parameters(), *self.q2_target.parameters()]
        self.log_alpha = nn.Parameter(torch.tensor(math.log(sac.alpha_init)))
        self.target_entropy = -float(act_dim)
        self.gamma, self.tau = sac.gamma, sac.tau
        self.actor_optim = torch.optim.Adam(self.actor.parameters(), lr=sac.lr, **PLAIN_ADAM)
        self.critic_optim = torch.optim.Adam(self.q_params, lr=sac.lr, **PLAIN_ADAM)
        self.alpha_optim = torch.optim.Adam([self.log_alpha], lr=sac.lr, **PLAIN_ADAM)

    def sample(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """A reparameterised tanh-Gaussian action and its log-probability."""
        loc, pre_scale = self.actor(obs).chunk(2, -1)
        scale = F.softplus(pre_scale + SCALE_BIAS) + SCALE_MIN
        noise = torch.randn_like(loc)
        u = loc + scale * noise
        log_prob = (
            -0.5 * noise.pow(2) - scale.log() - LOG_SQRT_2PI - 2 * (LOG_2 - u - F.softplus(-2 * u))
        ).sum(-1)
        return torch.tanh(u), log_prob

    def losses(self, obs, action, reward, next_obs, terminated) -> tuple[torch.Tensor, ...]:
        alpha = self.log_alpha.detach().exp()
        with torch.no_grad():
            next_action, next_log_prob = self.sample(next_obs)
            x = torch.cat([next_obs, next_action], -1)
            next_value = torch.min(self.q1_target(x), self.q2_target(x)) - alpha * next_log_prob.unsqueeze(-1)
            target = reward + self.gamma * (~terminated) * next_value
        x = torch.cat([obs, action], -1)
        loss_q = (self.q1(x) - target).pow(2).mean() + (self.q2(x) - target).pow(2).mean()
        new_action, log_prob = self.sample(obs)
        for p in self.q_params:  # the actor's term must not train the critics
            p.requires_grad_(False)
        x = torch.cat([obs, new_action], -1)
        q_new = torch.min(self.q1(x), self.q2(x)).squeeze(-1)
        for p in self.q_params:
            p.requires_grad_(True)
        loss_actor = (alpha * log_prob - q_new).mean()
        loss_alpha = -(self.log_alpha * (log_prob.detach() + self.target_entropy)).mean()
        return loss_q, loss_actor, loss_alpha

    def update(self, obs, action, reward, next_obs, terminated) -> None:
        loss_q, loss_actor, loss_alpha = self.losses(obs, action, reward, next_obs, terminated)
        optims = (self.critic_optim, self.actor_optim, self.alpha_optim)
        for optim in optims:
            optim.zero_grad(set_to_none=True)
        (loss_q + loss_actor + loss_alpha).backward()
        for optim in optims:
            optim.step()
        with torch.no_grad():
            for target, source in zip(self.target_params, self.q_params):
                target.lerp_(source, self.tau)


class PlainDiscriminator:
    """D(s, a) logits; logistic loss + interpolated gradient penalty; reward softplus(logit)."""

    def __init__(self, obs_dim: int, act_dim: int, cfg, seed: int = 0):
        torch.manual_seed(seed)
        self.net = mlp(obs_dim + act_dim, 1, list(cfg.discriminator.hidden_sizes), cfg.discriminator.activation)
        self.optim = torch.optim.Adam(self.net.parameters(), lr=cfg.discriminator_optim.lr, **PLAIN_ADAM)
        self.penalty = cfg.discriminator_loss.gradient_penalty
        self.gp_target = cfg.discriminator_loss.gp_target

    def loss(self, expert_obs, expert_action, agent_obs, agent_action) -> torch.Tensor:
        x_expert = torch.cat([expert_obs, expert_action], -1)
        x_agent = torch.cat([agent_obs, agent_action], -1)
        n = min(x_expert.shape[0], x_agent.shape[0])
        eps = torch.rand(n, 1)
        x_mix = (eps * x_expert[:n] + (1 - eps) * x_agent[:n]).requires_grad_(True)
        logits = self.net(torch.cat([x_expert, x_agent, x_mix], 0))
        z_expert, z_agent, z_mix = logits.split([x_expert.shape[0], x_agent.shape[0], n], 0)
        loss = F.softplus(-z_expert).mean() + F.softplus(z_agent).mean()
        (grad,) = torch.autograd.grad(z_mix.sum(), x_mix, create_graph=True)
        norm = (grad.pow(2).sum(-1) + 1e-12).sqrt()
        return loss + self.penalty * (norm - self.gp_target).pow(2).mean()

    def step(self, expert_obs, expert_action, agent_obs, agent_action) -> None:
        loss = self.loss(expert_obs, expert_action, agent_obs, agent_action)
        self.optim.zero_grad(set_to_none=True)
        loss.backward()
        self.optim.step()

    def reward(self, obs, action) -> torch.Tensor:
        with torch.no_grad():
            return F.softplus(self.net(torch.cat([obs, action], -1)))


class PlainData:
    """Transitions as preallocated tensors, sampled by ``torch.randint`` indexing."""

    def __init__(self, data: TensorDict):
        self.obs, self.action = data["observation"], data["action"]
        self.next_obs, self.reward = data["next", "observation"], data["next", "reward"]
        self.terminated = data["next", "terminated"]
        self.n = data.shape[0]

    def indices(self, batch_size: int) -> torch.Tensor:
        return torch.randint(self.n, (batch_size,))


def make_plain_updates(cfg, obs_dim, act_dim, agent: TensorDict, expert: TensorDict) -> tuple[Callable, Callable]:
    agent_data, expert_data = PlainData(agent), PlainData(expert)
    batch, disc_batch, every = cfg.batch_size, cfg.discriminator_optim.batch_size, cfg.discriminator_optim.every
    sac_dac, disc = PlainSAC(obs_dim, act_dim, cfg), PlainDiscriminator(obs_dim, act_dim, cfg)
    sac_alone = PlainSAC(obs_dim, act_dim, cfg)
    counter = [0]

    def dac_update() -> None:
        if counter[0] % every == 0:
            e, a = expert_data.indices(disc_batch), agent_data.indices(disc_batch)
            disc.step(expert_data.obs[e], expert_data.action[e], agent_data.obs[a], agent_data.action[a])
        counter[0] += 1
        i = agent_data.indices(batch)
        obs, action = agent_data.obs[i], agent_data.action[i]
        sac_dac.update(obs, action, disc.reward(obs, action), agent_data.next_obs[i], agent_data.terminated[i])

    def sac_update() -> None:
        i = agent_data.indices(batch)
        sac_alone.update(agent_data.obs[i], agent_data.action[i], agent_data.reward[i], agent_data.next_obs[i],
                         agent_data.terminated[i])

    return dac_update, sac_update


# -- the consistency check --------------------------------------------------------------------


def copy_weights(ilrl: IlrlDAC, sac: PlainSAC, disc: PlainDiscriminator) -> None:
    loss = ilrl.sac.loss
    actor = loss.actor_network_params["module", "0", "module", "0"]
    sac.actor.load_state_dict({".".join(k): v.data for k, v in actor.items(True, True)})
    for i, (q, q_target) in enumerate(((sac.q1, sac.q1_target), (sac.q2, sac.q2_target))):
        q.load_state_dict({".".join(k): v[i].data for k, v in loss.qvalue_network_params["module", "net"].items(True, True)})
        q_target.load_state_dict(
            {".".join(k): v[i].data for k, v in loss.target_qvalue_network_params["module", "net"].items(True, True)}
        )
    sac.log_alpha.data.copy_(loss.log_alpha.data)
    disc.net.load_state_dict(ilrl.discriminator.module.mlp.state_dict())


def check_same_losses(cfg, env, obs_dim: int, act_dim: int, agent: TensorDict, expert: TensorDict) -> float:
    """The plain loop computes ilrl's losses and rewards: copy the weights, share the seed, compare."""
    ilrl = IlrlDAC(cfg, env, agent, expert)
    sac, disc = PlainSAC(obs_dim, act_dim, cfg), PlainDiscriminator(obs_dim, act_dim, cfg)
    copy_weights(ilrl, sac, disc)
    n = cfg.batch_size
    batch, expert_batch = agent[:n].clone(), expert[:n].clone()
    ilrl.buffer.transform(batch)  # the sample-time reward, written into ("next", "reward")
    plain_reward = disc.reward(batch["observation"], batch["action"])
    gaps = {"reward": (batch["next", "reward"] - plain_reward).abs().max().item()}
    torch.manual_seed(123)
    plain = sac.losses(batch["observation"], batch["action"], batch["next", "reward"], batch["next", "observation"],
                       batch["next", "terminated"])
    # against torchrl's SACLoss.forward and against SACUpdater's direct path, on the same draws
    for label, losses in (("sacloss", ilrl.sac.loss), ("direct", getattr(ilrl.sac, "losses", ilrl.sac.loss))):
        torch.manual_seed(123)
        out = losses(batch.clone())
        for name, value in zip(("loss_qvalue", "loss_actor", "loss_alpha"), plain):
            gaps[f"{label}_{name}"] = abs(out[name].item() - value.item()) / max(1.0, abs(value.item()))
    torch.manual_seed(321)
    d = ilrl.disc_loss(TensorDict({"expert": expert_batch, "policy": batch}, []))
    torch.manual_seed(321)
    plain_d = disc.loss(expert_batch["observation"], expert_batch["action"], batch["observation"], batch["action"])
    ilrl_d = d["loss_discriminator"] + d["loss_gradient_penalty"]
    gaps["loss_discriminator"] = abs(ilrl_d.item() - plain_d.item()) / max(1.0, abs(plain_d.item()))
    worst = max(gaps.values())
    if worst > 1e-4:
        raise AssertionError(f"the plain loop differs from ilrl (relative gaps {gaps})")
    return worst


# -- timing -----------------------------------------------------------------------------------




def time_pieces(cfg, env, obs_dim: int, act_dim: int, agent: TensorDict, expert: TensorDict, args) -> list[dict]:
    """Where an update's time goes: its parts timed alone (CPU time per call, interleaved chunks),
    ilrl's beside the plain loop's, on fixed batches where the part is an update."""
    ilrl = IlrlDAC(cfg, env, agent, expert)
    sacloss = IlrlDAC(cfg, env, agent, expert, discriminator=False, direct=False)
    plain_sac, disc = PlainSAC(obs_dim, act_dim, cfg), PlainDiscriminator(obs_dim, act_dim, cfg)
    agent_data, expert_data = PlainData(agent), PlainData(expert)
    batch = ilrl.buffer.sample()
    tensors = (batch["observation"], batch["action"], batch["next", "reward"], batch["next", "observation"],
               batch["next", "terminated"])
    pair = TensorDict({"expert": ilrl.expert_buffer.sample(), "policy": ilrl.buffer.sample()}, [])
    groups = (pair["expert", "observation"], pair["expert", "action"], pair["policy", "observation"],
              pair["policy", "action"])
    n = cfg.batch_size

    def plain_agent_sample():
        i = agent_data.indices(n)
        obs, action = agent_data.obs[i], agent_data.action[i]
        return disc.reward(obs, action), agent_data.next_obs[i], agent_data.terminated[i]

    def plain_expert_sample():
        i = expert_data.indices(n)
        return expert_data.obs[i], expert_data.action[i]

    pieces = {
        "SAC losses (forward), ilrl direct path": lambda: ilrl.sac.losses(batch),
        "SAC losses (forward), torchrl SACLoss": lambda: sacloss.sac.loss(batch),
        "SAC losses (forward), plain": lambda: plain_sac.losses(*tensors),
        "SAC update on a fixed batch, ilrl direct path": lambda: ilrl.sac.update(batch),
        "SAC update on a fixed batch, torchrl SACLoss": lambda: sacloss.sac.update(batch),
        "SAC update on a fixed batch, plain": lambda: plain_sac.update(*tensors),
        "discriminator step on a fixed pair, ilrl": lambda: optimizer_step(ilrl.disc_loss(pair), ilrl.disc_optimizer),
        "discriminator step on a fixed pair, plain": lambda: disc.step(*groups),
        "agent sample + sample-time reward, ilrl (MixedBatchSampler)": ilrl.batches.sample,
        "agent sample, no transform, ilrl (stored_sample)": lambda: stored_sample(sacloss.buffer),
        "expert sample, ilrl (stored_sample)": lambda: stored_sample(ilrl.expert_buffer),
        "agent sample + sample-time reward, TensorDictReplayBuffer.sample()": ilrl.buffer.sample,
        "agent indexing + reward, plain": plain_agent_sample,
        "expert indexing, plain": plain_expert_sample,
    }
    chunks = {name: timed(piece) for name, piece in pieces.items()}
    times: dict[str, list[float]] = {name: [] for name in pieces}
    names = list(pieces)
    for name in names:
        chunks[name](2)
    for repeat in range(args.repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            times[name].append(chunks[name](args.updates)[1] / args.updates)
    return [{"piece": name, "cpu_ms_per_call": 1e3 * statistics.median(ts), "cpu_ms_per_call_min": 1e3 * min(ts)}
            for name, ts in times.items()]


def fmt(ratio: float | None) -> str:
    return "-" if ratio is None else f"{ratio:.2f}x"


def run_shape(name: str, cfg, args) -> dict:
    env_id, base_obs_dim, act_dim = SHAPES[name]
    env = build_env(env_id, num_envs=1, seed=0, max_episode_steps=cfg.max_episode_steps)
    if cfg.absorbing:
        env.append_transform(AbsorbingStateTransform())
    obs_dim = env.observation_spec["observation"].shape[-1]
    if env.action_spec_unbatched.shape[-1] != act_dim:
        raise AssertionError(f"{env_id}: action dim {env.action_spec_unbatched.shape[-1]}, expected {act_dim}")
    agent = random_transitions(args.n_agent, base_obs_dim, act_dim, cfg.absorbing, seed=1)
    expert = random_transitions(args.n_expert, base_obs_dim, act_dim, cfg.absorbing, seed=2)
    gap = check_same_losses(cfg, env, obs_dim, act_dim, agent, expert)

    ilrl_dac = IlrlDAC(cfg, env, agent, expert)
    ilrl_sac = IlrlDAC(cfg, env, agent, expert, discriminator=False)
    plain_dac, plain_sac = make_plain_updates(cfg, obs_dim, act_dim, agent, expert)
    # (row, baseline row for its ratio, chunk function)
    rows = [
        (ROW_PLAIN_DAC, ROW_PLAIN_DAC, timed(plain_dac)),
        (ROW_ILRL_DAC, ROW_PLAIN_DAC, timed(ilrl_dac.update)),
        (ROW_PLAIN_SAC, ROW_PLAIN_SAC, timed(plain_sac)),
        (ROW_ILRL_SAC, ROW_PLAIN_SAC, timed(ilrl_sac.update)),
    ]
    if not args.no_before:  # the SACUpdater path before the direct one: torchrl's SACLoss.forward
        before_dac = IlrlDAC(cfg, env, agent, expert, direct=False)
        before_sac = IlrlDAC(cfg, env, agent, expert, discriminator=False, direct=False)
        rows += [
            (ROW_BEFORE_DAC, ROW_PLAIN_DAC, timed(before_dac.update)),
            (ROW_BEFORE_SAC, ROW_PLAIN_SAC, timed(before_sac.update)),
        ]
    times = interleaved({row: chunk for row, _, chunk in rows}, args.updates, args.repeats)

    wall = {row: args.updates / statistics.median(t for t, _ in ts) for row, ts in times.items()}
    cpu = {row: args.updates / statistics.median(c for _, c in ts) for row, ts in times.items()}
    results = []
    for row, base, _ in rows:
        rates = [args.updates / t for t, _ in times[row]]
        results.append(
            {
                "shapes": name,
                "row": row,
                "updates_per_s": wall[row],
                "updates_per_s_min": min(rates),
                "updates_per_s_max": max(rates),
                "updates_per_cpu_s": cpu[row],
                "ms_per_update": 1e3 / wall[row],
                "ratio_vs": base,
                "ratio": wall[row] / wall[base],
                "ratio_cpu": cpu[row] / cpu[base],
            }
        )
    pairs = {
        "ilrl_dac_vs_plain_dac": (ROW_ILRL_DAC, ROW_PLAIN_DAC),
        "ilrl_sac_vs_plain_sac": (ROW_ILRL_SAC, ROW_PLAIN_SAC),
        "ilrl_dac_vs_ilrl_sac": (ROW_ILRL_DAC, ROW_ILRL_SAC),
        "plain_dac_vs_plain_sac": (ROW_PLAIN_DAC, ROW_PLAIN_SAC),
    }
    if not args.no_before:
        pairs["ilrl_dac_direct_vs_sacloss_forward"] = (ROW_ILRL_DAC, ROW_BEFORE_DAC)
        pairs["ilrl_sac_direct_vs_sacloss_forward"] = (ROW_ILRL_SAC, ROW_BEFORE_SAC)
    ratios = {key: {"wall": wall[a] / wall[b], "cpu": cpu[a] / cpu[b]} for key, (a, b) in pairs.items()}
    pieces = time_pieces(cfg, env, obs_dim, act_dim, agent, expert, args) if args.pieces else []
    return {"shapes": name, "env": env_id, "obs_dim": obs_dim, "act_dim": act_dim, "loss_gap": gap,
            "rows": results, "ratios": ratios, "pieces": pieces}


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="tiny sizes, a few seconds (smoke test)")
    parser.add_argument("--shapes", nargs="+", choices=sorted(SHAPES), default=["halfcheetah"])
    parser.add_argument("--n-agent", type=int, default=100_000, help="random transitions in the agent buffer")
    parser.add_argument("--n-expert", type=int, default=10_000, help="random transitions in the expert buffer")
    parser.add_argument("--updates", type=int, default=20, help="updates per timed chunk")
    parser.add_argument("--repeats", type=int, default=15, help="chunks per row, interleaved across rows")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--plain-default-adam", action="store_true",
                        help="the plain loop steps PyTorch's default (foreach) Adams instead of ilrl's fused ones")
    parser.add_argument("--no-before", action="store_true",
                        help="skip the SACUpdater(direct=False) rows (torchrl's SACLoss.forward, "
                             "SACUpdater's general path)")
    parser.add_argument("--pieces", action="store_true",
                        help="then time an update's parts alone (SAC losses, SAC update, discriminator step, samples)")
    parser.add_argument("--config", default=str(RECIPE_CONFIG), help="the DAC recipe config to read sizes from")
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "dac_throughput.json"))
    args = parser.parse_args(argv)
    PLAIN_ADAM.clear()
    PLAIN_ADAM.update({} if args.plain_default_adam else {"fused": True})
    # torchrl's LossModule warns about attributes its SACLoss never declares; not ours to fix.
    warnings.filterwarnings("ignore", message="The name target_")
    logging.getLogger("torchrl").setLevel(logging.WARNING)  # one "Initialized LazyTensorStorage" line per buffer
    if args.quick:
        args.n_agent, args.n_expert, args.updates, args.repeats = 2_000, 1_000, 3, 2
    torch.set_num_threads(args.threads)
    cfg = recipe_config(Path(args.config))
    machine = machine_note()
    blocks = [run_shape(name, cfg, args) for name in args.shapes]
    machine["loadavg_end"] = os.getloadavg()

    print(
        f"\n## DAC update throughput (batch {cfg.batch_size}, {list(cfg.policy.hidden_sizes)} actor and twin critics, "
        f"{list(cfg.discriminator.hidden_sizes)} {cfg.discriminator.activation} discriminator, gradient penalty "
        f"{cfg.discriminator_loss.gradient_penalty:g}, one discriminator step per {cfg.discriminator_optim.every} "
        f"SAC update(s))\n"
    )
    print(
        f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
        f"{machine['torchrl']}, tensordict {machine['tensordict']}, {args.threads} torch thread(s); load average "
        f"{machine['loadavg_start'][0]:.2f} at start, {machine['loadavg_end'][0]:.2f} at end; {args.repeats} "
        f"interleaved chunks of {args.updates} updates per row, medians; buffers of {args.n_agent} agent and "
        f"{args.n_expert} expert random transitions; ilrl's Adams fused, the plain loop's "
        f"{'PyTorch default (foreach)' if args.plain_default_adam else 'fused too (the same optimiser)'}"
    )
    for block in blocks:
        print(
            f"{block['shapes']}: obs {block['obs_dim']} (with the absorbing indicator: {bool(cfg.absorbing)}), "
            f"action {block['act_dim']}; plain loop equals ilrl on copied weights (largest relative gap "
            f"{block['loss_gap']:.1e})"
        )
    print("\n| shapes | row | updates/s (median) | min-max | ms/update | CPU ms/update | ratio | ratio, CPU time | vs |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    for block in blocks:
        for r in block["rows"]:
            print(
                f"| {r['shapes']} | {r['row']} | {r['updates_per_s']:,.1f} | {r['updates_per_s_min']:,.1f}-"
                f"{r['updates_per_s_max']:,.1f} | {r['ms_per_update']:.2f} | {1e3 / r['updates_per_cpu_s']:.2f} | "
                f"{fmt(r['ratio'])} | {fmt(r['ratio_cpu'])} | {r['ratio_vs']} |"
            )
    if any(block["pieces"] for block in blocks):
        print("\n| shapes | piece | CPU ms per call (median) | min |")
        print("|---|---|---:|---:|")
        for block in blocks:
            for piece in block["pieces"]:
                print(f"| {block['shapes']} | {piece['piece']} | {piece['cpu_ms_per_call']:.2f} | "
                      f"{piece['cpu_ms_per_call_min']:.2f} |")
    print()
    for block in blocks:
        for key, value in block["ratios"].items():
            print(f"- {block['shapes']} {key}: {value['wall']:.2f}x (CPU time: {value['cpu']:.2f}x)")

    report = {
        "benchmark": "dac_throughput",
        "command": command_line(argv),
        "config": vars(args),
        "recipe_config": {
            **{k: cfg[k] for k in ("batch_size", "absorbing")},
            **{k: OmegaConf.to_container(cfg[k]) for k in RECIPE_SECTIONS},
        },
        "machine": machine,
        "blocks": blocks,
        "rows": [r for block in blocks for r in block["rows"]],
        "ratios": {f"{block['shapes']}_{k}": v for block in blocks for k, v in block["ratios"].items()},
    }
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
