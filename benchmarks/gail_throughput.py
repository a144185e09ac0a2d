"""GAIL-PPO throughput on gym:HalfCheetah-v5 (env steps/s per round: collection + discriminator
updates + reward rewrite + GAE + PPO epochs): ilrl's GAIL recipe beside ilrl's plain PPO (the
discriminator's overhead) and beside HumanCompatibleAI/imitation's GAIL, plus the discriminator
update with gradient penalty against a plain PyTorch loop, all measured side by side in one run.

Sizes are imitation's (its GAIL settings, matched), put over
``recipes/gail/config.yaml`` (read, never changed) for everything else: 4 envs x 1024 steps per
round (``frames_per_batch`` 4096), PPO minibatch 64, 5 epochs, 8 discriminator updates per round
on 1024 expert + 1024 policy transitions each (``demo_batch_size`` 1024: the default of imitation's
``train_adversarial`` script and of its GAIL documentation example; imitation's class itself has no
default), the 10 first trajectories of the zoo expert's demonstrations (10,000 transitions). The
recipe's networks: 64x64 tanh tanh-Gaussian policy, 64x64 tanh critic, 64x64 tanh D(s, a), the
logistic loss without gradient penalty (the recipe's default, and imitation's GAIL has none), the
GAIL reward softplus(logit), PPO gamma 0.99, lambda 0.95, clip 0.2, entropy 0.01, critic 0.5, lr
3e-4, gradient norm 0.5. Rows:

- ilrl GAIL-PPO: ``recipes/gail/gail_ppo.py``'s objects (``ImitationSetup.from_config``,
  ``build_discriminator``, ``DiscriminatorLoss``, ``DiscriminatorReward``, ``build_actor`` /
  ``build_value``, ``PPOUpdater.from_config``, Adam, ``DiscriminatorTrainer``, ``build_collector`` +
  ``batches``); one round is the body of the recipe's loop: ``next(batch)``, ``discriminator.observe(batch)``, 8 x
  ``discriminator.step()``, ``reward(batch)``, ``ppo.update(batch)``, ``sync_weights`` (its
  logging and evaluation left out, as ``ppo_throughput.py`` leaves out the PPO recipe's).
- ilrl GAIL-PPO, ppo.compile=true: the same recipe objects with ``ppo.compile=true``: each PPO
  minibatch step is one ``torch.compile``'d function (``ilrl.fast.compiled``), compiled during
  the warm-up chunk (``--no-compiled`` skips the row).
- ilrl PPO: ``ppo_throughput.py``'s ilrl row (``build_env``, ``build_actor`` / ``build_value``,
  ``PPOUpdater.from_config``, ``build_collector``) with the same sizes and the env's reward; row 1
  / row 2 is what the discriminator costs.
- imitation GAIL: ``imitation.algorithms.adversarial.gail.GAIL`` 1.0.1 with SB3 ``PPO``
  (``n_steps`` 1024, 4 envs in a ``DummyVecEnv``, ``batch_size`` 64, ``n_epochs`` 5, 64x64 tanh
  ``MlpPolicy``, the same PPO coefficients), ``n_disc_updates_per_round`` 8, its default reward net
  (``BasicRewardNet``, 32x32 ReLU on (s, a)), the same expert transitions; run by
  ``benchmarks/imitation_gail.py --serve`` inside ``benchmarks/.venv-imitation`` (skipped with a
  note when that venv is missing or its worker fails). imitation pins gymnasium 0.29, which has
  HalfCheetah-v4, not v5: the worker says which it ran (the same MJCF model and 17-d / 6-d spaces;
  each side's raw ``env.step`` CPU time is printed).

Discriminator update (one Adam step on a fixed pair of 256 expert and 256 policy transitions,
HalfCheetah's shapes, the recipe's 64x64 tanh D(s, a)), ``loss="logistic"``,
``gradient_penalty=10``, ``gp_mode="interpolate"``:

- plain PyTorch: ``dac_throughput.py``'s ``PlainDiscriminator`` (an ``nn.Sequential`` MLP, the
  logistic loss as softplus of the logits, the per-sample gradient penalty at interpolates with
  target norm 1, expert, policy and interpolated rows in one forward pass, Adam). The baseline.
- ilrl: ``build_discriminator`` + ``DiscriminatorLoss`` + ``optimizer_step`` (what
  ``DiscriminatorTrainer.step`` runs after sampling), with its detached diagnostics (accuracies,
  logit means, gradient norm): the step the training loop logs, the last of each round's.
- ilrl without diagnostics: the same with ``DiscriminatorLoss(diagnostics=False)``, the loop's
  other steps (7 of 8 per round here). "a round's steps" weighs the two rows 7 : 1 in time.
- torchrl: ``torchrl.objectives.GAILLoss(use_grad_penalty=True, gp_lambda=10)`` on the same MLP
  followed by a sigmoid (it applies BCE to probabilities and draws the interpolation per element:
  not the same math, a context row).
Before timing, the plain loop's loss (with penalty) is checked against ilrl's on copied weights
under one seed (printed as |difference|).

Every row is timed in chunks (``--rounds`` rounds, or ``--disc-updates`` discriminator steps); the
repeats interleave all rows (the order rotates each repeat), after one warm-up chunk each; the
tables report medians. Each chunk also records its process's CPU time (``time.process_time``; the
imitation worker reports its own), whose ratio moves less when other jobs preempt the benchmark.
ilrl's targets: GAIL-PPO >= 2x imitation's env steps/s (checked for the eager recipe and
for ``ppo.compile=true``), and ilrl's discriminator step >= 0.9x the plain loop's.

    python benchmarks/gail_throughput.py                    # ~2-3 min; markdown tables + JSON
    python benchmarks/gail_throughput.py --quick --no-imitation   # smoke test, ~20 s
    python benchmarks/gail_throughput.py --profile          # then cProfile one ilrl GAIL round and D steps
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import tempfile
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from bc_throughput import ImitationWorker
from dac_throughput import PlainDiscriminator
from gym_worker_common import raw_step_cpu_us
from omegaconf import OmegaConf
from ppo_throughput import IlrlPPO
from reporting import command_line, cprofile, machine_note, timed, write_report
from tensordict import TensorDict
from tensordict.nn import TensorDictModule, TensorDictSequential
from torch import nn

from ilrl.builders import build_actor, build_collector, build_demonstrations, build_discriminator, build_value
from ilrl.collectors.backends import batches, collector_options, sync_weights
from ilrl.imitation.adversarial import DiscriminatorTrainer, ImitationSetup
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.training import optimizer_step
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.ppo import PPOUpdater

ENV = "gym:HalfCheetah-v5"
REPO = Path(__file__).resolve().parents[1]
RECIPE_CONFIG = REPO / "recipes" / "gail" / "config.yaml"
IMITATION_PYTHON = REPO / "benchmarks" / ".venv-imitation" / "bin" / "python"
# imitation's sizes (its GAIL settings, matched); demo_batch_size: its train_adversarial default
SIZES = {"num_envs": 4, "steps_per_env": 1024, "minibatch_size": 64, "epochs": 5, "disc_updates": 8,
         "disc_batch_size": 1024, "n_trajectories": 10}
QUICK_SIZES = {"num_envs": 4, "steps_per_env": 64, "minibatch_size": 64, "epochs": 2, "disc_updates": 2,
               "disc_batch_size": 64, "n_trajectories": 10}
DISC_BATCH = 256  # the discriminator-update rows: expert and policy transitions each
GP = {"loss": "logistic", "gradient_penalty": 10.0, "gp_target": 1.0, "gp_mode": "interpolate"}
ROW_GAIL = "ilrl GAIL-PPO (recipe's objects)"
ROW_PPO = "ilrl PPO (no discriminator)"
ROW_GAIL_COMPILED = "ilrl GAIL-PPO, ppo.compile=true"
ROW_IMITATION = "imitation GAIL (SB3 PPO)"
ROW_D_PLAIN = "plain PyTorch discriminator step"
ROW_D_ILRL = "ilrl DiscriminatorLoss + optimizer_step"
ROW_D_ILRL_LEAN = "ilrl DiscriminatorLoss(diagnostics=False) + optimizer_step"
ROW_D_TORCHRL = "torchrl GAILLoss (sigmoid + BCE, per-element GP)"
TARGET_VS_IMITATION = 2.0
TARGET_DISC = 0.9


def recipe_config(path: Path, sizes: dict):
    """The GAIL recipe's config with imitation's sizes over it, on HalfCheetah-v5."""
    cfg = OmegaConf.load(path)
    cfg = OmegaConf.merge(cfg, {
        "env": ENV,
        "demos": {"path": None, "n_trajectories": sizes["n_trajectories"], "n_transitions": None},
        "num_envs": sizes["num_envs"],
        "frames_per_batch": sizes["num_envs"] * sizes["steps_per_env"],
        # eager: the recipe's default ppo.compile=auto compiles where it can; the compiled row sets true
        "ppo": {"epochs": sizes["epochs"], "minibatch_size": sizes["minibatch_size"], "compile": False},
        "discriminator_optim": {"updates_per_iteration": sizes["disc_updates"],
                                "batch_size": sizes["disc_batch_size"]},
    })
    if collector_options(cfg.get("collector")).get("backend", "direct") != "direct":
        raise SystemExit(f"{path}: the benchmark times the direct (single-process) collector only")
    if collector_options(cfg.get("collector")).get("rewards_on", "learner") != "learner":
        raise SystemExit(f"{path}: the benchmark times rewards computed on the learner (the default)")
    if cfg.discriminator_optim.get("policy_buffer_size", 0) or cfg.bc_warm_start.updates:
        raise SystemExit(f"{path}: the benchmark times no policy replay buffer and no BC warm start")
    return cfg


# -- ilrl GAIL-PPO, wired as recipes/gail/gail_ppo.py -----------------------------------------------


class IlrlGAIL:
    """The recipe's objects and its loop's body; ``iteration()`` returns each part's
    (wall, CPU) seconds."""

    def __init__(self, cfg, iterations: int):
        torch.manual_seed(cfg.seed)
        # recipes/gail/gail_ppo.py: train()
        self.setup = setup = ImitationSetup.from_config(cfg)
        self.discriminator = build_discriminator(cfg.discriminator, setup.env)
        loss = DiscriminatorLoss(self.discriminator, **cfg.discriminator_loss)
        self.reward = DiscriminatorReward(self.discriminator, reward=cfg.reward.form, clip=cfg.reward.clip,
                                          env_reward_coef=cfg.reward.get("env_coef", 0.0))
        self.actor, critic = build_actor(cfg.policy, setup.env), build_value(cfg.critic, setup.env)
        self.ppo = PPOUpdater.from_config(self.actor, critic, cfg.ppo, total_updates=iterations)
        optimizer = torch.optim.Adam(loss.parameters(), lr=cfg.discriminator_optim.lr)
        self.trainer = DiscriminatorTrainer(loss, optimizer, setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                                            policy_buffer_size=cfg.discriminator_optim.get("policy_buffer_size", 0),
                                            policy_keys=list(self.discriminator.in_keys))
        self.updates = cfg.discriminator_optim.updates_per_iteration
        self.collector = build_collector(setup.env, self.actor, frames_per_batch=cfg.frames_per_batch,
                                         options=cfg.get("collector"), seed=cfg.seed)
        self.collected = batches(self.collector)
        # GAE, which PPOUpdater.update runs first, timed on its own (the update's part is the rest)
        self.gae = [0.0, 0.0]
        self.ppo.advantage = TimedCall(self.ppo.advantage, self.gae)

    def iteration(self) -> dict[str, tuple[float, float]]:
        marks = [(time.perf_counter(), time.process_time())]
        batch = next(self.collected)
        marks.append((time.perf_counter(), time.process_time()))
        self.trainer.observe(batch)
        for update in range(self.updates):  # as the recipe: the last step's diagnostics are logged
            self.trainer.step(diagnostics=update == self.updates - 1)
        marks.append((time.perf_counter(), time.process_time()))
        self.reward(batch)
        marks.append((time.perf_counter(), time.process_time()))
        self.gae[:] = [0.0, 0.0]
        self.ppo.update(batch)
        sync_weights(self.collector)
        marks.append((time.perf_counter(), time.process_time()))
        names = ("collection", "discriminator", "reward", "ppo_update")
        parts = {name: (b[0] - a[0], b[1] - a[1]) for name, a, b in zip(names, marks[:-1], marks[1:])}
        update_wall, update_cpu = parts["ppo_update"]
        parts["ppo_update"] = (update_wall - self.gae[0], update_cpu - self.gae[1])  # the epochs
        parts["gae"] = tuple(self.gae)
        return parts

    def shutdown(self) -> None:
        self.collector.shutdown()


class TimedCall:
    """``function`` that adds each call's (wall, CPU) seconds to ``total``."""

    def __init__(self, function: Callable, total: list[float]):
        self.function, self.total = function, total

    def __call__(self, *args, **kwargs):
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            return self.function(*args, **kwargs)
        finally:
            self.total[0] += time.perf_counter() - wall
            self.total[1] += time.process_time() - cpu


