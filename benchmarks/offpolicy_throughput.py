"""Update throughput (updates/s) of the off-policy imitation recipes, side by side in one run, as a
ratio against DAC's: each row is one update as its recipe wires it, on pre-filled buffers of
random transitions with HalfCheetah's shapes (obs dim 17, action dim 6; the absorbing indicator
appended where the recipe's ``absorbing: true`` does), with the sizes and optimiser settings of the
recipe's own config (read, never changed):

- DAC-SAC (``recipes/dac/dac_sac.py``, the baseline): a discriminator step on an expert and an agent
  sample, then a SAC update on an agent batch rewarded by the discriminator at sample time
  (``benchmarks/dac_throughput.py``'s ``IlrlDAC``, the same wiring).
- SQIL-SAC (``recipes/sqil/sqil_sac.py``): a SAC update on a balanced batch, expert rows rewarded
  1 and agent rows 0 (``ilrl.imitation.sqil_sampler``).
- PWIL-SAC (``recipes/pwil/pwil_sac.py``): a SAC update on stored rewards (PWIL rewards each step
  as it is collected; that per-step cost is the second table, env steps/s of ``PWILReward``).
- IQ-Learn (continuous, ``recipes/iq_learn/iq_learn_sac.py``): one step of
  ``ContinuousIQLearnLoss`` on an expert and an agent batch, the critic's and the actor's Adams;
  a context row runs the loss's stock path (``direct=False``).
- ValueDICE online (``recipes/valuedice/valuedice.py online=true``): one step of
  ``ValueDICELoss``, one backward, ν's and the actor's Adams.

Every row is timed in chunks of ``--updates`` updates; the repeats interleave the rows (the order
rotates each repeat), the table reports the median chunk, and the ratios divide by DAC's rate in
the same run; the CPU-time ratio (``time.process_time``) moves less on a shared machine.

    python benchmarks/offpolicy_throughput.py           # ~2 min; markdown table + JSON
    python benchmarks/offpolicy_throughput.py --quick   # smoke test, a few seconds
"""

from __future__ import annotations

import argparse
import logging
import os
import statistics
import warnings
from pathlib import Path

import torch
from dac_throughput import IlrlDAC, random_transitions
from omegaconf import OmegaConf
from reporting import command_line, interleaved, machine_note, timed, write_report
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import build_actor, build_env, build_optimizer, build_state_action_value
from ilrl.data.replay import stored_sample
from ilrl.envs.transforms import AbsorbingStateTransform
from ilrl.imitation import sqil_sampler
from ilrl.objectives import ContinuousIQLearnLoss, ValueDICELoss
from ilrl.objectives.training import optimizer_step
from ilrl.rewards import PWILReward
from ilrl.rl import SACUpdater

REPO = Path(__file__).resolve().parents[1]
RECIPES = REPO / "recipes"
ENV_ID, OBS_DIM, ACT_DIM = "gym:HalfCheetah-v5", 17, 6


def config(path: Path):
    return OmegaConf.load(path)


def env_spec(absorbing: bool):
    env = build_env(ENV_ID, num_envs=1, seed=0)
    if absorbing:
        env.append_transform(AbsorbingStateTransform())
    return env


def buffer_of(rows: TensorDict, batch_size: int | None = None) -> TensorDictReplayBuffer:
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(rows.shape[0]), batch_size=batch_size)
    buffer.extend(rows)
    return buffer


class SACOnBatches:
    """SQIL's or PWIL's update: ``SACUpdater.from_config`` on the recipe's networks, one SAC
    update on ``sample()``."""

    def __init__(self, cfg, env, sample):
        self.actor = build_actor(cfg.policy, env)
        self.qvalue = build_state_action_value(cfg.critic, env, absorbing=bool(cfg.get("absorbing", False)))
        self.sac = SACUpdater.from_config(self.actor, self.qvalue, cfg.sac, action_spec=env.action_spec_unbatched)
        self.sample = sample

    def update(self) -> dict:
        return self.sac.update(self.sample())


