"""PPO throughput on gym:HalfCheetah-v5 (env steps/s, collection + GAE + clipped-PPO updates): ilrl's
pieces wired as ``recipes/ppo/ppo.py`` wires them, beside a single-file plain PyTorch PPO loop doing
the same work, measured side by side in one run.

Sizes come from ``recipes/ppo/config.yaml`` (read, never changed): ``frames_per_batch`` 2048, the
64x64 tanh ``policy`` (a tanh-Gaussian with state-dependent scale on HalfCheetah's bounded actions)
and ``critic``, and every ``ppo`` setting (gamma 0.99, lambda 0.95, clip 0.2, entropy 0.01, critic
0.5 with smooth-L1, advantages normalised per minibatch, 4 epochs of 256-sample minibatches, Adam
lr 3e-4, gradient norm clipped at 0.5). ``num_envs`` is this script's ``--num-envs`` (default 8:
8 simulators x 256 steps per batch, the MuJoCo setting the GAIL recipe's docstring uses; the
config's own 64 is sized for Doors). Rows:

- plain PyTorch PPO: gymnasium ``SyncVectorEnv`` with the same N (autoreset off, finished envs reset
  through ``reset_mask`` as TorchRL does), ``nn.Sequential`` actor and critic of the same sizes and
  initialisation, the tanh-Gaussian written inline (TorchRL's safe tanh and its clamp, the log-density
  of the pre-tanh draw at sampling time and of ``atanh(action)`` in the loss), preallocated [T, N]
  buffers, GAE as a reversed loop over T (bootstrapping through truncation, stopping at termination),
  the clipped surrogate, the one-sample entropy estimate ``ClipPPOLoss`` uses for a tanh-Gaussian,
  the smooth-L1 critic loss, one Adam over both networks, ``clip_grad_norm_``. The baseline.
- ilrl PPO: ``make_env`` (``build_env``), ``build_actor`` / ``build_value`` from the config's
  ``policy`` / ``critic``, ``PPOUpdater.from_config(cfg.ppo)`` (TorchRL's ``GAE``, ``ClipPPOLoss``'s
  terms through ilrl's direct path ``DirectPPOLoss``, and ilrl's ``optimizer_step``),
  ``build_collector`` (the direct backend) iterated with ``batches``; one iteration is the recipe's
  ``next(batch)``, ``ppo.update(batch)``, ``sync_weights(collector)`` (the recipe's logging and
  evaluation are left out of both rows).
- with ``--clipppoloss-row``, also ilrl PPO with ``direct=False``: the same, with torchrl's
  ``ClipPPOLoss`` itself called on every minibatch (what the direct path replaces);
- with ``--compiled-row``, also ilrl PPO with ``ppo.compile=true``: each minibatch step compiled
  (``ilrl.fast.compiled``), against the plain loop's eager steps: context, not the target's row.

A consistency check runs first: with ilrl's weights copied into the plain networks, on one batch
collected by ilrl, the plain loop's advantages and value targets, and its objective, entropy and
critic terms on one minibatch (same random seed for the entropy draw), must equal ilrl's
(``PPOUpdater.losses``, the path the ilrl row times; printed as the largest difference).

Every row is timed in chunks of ``--iterations`` PPO iterations; the repeats interleave the rows (the
order alternates each repeat), the table reports medians and each chunk's split into collection
and update time; ratios divide by the plain loop's median from the same run. Each chunk also
records this process's CPU time (``time.process_time``; everything runs in this one process, one
torch thread), whose ratio moves less when other jobs preempt the benchmark. ilrl's target:
>= 0.9x the plain loop.

    python benchmarks/ppo_throughput.py                   # ~1 min; markdown table + JSON
    python benchmarks/ppo_throughput.py --num-envs 8 64   # also the config's num_envs
    python benchmarks/ppo_throughput.py --quick           # smoke test, a few seconds
    python benchmarks/ppo_throughput.py --profile         # also cProfile two ilrl iterations
    python benchmarks/ppo_throughput.py --clipppoloss-row # also ilrl with direct=False
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time
import warnings
from pathlib import Path

import gymnasium as gym
import torch
from omegaconf import OmegaConf
from reporting import command_line, cprofile, machine_note, write_report
from torch import nn
from torch.nn import functional as F

from ilrl.builders import build_actor, build_collector, build_env, build_value
from ilrl.collectors.backends import batches, sync_weights
from ilrl.rl import PPOUpdater

ENV = "HalfCheetah-v5"
REPO = Path(__file__).resolve().parents[1]
RECIPE_CONFIG = REPO / "recipes" / "ppo" / "config.yaml"
ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU}
SCALE_MIN = 0.01  # NormalParamExtractor's "biased_softplus_1.0": softplus(x + b) + 0.01, scale 1 at x = 0
SCALE_BIAS = math.log(math.expm1(1.0 - SCALE_MIN))
LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)
LOG_2 = math.log(2.0)
TANH_LIMIT = 1.0 - torch.finfo(torch.float32).resolution  # TorchRL's safe tanh / atanh clamp
ADV_EPS = torch.finfo(torch.float32).resolution  # TorchRL's advantage standardisation floor
ROW_PLAIN = "plain PyTorch PPO (SyncVectorEnv)"
ROW_ILRL = "ilrl PPO (build_collector + PPOUpdater)"
ROW_ILRL_CLIPPPOLOSS = "ilrl PPO, direct=False (ClipPPOLoss per minibatch)"
ROW_ILRL_COMPILED = "ilrl PPO, ppo.compile=true (compiled minibatch steps)"
TARGET = 0.9


def recipe_config(path: Path = RECIPE_CONFIG):
    cfg = OmegaConf.load(path)
    if cfg.policy.distribution not in (None, "tanh_normal"):
        raise SystemExit(f"{path}: the plain loop implements the tanh-Gaussian policy only")
    if cfg.ppo.anneal_lr:
        raise SystemExit(f"{path}: the plain loop has no learning-rate schedule")
    if cfg.get("collector", {}).get("backend", "direct") != "direct":
        raise SystemExit(f"{path}: the benchmark times the direct (single-process) collector only")
    return cfg


# -- the plain loop -----------------------------------------------------------------------------


def mlp(sizes: list[int], activation: str) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(ACTIVATIONS[activation]())
    return nn.Sequential(*layers)


def tanh_normal_log_prob(u: torch.Tensor, loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """log-density of tanh(u) for u ~ N(loc, scale), summed over the action dims."""
    gauss = -0.5 * ((u - loc) / scale).pow(2) - scale.log() - LOG_SQRT_2PI
    log_det = 2 * (LOG_2 - u - F.softplus(-2 * u))
    return (gauss - log_det).sum(-1)


class PlainPPO:
    """A single-file PPO on gymnasium's SyncVectorEnv: collection into [T, N] buffers, GAE, clipped
    surrogate + entropy estimate + smooth-L1 critic, epochs of shuffled minibatches, one Adam."""

    def __init__(self, cfg, num_envs: int, frames_per_batch: int, seed: int):
        torch.manual_seed(seed)
        ppo = cfg.ppo
        self.gamma, self.lmbda, self.clip = ppo.gamma, ppo.lmbda, ppo.clip_epsilon
        self.entropy_coeff, self.critic_coeff = ppo.entropy_coeff, ppo.critic_coeff
        self.normalize_advantage, self.epochs = ppo.normalize_advantage, ppo.epochs
        self.minibatch_size, self.max_grad_norm = ppo.minibatch_size, ppo.max_grad_norm
        self.vec = gym.vector.SyncVectorEnv(
            [lambda: gym.make(ENV)] * num_envs, autoreset_mode=gym.vector.AutoresetMode.DISABLED
        )
        obs, _ = self.vec.reset(seed=seed)
        self.obs = torch.as_tensor(obs, dtype=torch.float32)
        obs_dim = self.vec.single_observation_space.shape[0]
        act_dim = self.vec.single_action_space.shape[0]
        self.actor = mlp([obs_dim, *cfg.policy.hidden_sizes, 2 * act_dim], cfg.policy.activation)
        self.critic = mlp([obs_dim, *cfg.critic.hidden_sizes, 1], cfg.critic.activation)
        self.params = [*self.actor.parameters(), *self.critic.parameters()]
        self.optimizer = torch.optim.Adam(self.params, lr=ppo.lr)
        self.T, self.N = frames_per_batch // num_envs, num_envs
        T, N = self.T, self.N
        self.buf = {
            "obs": torch.zeros(T, N, obs_dim), "next_obs": torch.zeros(T, N, obs_dim),
            "action": torch.zeros(T, N, act_dim), "log_prob": torch.zeros(T, N), "reward": torch.zeros(T, N),
            "terminated": torch.zeros(T, N, dtype=torch.bool), "done": torch.zeros(T, N, dtype=torch.bool),
        }

    def dist_params(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        loc, pre_scale = self.actor(obs).chunk(2, -1)
        return loc, F.softplus(pre_scale + SCALE_BIAS) + SCALE_MIN

    @torch.no_grad()
    def collect(self) -> None:
        buf, obs = self.buf, self.obs
        for t in range(self.T):
            loc, scale = self.dist_params(obs)
            u = loc + scale * torch.randn_like(loc)
            action = u.tanh().clamp(-TANH_LIMIT, TANH_LIMIT)
            next_obs, reward, terminated, truncated, _ = self.vec.step(action.numpy())
            buf["obs"][t], buf["action"][t] = obs, action
            buf["log_prob"][t] = tanh_normal_log_prob(u, loc, scale)
            buf["next_obs"][t] = torch.from_numpy(next_obs)
            buf["reward"][t] = torch.from_numpy(reward)
            buf["terminated"][t] = torch.from_numpy(terminated)
            done = terminated | truncated
            buf["done"][t] = torch.from_numpy(done)
            if done.any():
                next_obs, _ = self.vec.reset(options={"reset_mask": done})
            obs = torch.as_tensor(next_obs, dtype=torch.float32)
        self.obs = obs

    @torch.no_grad()
    def advantages(self) -> tuple[torch.Tensor, torch.Tensor]:
        buf, T = self.buf, self.T
        values = self.critic(torch.cat([buf["obs"], buf["next_obs"]])).squeeze(-1)
        value, next_value = values[:T], values[T:]
        not_terminated = (~buf["terminated"]).float()
        carry = (~buf["done"]).float() * (self.gamma * self.lmbda)
        delta = buf["reward"] + self.gamma * not_terminated * next_value - value
        advantage = torch.zeros_like(delta)
        last = torch.zeros_like(delta[0])
        for t in range(T - 1, -1, -1):
            last = delta[t] + carry[t] * last
            advantage[t] = last
        return advantage, advantage + value

    def loss(self, obs, action, old_log_prob, advantage, value_target, entropy_noise=None) -> dict:
        if self.normalize_advantage and advantage.numel() > 1:
            advantage = (advantage - advantage.mean()) / advantage.std().clamp_min(ADV_EPS)
        loc, scale = self.dist_params(obs)
        u = action.clamp(-TANH_LIMIT, TANH_LIMIT).atanh()
        log_weight = tanh_normal_log_prob(u, loc, scale) - old_log_prob
        gain = torch.minimum(log_weight.exp() * advantage,
                             log_weight.clamp(math.log1p(-self.clip), math.log1p(self.clip)).exp() * advantage)
        noise = torch.randn_like(loc) if entropy_noise is None else entropy_noise
        draw = loc + scale * noise
        entropy = -tanh_normal_log_prob(draw, loc, scale)
        value = self.critic(obs).squeeze(-1)
        return {
            "loss_objective": -gain.mean(),
            "loss_entropy": -self.entropy_coeff * entropy.mean(),
            "loss_critic": self.critic_coeff * F.smooth_l1_loss(value, value_target),
        }

    def update(self) -> None:
        advantage, value_target = self.advantages()
        buf = self.buf
        flat = [buf["obs"].flatten(0, 1), buf["action"].flatten(0, 1), buf["log_prob"].flatten(),
                advantage.flatten(), value_target.flatten()]
        n = flat[0].shape[0]
        for _ in range(self.epochs):
            order = torch.randperm(n)
            for start in range(0, n, self.minibatch_size):
                idx = order[start : start + self.minibatch_size]
                losses = self.loss(*(x[idx] for x in flat))
                self.optimizer.zero_grad(set_to_none=True)
                (losses["loss_objective"] + losses["loss_entropy"] + losses["loss_critic"]).backward()
                nn.utils.clip_grad_norm_(self.params, self.max_grad_norm)
                self.optimizer.step()

    def iteration(self) -> tuple[float, float, float, float]:
        """One PPO iteration; returns (collection wall s, update wall s, collection CPU s, update CPU s)."""
        w0, c0 = time.perf_counter(), time.process_time()
        self.collect()
        w1, c1 = time.perf_counter(), time.process_time()
        self.update()
        return w1 - w0, time.perf_counter() - w1, c1 - c0, time.process_time() - c1


# -- ilrl, wired as recipes/ppo/ppo.py ----------------------------------------------------------


class IlrlPPO:
    """The recipe's objects and loop body: build_env, build_actor/build_value, PPOUpdater,
    build_collector; an iteration is next(batch), ppo.update(batch), sync_weights(collector)."""

    def __init__(self, cfg, num_envs: int, frames_per_batch: int, seed: int, iterations: int,
                 direct: bool = True, compile: bool = False):
        torch.manual_seed(seed)
        self.env = build_env(f"gym:{ENV}", num_envs=num_envs, seed=seed)
        self.actor, self.critic = build_actor(cfg.policy, self.env), build_value(cfg.critic, self.env)
        ppo_config = {**cfg.ppo, "direct": direct, "compile": compile}
        self.ppo = PPOUpdater.from_config(self.actor, self.critic, ppo_config, total_updates=iterations)
        self.collector = build_collector(self.env, self.actor, frames_per_batch=frames_per_batch,
                                         options=cfg.get("collector"), seed=seed)
        self.collected = batches(self.collector)

    def iteration(self) -> tuple[float, float, float, float]:
        w0, c0 = time.perf_counter(), time.process_time()
        batch = next(self.collected)
        w1, c1 = time.perf_counter(), time.process_time()
        self.ppo.update(batch)
        sync_weights(self.collector)
        return w1 - w0, time.perf_counter() - w1, c1 - c0, time.process_time() - c1

    def shutdown(self) -> None:
        self.collector.shutdown()


# -- consistency check ---------------------------------------------------------------------------


def copy_weights(ilrl: IlrlPPO, plain: PlainPPO) -> None:
    # ProbabilisticActor -> TensorDictModule(Sequential(MLP, NormalParamExtractor)); ValueOperator(MLP)
    plain.actor.load_state_dict(ilrl.actor.module[0].module[0].state_dict())
    plain.critic.load_state_dict(ilrl.critic.module.state_dict())


def check_same_work(cfg, num_envs: int, frames: int, seed: int) -> dict[str, float]:
    """ilrl's GAE and loss terms against the plain loop's on one ilrl batch, weights copied over."""
    ilrl = IlrlPPO(cfg, num_envs, frames, seed, iterations=1)
    plain = PlainPPO(cfg, num_envs, frames, seed)
    try:
        copy_weights(ilrl, plain)
        batch = next(ilrl.collected)
    finally:
        ilrl.shutdown()
    # ilrl's [N, T] batch into the plain loop's [T, N] buffers
    plain.buf.update({
        "obs": batch["observation"].transpose(0, 1), "next_obs": batch["next", "observation"].transpose(0, 1),
        "action": batch["action"].transpose(0, 1), "log_prob": batch["action_log_prob"].transpose(0, 1),
        "reward": batch["next", "reward"].squeeze(-1).transpose(0, 1),
        "terminated": batch["next", "terminated"].squeeze(-1).transpose(0, 1),
        "done": batch["next", "done"].squeeze(-1).transpose(0, 1),
    })
    advantage, value_target = plain.advantages()
    with torch.no_grad():
        ilrl.ppo.advantage(batch)
    gaps = {
        "advantage": (advantage - batch["advantage"].squeeze(-1).transpose(0, 1)).abs().max().item(),
        "value_target": (value_target - batch["value_target"].squeeze(-1).transpose(0, 1)).abs().max().item(),
    }
    minibatch = batch.reshape(-1)[: plain.minibatch_size]
    with torch.no_grad():
        torch.manual_seed(123)
        ours = ilrl.ppo.losses(minibatch)
        loc = plain.dist_params(minibatch["observation"])[0]
        torch.manual_seed(123)
        noise = torch.randn((1, *loc.shape)).squeeze(0)  # the entropy draw ClipPPOLoss makes: shape (1, B, A)
        theirs = plain.loss(minibatch["observation"], minibatch["action"], minibatch["action_log_prob"],
                            minibatch["advantage"].squeeze(-1), minibatch["value_target"].squeeze(-1),
                            entropy_noise=noise)
    for name in ("loss_objective", "loss_entropy", "loss_critic"):
        gaps[name] = abs(ours[name].item() - theirs[name].item())
    tolerance = {"advantage": 1e-3, "value_target": 1e-3}
    for name, gap in gaps.items():
        if not gap <= tolerance.get(name, 1e-4):
            raise AssertionError(f"the plain loop's {name} differs from ilrl's by {gap}")
    return gaps


def profile_ilrl(cfg, num_envs: int, frames: int, iterations: int, top: int) -> str:
    ilrl = IlrlPPO(cfg, num_envs, frames, seed=0, iterations=iterations + 1)
    try:
        ilrl.iteration()

        def iterate() -> None:
            for _ in range(iterations):
                ilrl.iteration()

        return cprofile(iterate, top)
    finally:
        ilrl.shutdown()


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="tiny batches, few repeats (smoke test)")
    parser.add_argument("--num-envs", type=int, nargs="+", default=[8])
    parser.add_argument("--frames", type=int, default=None, help="frames per batch (default: the config's)")
    parser.add_argument("--iterations", type=int, default=1, help="PPO iterations per timed chunk")
    parser.add_argument("--repeats", type=int, default=9, help="chunks per row, interleaved across rows")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--config", default=str(RECIPE_CONFIG))
    parser.add_argument("--profile", action="store_true", help="after the table, cProfile ilrl iterations")
    parser.add_argument("--clipppoloss-row", action="store_true",
                        help="also time ilrl with PPOUpdater(direct=False): torchrl's ClipPPOLoss per minibatch")
    parser.add_argument("--compiled-row", action="store_true",
                        help="also time ilrl with ppo.compile=true (a compiled update; context, not the target's row)")
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "ppo_throughput.json"))
    args = parser.parse_args(argv)
    # TorchRL's MC entropy warning (a tanh-Gaussian has no closed form) and the collector's v0.15 note
    warnings.filterwarnings("ignore", category=UserWarning, module="torchrl")
    warnings.filterwarnings("ignore", category=FutureWarning, module="torchrl")
    cfg = recipe_config(Path(args.config))
    frames = args.frames or cfg.frames_per_batch
    if args.quick:
        frames, args.repeats = min(frames, 256), 2
        cfg.ppo.minibatch_size, cfg.ppo.epochs = 64, 2
    for n in args.num_envs:
        if frames % n:
            parser.error(f"frames per batch {frames} is not a multiple of num_envs {n}")
    torch.set_num_threads(args.threads)
    machine = machine_note()

    checks = {n: check_same_work(cfg, n, frames, seed=1) for n in args.num_envs}
    total = args.iterations * (args.repeats + 1)
    rows = []  # (name, num_envs, runner)
    for n in args.num_envs:
        rows.append((ROW_PLAIN, n, PlainPPO(cfg, n, frames, seed=0)))
        rows.append((ROW_ILRL, n, IlrlPPO(cfg, n, frames, seed=0, iterations=total)))
        if args.clipppoloss_row:
            rows.append((ROW_ILRL_CLIPPPOLOSS, n, IlrlPPO(cfg, n, frames, seed=0, iterations=total, direct=False)))
        if args.compiled_row:  # compiled in the warm-up chunk
            rows.append((ROW_ILRL_COMPILED, n, IlrlPPO(cfg, n, frames, seed=0, iterations=total, compile=True)))

    def chunk(runner) -> tuple[float, float, float, float]:
        parts = [runner.iteration() for _ in range(args.iterations)]
        return tuple(sum(p[i] for p in parts) for i in range(4))

    times: list[list[tuple[float, float, float, float]]] = [[] for _ in rows]
    try:
        for *_, runner in rows:  # warm-up: one chunk each
            chunk(runner)
        for repeat in range(args.repeats):
            order = range(len(rows)) if repeat % 2 == 0 else reversed(range(len(rows)))
            for i in order:
                times[i].append(chunk(rows[i][2]))
    finally:
        for *_, runner in rows:
            if isinstance(runner, IlrlPPO):
                runner.shutdown()
    machine["loadavg_end"] = os.getloadavg()

    steps = frames * args.iterations
    results = []
    for (name, n, _), ts in zip(rows, times):
        wall = [c + u for c, u, _, _ in ts]
        cpu = [cc + uc for _, _, cc, uc in ts]
        results.append({
            "row": name, "num_envs": n, "frames_per_batch": frames, "iterations_per_chunk": args.iterations,
            "env_steps_per_s": steps / statistics.median(wall),
            "env_steps_per_s_min": steps / max(wall), "env_steps_per_s_max": steps / min(wall),
            "env_steps_per_cpu_s": steps / statistics.median(cpu),
            "collection_env_steps_per_s": steps / statistics.median(c for c, _, _, _ in ts),
            "collection_env_steps_per_cpu_s": steps / statistics.median(cc for _, _, cc, _ in ts),
            "update_s_per_iteration": statistics.median(u for _, u, _, _ in ts) / args.iterations,
            "update_cpu_s_per_iteration": statistics.median(uc for _, _, _, uc in ts) / args.iterations,
        })
    plain_of = {r["num_envs"]: r for r in results if r["row"] == ROW_PLAIN}
    for r in results:
        p = plain_of[r["num_envs"]]
        r["ratio"] = r["env_steps_per_s"] / p["env_steps_per_s"]
        r["ratio_cpu"] = r["env_steps_per_cpu_s"] / p["env_steps_per_cpu_s"]
        r["collection_ratio_cpu"] = r["collection_env_steps_per_cpu_s"] / p["collection_env_steps_per_cpu_s"]
        r["update_ratio_cpu"] = p["update_cpu_s_per_iteration"] / r["update_cpu_s_per_iteration"]

    minibatches = math.ceil(frames / cfg.ppo.minibatch_size) * cfg.ppo.epochs
    print(f"\n## PPO throughput, gym:{ENV} (collection + GAE + {cfg.ppo.epochs} epochs x "
          f"{math.ceil(frames / cfg.ppo.minibatch_size)} minibatches of {cfg.ppo.minibatch_size})\n")
    print(
        f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
        f"{machine['torchrl']}, tensordict {machine['tensordict']}, gymnasium {gym.__version__}, {args.threads} "
        f"torch thread(s); load average {machine['loadavg_start'][0]:.2f} at start, "
        f"{machine['loadavg_end'][0]:.2f} at end; {args.repeats} interleaved chunks of {args.iterations} "
        f"iteration(s) ({steps} env steps, {minibatches * args.iterations} minibatch updates) per row, medians"
    )
    for n, gaps in checks.items():
        print(f"same work (N={n}, weights copied): largest |difference| "
              + ", ".join(f"{k} {v:.1e}" for k, v in gaps.items()))
    print("\n| row | num_envs | env steps/s (median) | min-max | ratio vs plain | ratio, CPU time "
          "| collection env steps/s (CPU) | update s/iteration (CPU) | collection ratio (CPU) "
          "| update ratio (CPU) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in results:
        print(
            f"| {r['row']} | {r['num_envs']} | {r['env_steps_per_s']:,.0f} | {r['env_steps_per_s_min']:,.0f}-"
            f"{r['env_steps_per_s_max']:,.0f} | {r['ratio']:.2f}x | {r['ratio_cpu']:.2f}x | "
            f"{r['collection_env_steps_per_cpu_s']:,.0f} | {r['update_cpu_s_per_iteration']:.3f} | "
            f"{r['collection_ratio_cpu']:.2f}x | {r['update_ratio_cpu']:.2f}x |"
        )
    ilrl_rows = [r for r in results if r["row"] == ROW_ILRL]
    for r in ilrl_rows:
        verdict = "met" if r["ratio"] >= TARGET else "not met"
        print(f"\ntarget ilrl >= {TARGET}x plain at N={r['num_envs']}: {verdict} "
              f"({r['ratio']:.2f}x wall, {r['ratio_cpu']:.2f}x CPU time)")

    profile = None
    if args.profile:
        profile = profile_ilrl(cfg, args.num_envs[0], frames, iterations=2, top=35)
        print(f"\ncProfile of 2 ilrl PPO iterations at {args.num_envs[0]} envs:\n{profile}")

    report = {
        "benchmark": "ppo_throughput",
        "command": command_line(argv),
        "config": vars(args),
        "recipe": {"frames_per_batch": frames, **{k: OmegaConf.to_container(cfg[k]) for k in ("policy", "critic",
                                                                                              "ppo")}},
        "machine": {**machine, "gymnasium": gym.__version__},
        "same_work_gaps": {str(n): g for n, g in checks.items()},
        "rows": results,
        "profile": profile,
    }
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