def ppo_parts(ilrl: IlrlPPO, gae: list[float]) -> dict[str, tuple[float, float]]:
    """One round of the PPO row, its GAE (``ilrl.ppo.advantage`` a :class:`TimedCall` adding to
    ``gae``) apart from the update's epochs."""
    gae[:] = [0.0, 0.0]
    collect_wall, update_wall, collect_cpu, update_cpu = ilrl.iteration()
    return {"collection": (collect_wall, collect_cpu), "gae": tuple(gae),
            "ppo_update": (update_wall - gae[0], update_cpu - gae[1])}


def round_chunk(iteration: Callable[[], dict]) -> Callable[[int], tuple[float, float, dict]]:
    """A chunk function for round rows: n rounds; (wall s, CPU s, per part (wall s, CPU s))."""

    def chunk(n: int) -> tuple[float, float, dict]:
        parts: dict[str, list[float]] = {}
        for _ in range(n):
            for name, (wall, cpu) in iteration().items():
                total = parts.setdefault(name, [0.0, 0.0])
                total[0] += wall
                total[1] += cpu
        return sum(w for w, _ in parts.values()), sum(c for _, c in parts.values()), parts

    return chunk


# -- imitation's GAIL, in its own venv -----------------------------------------------------------


class ImitationGAILWorker(ImitationWorker):
    """benchmarks/imitation_gail.py --serve in benchmarks/.venv-imitation: ``chunk(n)`` runs n rounds
    there; its stderr goes to a file, whose tail a failure's note quotes."""

    def __init__(self, python: Path, demos: Path, sizes: dict, seed: int):
        cmd = [str(python), str(REPO / "benchmarks" / "imitation_gail.py"), "--serve", "--demos", str(demos),
               "--num-envs", str(sizes["num_envs"]), "--n-steps", str(sizes["steps_per_env"]),
               "--batch-size", str(sizes["minibatch_size"]), "--n-epochs", str(sizes["epochs"]),
               "--disc-updates", str(sizes["disc_updates"]), "--demo-batch-size", str(sizes["disc_batch_size"]),
               "--seed", str(seed)]
        env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        env.pop("PYTHONPATH", None)
        self.stderr = tempfile.TemporaryFile(mode="w+")
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.stderr,
                                     text=True, env=env, cwd=REPO)
        self.info = None

    def stderr_tail(self, lines: int = 3) -> str:
        self.stderr.seek(0)
        text = [line for line in self.stderr.read().splitlines() if line.strip() and "settotalmass" not in line]
        return " | ".join(text[-lines:])

    def chunk(self, n_rounds: int) -> tuple[float, float, dict]:
        self.proc.stdin.write(f"run {n_rounds}\n")
        self.proc.stdin.flush()
        reply = self._read()
        return reply["seconds"], reply["cpu_seconds"], reply["parts"]