class IQLearnUpdate:
    """``recipes/iq_learn/iq_learn_sac.py``'s update: the loss on an expert and an agent batch, one
    backward, the critic's and the actor's Adams. ``direct=False``: the loss's stock path (every
    network called as its TensorDictModule), as context for its direct calls."""

    def __init__(self, cfg, env, agent: TensorDictReplayBuffer, expert: TensorDictReplayBuffer, direct: bool = True):
        actor, critic = build_actor(cfg.policy, env), build_state_action_value(cfg.critic, env)
        self.loss = ContinuousIQLearnLoss(actor, critic, **cfg.loss, direct=direct)
        self.optimizers = [build_optimizer(self.loss.critic_parameters(), cfg.critic_optim),  # every critic
                           build_optimizer(actor.parameters(), cfg.actor_optim)]
        self.agent, self.expert = agent, expert

    def update(self) -> dict:
        batch = TensorDict({"expert": self.expert.sample(), "policy": self.agent.sample()}, [])
        return optimizer_step(self.loss(batch), self.optimizers)


class ValueDICEUpdate:
    """``recipes/valuedice/valuedice.py online=true``'s update: one backward (π's actions behind a
    gradient reversal), ν's and π's Adams."""

    def __init__(self, cfg, env, agent: TensorDictReplayBuffer, expert: TensorDictReplayBuffer):
        actor, nu = build_actor(cfg.policy, env), build_state_action_value(cfg.nu, env)
        self.loss = ValueDICELoss(actor, nu, **cfg.loss)
        self.optimizers = [build_optimizer(nu.parameters(), cfg.nu_optim),
                           build_optimizer(actor.parameters(), cfg.actor_optim)]
        self.agent, self.expert = agent, expert

    def update(self) -> dict:
        batch = TensorDict({"expert": self.expert.sample(), "replay": self.agent.sample()}, [])
        return optimizer_step(self.loss(batch), self.optimizers)


def build_rows(args) -> list[tuple[str, callable]]:
    dac_cfg = config(RECIPES / "dac" / "config.yaml")
    sqil_cfg = config(RECIPES / "sqil" / "config.yaml")
    pwil_cfg = config(RECIPES / "pwil" / "config.yaml")
    iq_cfg = config(RECIPES / "iq_learn" / "iq_learn_sac.yaml")
    vd_cfg = config(RECIPES / "valuedice" / "config.yaml")
    absorbing_env, plain_env = env_spec(True), env_spec(False)

    def data(absorbing: bool, seed: int) -> tuple[TensorDict, TensorDict]:
        return (random_transitions(args.n_agent, OBS_DIM, ACT_DIM, absorbing, seed=seed),
                random_transitions(args.n_expert, OBS_DIM, ACT_DIM, absorbing, seed=seed + 1))

    torch.manual_seed(0)
    agent, expert = data(True, 1)
    dac = IlrlDAC(dac_cfg, absorbing_env, agent, expert)
    sqil_agent, sqil_expert = buffer_of(agent), buffer_of(expert)
    sqil = SACOnBatches(sqil_cfg, absorbing_env, sqil_sampler(sqil_agent, sqil_expert, batch_size=sqil_cfg.batch_size,
                                                               expert_fraction=sqil_cfg.expert_fraction).sample)
    plain_agent, plain_expert = data(False, 3)
    pwil_buffer = buffer_of(plain_agent, pwil_cfg.batch_size)
    pwil = SACOnBatches(pwil_cfg, plain_env, lambda: stored_sample(pwil_buffer))
    iq = IQLearnUpdate(iq_cfg, plain_env, buffer_of(plain_agent, iq_cfg.batch_size),
                       buffer_of(plain_expert, iq_cfg.batch_size))
    iq_stock = IQLearnUpdate(iq_cfg, plain_env, buffer_of(plain_agent, iq_cfg.batch_size),
                             buffer_of(plain_expert, iq_cfg.batch_size), direct=False)
    vd = ValueDICEUpdate(vd_cfg, plain_env, buffer_of(plain_agent, vd_cfg.batch_size),
                         buffer_of(plain_expert, vd_cfg.batch_size))
    return [("DAC-SAC (recipe's update)", dac.update), ("SQIL-SAC", sqil.update), ("PWIL-SAC (update only)", pwil.update),
            ("IQ-Learn, continuous", iq.update), ("IQ-Learn, continuous, direct=False (context)", iq_stock.update),
            ("ValueDICE, online", vd.update)]