def write_demos_npz(cfg, path: Path) -> int:
    """The recipe's demonstrations (the zoo expert's, 10 trajectories) as the worker's .npz."""
    demos = build_demonstrations(cfg.env, cfg.demos)[:]
    np.savez(path, obs=demos["observation"].numpy(), acts=demos["action"].numpy(),
             next_obs=demos["next", "observation"].numpy(), dones=demos["next", "done"].reshape(-1).numpy())
    return demos.shape[0]


# -- the discriminator update --------------------------------------------------------------------


def fixed_pair(expert: TensorDict, obs_dim: int, act_dim: int, n: int, seed: int = 0) -> TensorDict:
    """``n`` expert transitions (the demonstrations' first rows after a fixed shuffle) and ``n``
    policy-like ones (Gaussian observations, uniform actions)."""
    gen = torch.Generator().manual_seed(seed)
    rows = expert[torch.randperm(expert.shape[0], generator=gen)[:n]]
    policy = TensorDict({"observation": torch.randn(n, obs_dim, generator=gen),
                         "action": torch.rand(n, act_dim, generator=gen) * 2 - 1}, [n])
    return TensorDict({"expert": rows.select("observation", "action").clone(), "policy": policy}, [])


def discriminator_rows(cfg, env, pair: TensorDict, with_torchrl: bool) -> tuple[list, float]:
    """(name, step) for each discriminator-update row, and the plain loop's |loss difference| to ilrl's."""
    gp_cfg = OmegaConf.merge(cfg, {"discriminator_loss": GP})
    obs_dim, act_dim = pair["expert", "observation"].shape[-1], pair["expert", "action"].shape[-1]
    e_obs, e_act = pair["expert", "observation"], pair["expert", "action"]
    p_obs, p_act = pair["policy", "observation"], pair["policy", "action"]

    def ilrl_loss(seed: int = 0):
        torch.manual_seed(seed)
        disc = build_discriminator(gp_cfg.discriminator, env)
        return disc, DiscriminatorLoss(disc, **gp_cfg.discriminator_loss)

    # the same loss on copied weights, one seed for the interpolation coefficients
    disc, loss = ilrl_loss(1)
    plain = PlainDiscriminator(obs_dim, act_dim, gp_cfg, seed=2)
    plain.net.load_state_dict(disc.module.mlp.state_dict())
    torch.manual_seed(321)
    out = loss(pair)
    ours = (out["loss_discriminator"] + out["loss_gradient_penalty"]).item()
    torch.manual_seed(321)
    theirs = plain.loss(e_obs, e_act, p_obs, p_act).item()
    gap = abs(ours - theirs)
    if not gap <= 1e-4 * max(1.0, abs(theirs)):
        raise AssertionError(f"the plain loop's discriminator loss {theirs} differs from ilrl's {ours}")

    plain = PlainDiscriminator(obs_dim, act_dim, gp_cfg, seed=0)
    _, loss = ilrl_loss(0)
    optimizer = torch.optim.Adam(loss.parameters(), lr=gp_cfg.discriminator_optim.lr)
    _, lean_loss = ilrl_loss(0)
    lean_loss.diagnostics = False
    lean_optimizer = torch.optim.Adam(lean_loss.parameters(), lr=gp_cfg.discriminator_optim.lr)
    rows = [
        (ROW_D_PLAIN, lambda: plain.step(e_obs, e_act, p_obs, p_act)),
        (ROW_D_ILRL, lambda: optimizer_step(loss(pair), optimizer)),
        (ROW_D_ILRL_LEAN, lambda: optimizer_step(lean_loss(pair), lean_optimizer)),
    ]
    if with_torchrl:
        from torchrl.objectives import GAILLoss

        torch.manual_seed(0)
        probability = TensorDictSequential(build_discriminator(gp_cfg.discriminator, env),
                                           TensorDictModule(nn.Sigmoid(), in_keys=["logits"], out_keys=["d_logits"]))
        gail_loss = GAILLoss(probability, use_grad_penalty=True, gp_lambda=GP["gradient_penalty"])
        gail_optimizer = torch.optim.Adam(gail_loss.parameters(), lr=gp_cfg.discriminator_optim.lr)
        gail_batch = TensorDict({"observation": e_obs, "action": e_act, "collector_observation": p_obs,
                                 "collector_action": p_act}, [e_obs.shape[0]])

        def torchrl_step() -> None:
            total = gail_loss(gail_batch)["loss"]
            gail_optimizer.zero_grad(set_to_none=True)
            total.backward()
            gail_optimizer.step()

        rows.append((ROW_D_TORCHRL, torchrl_step))
    return rows, gap