def pwil_reward_rate(args) -> float:
    """Env steps/s of PWIL's reward alone: ``PWILReward.reward`` on one transition at a time, as
    the recipe's single env collects, over an expert set of ``--n-expert`` pairs (the median of
    ``--repeats`` chunks of ``--updates`` steps, each chunk a fresh episode)."""
    pwil_cfg = config(RECIPES / "pwil" / "config.yaml")
    expert = random_transitions(args.n_expert, OBS_DIM, ACT_DIM, False, seed=5)
    reward = dict(pwil_cfg.reward)
    reward["horizon"] = max(reward["horizon"] or 1000, args.updates)
    transform = PWILReward(expert, **reward)
    steps = random_transitions(args.updates, OBS_DIM, ACT_DIM, False, seed=6)
    rows = [steps[i:i + 1] for i in range(args.updates)]

    def episode() -> None:
        transform.reset_weights(1)
        for row in rows:
            transform.reward(row.get)

    chunk = timed(episode)
    return statistics.median(args.updates / chunk(1)[0] for _ in range(args.repeats))


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="tiny sizes, a few seconds (smoke test)")
    parser.add_argument("--n-agent", type=int, default=100_000, help="random transitions in the agent buffer")
    parser.add_argument("--n-expert", type=int, default=10_000, help="random transitions in the expert buffer")
    parser.add_argument("--updates", type=int, default=20, help="updates per timed chunk")
    parser.add_argument("--repeats", type=int, default=15, help="chunks per row, interleaved across rows")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "offpolicy_throughput.json"))
    args = parser.parse_args(argv)
    warnings.filterwarnings("ignore", message="The name target_")
    logging.getLogger("torchrl").setLevel(logging.WARNING)
    if args.quick:
        args.n_agent, args.n_expert, args.updates, args.repeats = 2_000, 1_000, 3, 2
    torch.set_num_threads(args.threads)
    machine = machine_note()
    rows = [(name, timed(step)) for name, step in build_rows(args)]
    times = interleaved(dict(rows), args.updates, args.repeats)
    wall = {name: args.updates / statistics.median(t for t, _ in ts) for name, ts in times.items()}
    cpu = {name: args.updates / statistics.median(c for _, c in ts) for name, ts in times.items()}
    base = rows[0][0]
    results = [{"row": name, "updates_per_s": wall[name], "updates_per_cpu_s": cpu[name],
                "ms_per_update": 1e3 / wall[name], "ratio_vs_dac": wall[name] / wall[base],
                "ratio_vs_dac_cpu": cpu[name] / cpu[base]} for name, _ in rows]
    pwil_steps = pwil_reward_rate(args)
    machine["loadavg_end"] = os.getloadavg()

    print(f"\n## Off-policy imitation update throughput (HalfCheetah shapes, each recipe's config; "
          f"{args.repeats} interleaved chunks of {args.updates} updates, medians)\n")
    print(f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
          f"{machine['torchrl']}, {args.threads} torch thread(s); load average {machine['loadavg_start'][0]:.2f} "
          f"at start, {machine['loadavg_end'][0]:.2f} at end\n")
    print("| update | updates/s | ms/update | vs DAC (wall) | vs DAC (CPU time) |")
    print("|---|---:|---:|---:|---:|")
    for r in results:
        print(f"| {r['row']} | {r['updates_per_s']:.1f} | {r['ms_per_update']:.2f} | {r['ratio_vs_dac']:.2f}x | "
              f"{r['ratio_vs_dac_cpu']:.2f}x |")
    print(f"\nPWIL's reward at collection: {pwil_steps:.0f} env steps/s (PWILReward, one transition at a time, "
          f"{args.n_expert} expert pairs)")
    report = {"command": command_line(argv), "machine": machine, "rows": results,
              "pwil_reward_env_steps_per_s": pwil_steps}
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