def profile_ilrl(cfg, pair: TensorDict, env, top: int) -> str:
    gail = IlrlGAIL(cfg, iterations=3)
    try:
        gail.iteration()
        rows, _ = discriminator_rows(cfg, env, pair, with_torchrl=False)
        ilrl_step = dict(rows)[ROW_D_ILRL]

        def run() -> None:
            gail.iteration()
            for _ in range(100):
                ilrl_step()

        return cprofile(run, top)
    finally:
        gail.shutdown()


def fmt(ratio: float | None) -> str:
    return "-" if ratio is None else f"{ratio:.2f}x"


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="tiny rounds, few repeats (smoke test)")
    parser.add_argument("--rounds", type=int, default=1, help="GAIL / PPO rounds per timed chunk")
    parser.add_argument("--disc-updates", type=int, default=200, help="discriminator steps per timed chunk")
    parser.add_argument("--repeats", type=int, default=7, help="chunks per row, interleaved across rows")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--config", default=str(RECIPE_CONFIG))
    parser.add_argument("--no-imitation", action="store_true", help="skip the imitation row")
    parser.add_argument("--no-torchrl", action="store_true", help="skip torchrl's GAILLoss row")
    parser.add_argument("--no-compiled", action="store_true", help="skip the compiled GAIL row")
    parser.add_argument("--imitation-python", default=str(IMITATION_PYTHON))
    parser.add_argument("--profile", action="store_true", help="after the tables, cProfile an ilrl GAIL round")
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "gail_throughput.json"))
    args = parser.parse_args(argv)
    # TorchRL's MC entropy warning (a tanh-Gaussian has no closed form), the collector's v0.15 note
    warnings.filterwarnings("ignore", category=UserWarning, module="torchrl")
    warnings.filterwarnings("ignore", category=FutureWarning, module="torchrl")
    sizes = dict(SIZES)
    if args.quick:
        sizes = dict(QUICK_SIZES)
        args.repeats, args.rounds, args.disc_updates = 2, 1, 3
    torch.set_num_threads(args.threads)
    machine = machine_note(gymnasium=gym.__version__)
    cfg = recipe_config(Path(args.config), sizes)
    frames = cfg.frames_per_batch

    notes: list[str] = []
    workdir = tempfile.TemporaryDirectory(prefix="gail_throughput_")
    demos_path = Path(workdir.name) / "demos.npz"
    n_demos = write_demos_npz(cfg, demos_path)
    worker = None
    imitation_python = Path(args.imitation_python)
    if args.no_imitation:
        notes.append("imitation row skipped (--no-imitation)")
    elif not imitation_python.exists():
        notes.append(f"imitation row skipped: {imitation_python} not found (run benchmarks/setup_imitation_venv.sh)")
    else:  # the worker imports and builds while we build the rest
        worker = ImitationGAILWorker(imitation_python, demos_path, sizes, seed=cfg.seed)

    total = args.rounds * (args.repeats + 1)
    gail = IlrlGAIL(cfg, iterations=total)
    ppo = IlrlPPO(cfg, cfg.num_envs, frames, seed=cfg.seed, iterations=total)
    ppo_gae = [0.0, 0.0]
    ppo.ppo.advantage = TimedCall(ppo.ppo.advantage, ppo_gae)
    # the same recipe with its PPO minibatch steps compiled (compiled in the warm-up chunk)
    compiled = None if args.no_compiled else IlrlGAIL(OmegaConf.merge(cfg, {"ppo": {"compile": True}}), iterations=total)
    pair = fixed_pair(gail.setup.expert, gail.setup.env.observation_spec["observation"].shape[-1],
                      gail.setup.env.action_spec_unbatched.shape[-1], DISC_BATCH)
    disc_rows, loss_gap = discriminator_rows(cfg, gail.setup.env, pair, with_torchrl=not args.no_torchrl)
    # (name, kind, chunk function: n -> (wall s, CPU s, parts)); rounds rows chunk args.rounds rounds
    rows: list[tuple[str, str, Callable]] = [
        (ROW_GAIL, "round", round_chunk(gail.iteration)),
        (ROW_PPO, "round", round_chunk(lambda: ppo_parts(ppo, ppo_gae))),
        *([(ROW_GAIL_COMPILED, "round", round_chunk(compiled.iteration))] if compiled is not None else []),
    ]
    imitation_info = None
    if worker is not None:
        try:
            imitation_info = worker.wait_ready()
            rows.append((ROW_IMITATION, "round", worker.chunk))
            if imitation_info.get("env_unavailable"):
                notes.append(f"imitation ran {imitation_info['env_id']}: " + "; ".join(imitation_info["env_unavailable"]))
        except RuntimeError as err:
            notes.append(f"imitation row skipped: {err} {worker.stderr_tail()}".strip())
            worker.close()
            worker = None
    for name, step in disc_rows:
        chunk = timed(step)
        rows.append((name, "disc", lambda n, chunk=chunk: (*chunk(n), {})))
    size_of = {"round": args.rounds, "disc": args.disc_updates}

    times: dict[str, list[tuple[float, float, dict]]] = {name: [] for name, *_ in rows}
    try:
        for _, kind, chunk in rows:  # warm-up: one chunk each
            chunk(size_of[kind])
        for repeat in range(args.repeats):
            shift = repeat % len(rows)
            for name, kind, chunk in rows[shift:] + rows[:shift]:
                times[name].append(chunk(size_of[kind]))
    finally:
        gail.shutdown()
        ppo.shutdown()
        if compiled is not None:
            compiled.shutdown()
        if worker is not None:
            worker.close()
    machine["loadavg_end"] = os.getloadavg()
    env_step_us = raw_step_cpu_us(ENV.removeprefix("gym:"))  # as imitation_gail.py measures v4's

    results = []
    for name, kind, _ in rows:
        ts = times[name]
        work = frames * args.rounds if kind == "round" else args.disc_updates
        if name == ROW_IMITATION:
            work = imitation_info["gen_train_timesteps"] * args.rounds
        wall, cpu = [w for w, _, _ in ts], [c for _, c, _ in ts]
        r = {"row": name, "kind": kind, "work_per_chunk": work,
             "per_s": work / statistics.median(wall), "per_s_min": work / max(wall), "per_s_max": work / min(wall),
             "per_cpu_s": work / statistics.median(cpu)}
        if kind == "round":
            part_names = sorted({p for _, _, parts in ts for p in parts})
            r["part_cpu_s_per_round"] = {p: statistics.median(parts.get(p, [0, 0])[1] for _, _, parts in ts)
                                         / args.rounds for p in part_names}
        results.append(r)
    by_name = {r["row"]: r for r in results}
    pairs = {
        "gail_vs_ppo": (ROW_GAIL, ROW_PPO),
        "gail_vs_imitation": (ROW_GAIL, ROW_IMITATION),
        "gail_compiled_vs_imitation": (ROW_GAIL_COMPILED, ROW_IMITATION),
        "gail_compiled_vs_gail": (ROW_GAIL_COMPILED, ROW_GAIL),
        "ppo_vs_imitation": (ROW_PPO, ROW_IMITATION),
        "disc_ilrl_vs_plain": (ROW_D_ILRL, ROW_D_PLAIN),
        "disc_ilrl_lean_vs_plain": (ROW_D_ILRL_LEAN, ROW_D_PLAIN),
        "disc_torchrl_vs_plain": (ROW_D_TORCHRL, ROW_D_PLAIN),
    }
    ratios = {key: {"wall": by_name[a]["per_s"] / by_name[b]["per_s"],
                    "cpu": by_name[a]["per_cpu_s"] / by_name[b]["per_cpu_s"]}
              for key, (a, b) in pairs.items() if a in by_name and b in by_name}
    base_of = {"round": ROW_IMITATION if ROW_IMITATION in by_name else ROW_PPO, "disc": ROW_D_PLAIN}
    for r in results:
        base = by_name[base_of[r["kind"]]]
        r["ratio_vs"] = base["row"]
        r["ratio"] = r["per_s"] / base["per_s"]
        r["ratio_cpu"] = r["per_cpu_s"] / base["per_cpu_s"]

    print(f"\n## GAIL-PPO throughput, {ENV} ({cfg.num_envs} envs x {frames // cfg.num_envs} steps per round, "
          f"PPO {cfg.ppo.epochs} epochs of minibatch {cfg.ppo.minibatch_size}, "
          f"{cfg.discriminator_optim.updates_per_iteration} discriminator updates of "
          f"{cfg.discriminator_optim.batch_size} + {cfg.discriminator_optim.batch_size} per round, "
          f"{n_demos} expert transitions)\n")
    print(f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
          f"{machine['torchrl']}, tensordict {machine['tensordict']}, gymnasium {gym.__version__}, {args.threads} "
          f"torch thread(s); load average {machine['loadavg_start'][0]:.2f} at start, "
          f"{machine['loadavg_end'][0]:.2f} at end; {args.repeats} interleaved chunks per row ({args.rounds} "
          f"round(s) or {args.disc_updates} discriminator steps each), medians")
    if imitation_info is not None:
        v = imitation_info["versions"]
        print(f"imitation {v['imitation']}, stable-baselines3 {v['stable_baselines3']}, gymnasium {v['gymnasium']}, "
              f"torch {v['torch']} on {imitation_info['env_id']}; raw env.step CPU: {imitation_info['raw_step_cpu_us']:.0f} "
              f"us there, {env_step_us:.0f} us for {ENV.removeprefix('gym:')} here")
    round_base = base_of["round"]
    print(f"\n| row | env steps/s (median) | min-max | env steps/CPU s | ratio vs {round_base} | ratio, CPU time "
          "| collection CPU s/round | discriminator CPU s/round | reward rewrite CPU s/round | GAE CPU s/round "
          "| PPO epochs CPU s/round |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in results:
        if r["kind"] != "round":
            continue
        parts = r["part_cpu_s_per_round"]
        cells = [f"{parts[p]:.3f}" if p in parts else "-" for p in ("collection", "discriminator", "reward", "gae", "ppo_update")]
        print(f"| {r['row']} | {r['per_s']:,.0f} | {r['per_s_min']:,.0f}-{r['per_s_max']:,.0f} | {r['per_cpu_s']:,.0f} "
              f"| {fmt(r['ratio'])} | {fmt(r['ratio_cpu'])} | " + " | ".join(cells) + " |")
    print(f"\nDiscriminator update, batch {DISC_BATCH} + {DISC_BATCH}, logistic loss, interpolated gradient penalty "
          f"{GP['gradient_penalty']:g}, Adam; plain loop's loss equals ilrl's on copied weights (|difference| = "
          f"{loss_gap:.1e})\n")
    print("| row | updates/s (median) | min-max | CPU us/update | ratio vs plain | ratio, CPU time |")
    print("|---|---:|---:|---:|---:|---:|")
    for r in results:
        if r["kind"] == "disc":
            print(f"| {r['row']} | {r['per_s']:,.0f} | {r['per_s_min']:,.0f}-{r['per_s_max']:,.0f} | "
                  f"{1e6 / r['per_cpu_s']:,.0f} | {fmt(r['ratio'])} | {fmt(r['ratio_cpu'])} |")
    print()
    n_disc = cfg.discriminator_optim.updates_per_iteration
    if "disc_ilrl_lean_vs_plain" in ratios:
        # a round's discriminator steps as the loop runs them: all but the last without diagnostics
        ratios["disc_ilrl_round_vs_plain"] = {
            m: n_disc / ((n_disc - 1) / ratios["disc_ilrl_lean_vs_plain"][m] + 1 / ratios["disc_ilrl_vs_plain"][m])
            for m in ("wall", "cpu")}
    for key, value in ratios.items():
        print(f"- {key}: {value['wall']:.2f}x (CPU time: {value['cpu']:.2f}x)"
              + (f"; {n_disc - 1} of {n_disc} steps without diagnostics" if key == "disc_ilrl_round_vs_plain" else ""))
    targets = {}
    for key in ("gail_vs_imitation", "gail_compiled_vs_imitation"):  # the recipe eager, and with ppo.compile=true
        if key in ratios:
            targets[key] = {"target": TARGET_VS_IMITATION, **ratios[key]}
    for key in ("disc_ilrl_vs_plain", "disc_ilrl_round_vs_plain"):
        if key in ratios:
            targets[key] = {"target": TARGET_DISC, **ratios[key]}
    for key, t in targets.items():
        t["met_wall"], t["met_cpu"] = t["wall"] >= t["target"], t["cpu"] >= t["target"]
        verdict = "met" if t["met_wall"] and t["met_cpu"] else ("not met" if not (t["met_wall"] or t["met_cpu"])
                                                               else "met on one measure only")
        print(f"- target {key} >= {t['target']}x: {verdict} ({t['wall']:.2f}x wall, {t['cpu']:.2f}x CPU time)")
    if ROW_IMITATION in by_name:
        notes.append("imitation's GAE (SB3's compute_returns_and_advantage) runs inside its collection")
    for note in notes:
        print(f"- note: {note}")

    profile = None
    if args.profile:
        profile = profile_ilrl(cfg, pair, gail.setup.env, top=35)
        print(f"\ncProfile of one ilrl GAIL-PPO round, then 100 discriminator steps with gradient penalty:\n{profile}")

    report = {
        "benchmark": "gail_throughput",
        "command": command_line(argv),
        "config": vars(args),
        "sizes": sizes,
        "recipe": {"frames_per_batch": frames, "n_demo_transitions": n_demos,
                   **{k: OmegaConf.to_container(cfg[k]) for k in ("policy", "critic", "ppo", "discriminator",
                                                                  "discriminator_loss", "discriminator_optim",
                                                                  "reward")}},
        "machine": {**machine, "raw_env_step_cpu_us": env_step_us},
        "imitation": imitation_info,
        "loss_gap_plain_vs_ilrl": loss_gap,
        "rows": results,
        "ratios": ratios,
        "targets": targets,
        "notes": notes,
        "profile": profile,
    }
    workdir.cleanup()
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
