"""Behavioural-cloning update throughput (samples/s): ilrl's BCLoss against a plain PyTorch loop,
TorchRL's own BCLoss and HumanCompatibleAI/imitation's BC, measured side by side in one run.

The problem is HalfCheetah-sized: ``--n-data`` random transitions (obs dim 17, action dim 6, actions
uniform in [-1, 1]) in a zoo demonstration set's layout (11 fields: next observation, reward, flags,
step counts, episode and row ids beside the two that BC reads), batch 256, a 2x256 ReLU MLP writing
a tanh-Gaussian's loc and scale, Adam, one torch thread. Rows:

- plain: ``nn.Sequential`` MLP -> loc, softplus scale (``softplus(x + b) + 0.01``, the mapping of
  ``make_actor``'s ``NormalParamExtractor``); the tanh-Gaussian NLL written inline (atanh of the
  action, Gaussian log-density, log-det of tanh); batches by indexing two tensors; the same fused Adam
  (``fused=True``) that ilrl builds (``ilrl.objectives.training.adam``). The baseline: same network,
  same loss (checked equal on copied weights), same optimiser. A context row steps PyTorch's default
  (foreach) Adam instead, what a plain loop and imitation's BC get without asking, so the optimiser's
  share can be read apart.
- ilrl: ``ilrl.modules.make_actor`` + ``ilrl.objectives.BCLoss(distribution="tanh_normal")``. The
  recipe's row is ``recipes/bc/bc.py``'s update: ``stored_sample`` of the loss's ``in_keys``, then
  ``optimizer_step``; a second recipe row is its ``compile=true`` update (``CompiledStep``: loss,
  gradient and Adam as one ``torch.compile``'d function). The other rows step the optimizer on
  ``loss_bc`` alone, with batches from a ``TensorDictReplayBuffer`` over ``LazyTensorStorage``, or
  by indexing an in-memory TensorDict, or one pre-sampled batch (update only). The "sampling only" rows time the samplers alone.
- torchrl: ``torchrl.objectives.BCLoss`` (0.14.1) on the same actor: its NLL path (``get_dist`` ->
  ``TanhNormal.log_prob``), and its MSE path on a deterministic MLP -> tanh actor. Context rows.
- imitation: ``imitation.algorithms.bc.BC`` 1.0.1 with an SB3 ``ActorCriticPolicy``: ``net_arch=[256,
  256]`` (what a user asking for a 2x256 policy gets: SB3 builds a 2x256 value MLP too, and imitation's
  ``evaluate_actions`` runs it), and ``net_arch=dict(pi=[256, 256], vf=[])`` (imitation's best case).
  Each runs in ``benchmarks/imitation_bc.py --serve`` inside ``benchmarks/.venv-imitation``; skipped
  with a note when that venv is missing (build it with ``benchmarks/setup_imitation_venv.sh``).

Every row is timed in chunks of ``--updates`` updates; the repeats interleave the rows (the order
rotates each repeat) so that all of them share the machine's conditions, and the table reports the
median chunk. Ratios divide by the plain loop's median from the same run: read those, not the raw
figures, on a shared machine. Each chunk also records its process's CPU time (``time.process_time``;
the imitation worker reports its own), and a second ratio column divides CPU-time throughputs: on a
loaded machine, where other processes preempt ours, that ratio is the steadier of the two.

    python benchmarks/bc_throughput.py                  # 1-1.5 min; markdown table + JSON
    python benchmarks/bc_throughput.py --quick --no-imitation   # smoke test, a few seconds
    python benchmarks/bc_throughput.py --candidate-bcloss /tmp/bc.py   # adds rows for a BCLoss variant
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import statistics
import subprocess
import sys
import warnings
from collections.abc import Callable
from pathlib import Path

import torch
from reporting import command_line, interleaved, machine_note, timed, write_report
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torch import nn
from torch.nn import functional as F
from torchrl.data import Bounded, LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import MLP

from ilrl.data.replay import stored_sample
from ilrl.fast.compiled import CompiledStep
from ilrl.modules import make_actor
from ilrl.objectives import BCLoss
from ilrl.objectives.training import adam, optimizer_step

OBS_DIM, ACT_DIM, HIDDEN = 17, 6, (256, 256)
LR = 3e-4
EPS = 1e-6  # how far expert actions are pulled inside (-1, 1), as in ilrl.objectives.functional
SCALE_MIN = 0.01  # NormalParamExtractor's default "biased_softplus_1.0": softplus(x + b) + 0.01
SCALE_BIAS = math.log(math.expm1(1.0 - SCALE_MIN))  # so that the scale is 1 at x = 0
LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)
REPO = Path(__file__).resolve().parents[1]
IMITATION_PYTHON = REPO / "benchmarks" / ".venv-imitation" / "bin" / "python"
IMITATION_ROW = "imitation BC (SB3 policy, net_arch=[256, 256])"
IMITATION_NO_VF_ROW = "imitation BC (net_arch=dict(pi=[256, 256], vf=[]))"
RECIPE_ROW = "ilrl BC recipe's update (stored_sample, optimizer_step)"
COMPILED_ROW = "ilrl BC recipe's update, compile=true (stored_sample, CompiledStep)"


def make_data(n: int, seed: int = 0) -> TensorDict:
    """Random rows in a zoo demonstration set's layout: its 11 fields, of which BC reads two."""
    gen = torch.Generator().manual_seed(seed)
    step = torch.arange(n).remainder(1000).unsqueeze(-1)
    return TensorDict(
        {
            "observation": torch.randn(n, OBS_DIM, generator=gen),
            "action": torch.rand(n, ACT_DIM, generator=gen) * 2 - 1,
            "episode": torch.arange(n) // 1000,
            "index": torch.arange(n),
            "step_count": step,
            "next": {
                "observation": torch.randn(n, OBS_DIM, generator=gen),
                "reward": torch.randn(n, 1, generator=gen),
                "step_count": step + 1,
                "done": step == 999,
                "terminated": torch.zeros(n, 1, dtype=torch.bool),
                "truncated": step == 999,
            },
        },
        batch_size=[n],
    )


def make_ilrl_update(loss_cls=BCLoss) -> tuple[Callable, BCLoss]:
    torch.manual_seed(0)
    actor = make_actor(
        OBS_DIM,
        Bounded(-1, 1, shape=(ACT_DIM,)),
        hidden_sizes=HIDDEN,
        activation="relu",
        distribution="tanh_normal",
    )
    loss = loss_cls(actor, distribution="tanh_normal")
    optim = adam(loss.parameters(), lr=LR)  # the optimizer every ilrl recipe builds (fused Adam)

    def update(batch):
        loss_bc = loss(batch)["loss_bc"]
        optim.zero_grad()
        loss_bc.backward()
        optim.step()

    return update, loss


def make_recipe_update(buffer: TensorDictReplayBuffer) -> Callable:
    """What ``recipes/bc/bc.py`` runs per update: ``stored_sample`` of the fields the loss reads,
    then ``optimizer_step`` (the finite check, the summed ``loss_*`` terms, the statistics)."""
    _, loss = make_ilrl_update()
    optim = adam(loss.parameters(), lr=LR)
    in_keys = loss.in_keys
    return lambda: optimizer_step(loss(stored_sample(buffer, keys=in_keys)), optim, step=0)


def make_compiled_recipe_update(buffer: TensorDictReplayBuffer) -> Callable:
    """The recipe's update with ``compile=true``: ``stored_sample``, then one ``CompiledStep``
    (loss, gradient and Adam compiled together; compiled in the warm-up chunk)."""
    _, loss = make_ilrl_update()
    step = CompiledStep(loss.actor_network, loss, adam(loss.parameters(), lr=LR))
    in_keys = loss.in_keys
    return lambda: step(stored_sample(buffer, keys=in_keys), step=0)


class PlainPolicy(nn.Module):
    """The same network as ``make_actor``'s, as a bare ``nn.Sequential``."""

    def __init__(self):
        super().__init__()
        self.net = nn.Sequential(
            nn.Linear(OBS_DIM, HIDDEN[0]),
            nn.ReLU(),
            nn.Linear(HIDDEN[0], HIDDEN[1]),
            nn.ReLU(),
            nn.Linear(HIDDEN[1], 2 * ACT_DIM),
        )

    def loss(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        loc, pre_scale = self.net(obs).chunk(2, -1)
        scale = F.softplus(pre_scale + SCALE_BIAS) + SCALE_MIN
        u = torch.atanh(action.clamp(-1 + EPS, 1 - EPS))
        log_prob = (
            -0.5 * ((u - loc) / scale).pow(2)
            - scale.log()
            - LOG_SQRT_2PI
            - 2 * (math.log(2) - u - F.softplus(-2 * u))
        ).sum(-1)
        return -log_prob.mean()


def make_plain_update(fused: bool = True) -> tuple[Callable, PlainPolicy]:
    torch.manual_seed(0)
    policy = PlainPolicy()
    # fused=True: the optimiser ilrl's rows use; False: PyTorch's default Adam (foreach).
    optim = torch.optim.Adam(policy.parameters(), lr=LR, fused=fused or None)

    def update(obs, action):
        loss = policy.loss(obs, action)
        optim.zero_grad()
        loss.backward()
        optim.step()

    return update, policy


def check_same_loss(data: TensorDict) -> float:
    """The plain loop computes ilrl's loss: copy the weights over and compare on one batch."""
    _, loss = make_ilrl_update()
    _, plain = make_plain_update()
    mlp = loss.actor_network.module[0].module[0]
    plain.net.load_state_dict(mlp.state_dict())
    batch = data[:256]
    with torch.no_grad():
        a = loss(batch)["loss_bc"].item()
        b = plain.loss(batch["observation"], batch["action"]).item()
    if not math.isclose(a, b, rel_tol=1e-4, abs_tol=1e-4):
        raise AssertionError(f"the plain loop's loss {b} differs from ilrl's {a}")
    return abs(a - b)


def make_torchrl_update(kind: str) -> Callable:
    from torchrl.objectives import BCLoss as TorchRLBCLoss

    torch.manual_seed(0)
    if kind == "nll":
        actor = make_actor(
            OBS_DIM,
            Bounded(-1, 1, shape=(ACT_DIM,)),
            hidden_sizes=HIDDEN,
            activation="relu",
            distribution="tanh_normal",
        )
        loss = TorchRLBCLoss(actor)
    else:
        net = nn.Sequential(
            MLP(in_features=OBS_DIM, out_features=ACT_DIM, num_cells=list(HIDDEN), activation_class=nn.ReLU),
            nn.Tanh(),
        )
        loss = TorchRLBCLoss(TensorDictModule(net, ["observation"], ["action"]), loss_function="mse")
    optim = torch.optim.Adam(loss.parameters(), lr=LR)

    def update(batch):
        loss_bc = loss(batch)["loss_bc"]
        optim.zero_grad()
        loss_bc.backward()
        optim.step()

    return update


class ImitationWorker:
    """benchmarks/imitation_bc.py --serve in its own venv; times chunks in its own process."""

    def __init__(self, python: Path, n_data: int, batch_size: int, value_net: bool = True):
        cmd = [str(python), str(REPO / "benchmarks" / "imitation_bc.py"), "--serve"]
        cmd += ["--n-data", str(n_data), "--batch-size", str(batch_size)]
        if not value_net:
            cmd.append("--no-value-net")
        env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        env.pop("PYTHONPATH", None)
        self.proc = subprocess.Popen(
            cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env, cwd=REPO
        )
        self.info = None

    def wait_ready(self) -> dict:
        self.info = self._read()
        if not self.info.get("ready"):
            raise RuntimeError(f"imitation worker failed to start: {self.info}")
        return self.info

    def _read(self) -> dict:
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError(f"imitation worker exited (code {self.proc.poll()})")
            line = line.strip()
            if line.startswith("{"):
                return json.loads(line)

    def chunk(self, n_updates: int) -> tuple[float, float]:
        self.proc.stdin.write(f"run {n_updates}\n")
        self.proc.stdin.flush()
        reply = self._read()
        return reply["seconds"], reply["cpu_seconds"]

    def close(self) -> None:
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write("quit\n")
                self.proc.stdin.flush()
                self.proc.wait(timeout=30)
            except (BrokenPipeError, subprocess.TimeoutExpired):
                self.proc.kill()




def fmt(ratio: float | None) -> str:
    return "-" if ratio is None else f"{ratio:.2f}x"


def load_bcloss(path: str):
    name = f"candidate_{Path(path).stem}"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module.BCLoss






def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="tiny sizes, a few seconds (smoke test)")
    parser.add_argument("--n-data", type=int, default=100_000)
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--updates", type=int, default=100, help="updates per timed chunk")
    parser.add_argument("--repeats", type=int, default=11, help="chunks per row, interleaved across rows")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--no-imitation", action="store_true", help="skip the imitation rows")
    parser.add_argument("--no-torchrl", action="store_true", help="skip TorchRL's BCLoss rows")
    parser.add_argument("--imitation-python", default=str(IMITATION_PYTHON))
    parser.add_argument(
        "--candidate-bcloss",
        action="append",
        default=[],
        help="a .py file defining BCLoss (a proposed change): adds 'candidate <stem>' rows; repeatable",
    )
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "bc_throughput.json"))
    args = parser.parse_args(argv)
    # torchrl's LossModule warns about an attribute its own BCLoss never declares; not ours to fix.
    warnings.filterwarnings("ignore", message="The name target_actor_network_params")
    if args.quick:
        args.n_data, args.updates, args.repeats = min(args.n_data, 5_000), 3, 2
    torch.set_num_threads(args.threads)
    machine = machine_note()
    batch_size, n = args.batch_size, args.n_data

    notes = []
    workers: dict[str, ImitationWorker] = {}
    imitation_python = Path(args.imitation_python)
    if not args.no_imitation:
        if imitation_python.exists():  # the workers import while we build the rest
            workers[IMITATION_ROW] = ImitationWorker(imitation_python, n, batch_size, value_net=True)
            workers[IMITATION_NO_VF_ROW] = ImitationWorker(imitation_python, n, batch_size, value_net=False)
        else:
            notes.append(
                f"imitation rows skipped: {imitation_python} not found (run benchmarks/setup_imitation_venv.sh)"
            )
    else:
        notes.append("imitation rows skipped (--no-imitation)")

    data = make_data(n)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(n), batch_size=batch_size)
    buffer.extend(data)
    obs, act = data["observation"], data["action"]
    loss_gap = check_same_loss(data)
    fixed = buffer.sample()
    fixed_obs, fixed_act = fixed["observation"], fixed["action"]

    def randidx():
        return torch.randint(n, (batch_size,))

    plain_update, _ = make_plain_update()
    plain_default_adam_update, _ = make_plain_update(fused=False)
    ilrl_update, _ = make_ilrl_update()
    # (name, what is timed, baseline for its ratio, chunk function)
    rows: list[tuple[str, str, str | None, Callable[[int], tuple[float, float]]]] = [
        (
            "plain PyTorch loop",
            "whole update, tensor indexing",
            "plain",
            timed(lambda: plain_update(*(lambda i: (obs[i], act[i]))(randidx()))),
        ),
        (
            "plain PyTorch loop (update only)",
            "pre-sampled batch",
            "plain_update",
            timed(lambda: plain_update(fixed_obs, fixed_act)),
        ),
        (
            "plain PyTorch loop, default Adam",
            "whole update, tensor indexing",
            "plain",
            timed(lambda: plain_default_adam_update(*(lambda i: (obs[i], act[i]))(randidx()))),
        ),
        (
            "ilrl BCLoss + TensorDictReplayBuffer",
            "whole update, buffer.sample()",
            "plain",
            timed(lambda: ilrl_update(buffer.sample())),
        ),
        (
            RECIPE_ROW,
            "whole update, stored_sample(buffer, keys=loss.in_keys), optimizer_step",
            "plain",
            timed(make_recipe_update(buffer)),
        ),
        (
            COMPILED_ROW,
            "whole update, stored_sample(buffer, keys=loss.in_keys), CompiledStep",
            "plain",
            timed(make_compiled_recipe_update(buffer)),
        ),
        (
            "ilrl BCLoss + TensorDict indexing",
            "whole update, data[idx]",
            "plain",
            timed(lambda: ilrl_update(data[randidx()])),
        ),
        ("ilrl BCLoss (update only)", "pre-sampled batch", "plain_update", timed(lambda: ilrl_update(fixed))),
        # Where the sampling time goes: the three samplers alone, no update (no ratio).
        ("sampling only: TensorDictReplayBuffer.sample()", "no update", None, timed(buffer.sample)),
        ("sampling only: stored_sample(buffer)", "no update", None, timed(lambda: stored_sample(buffer))),
        ("sampling only: stored_sample, BC's 2 fields", "no update", None,
         timed(lambda: stored_sample(buffer, keys=["observation", "action"]))),
        ("sampling only: TensorDict indexing", "no update", None, timed(lambda: data[randidx()])),
        (
            "sampling only: tensor indexing",
            "no update",
            None,
            timed(lambda: (lambda i: (obs[i], act[i]))(randidx())),
        ),
    ]
    for path in args.candidate_bcloss:
        label = f"candidate {Path(path).stem}"
        update = make_ilrl_update(load_bcloss(path))[0]
        rows += [
            (
                f"{label} + TensorDictReplayBuffer",
                "whole update, buffer.sample()",
                "plain",
                timed(lambda update=update: update(buffer.sample())),
            ),
            (
                f"{label} + TensorDict indexing",
                "whole update, data[idx]",
                "plain",
                timed(lambda update=update: update(data[randidx()])),
            ),
            (
                f"{label} (update only)",
                "pre-sampled batch",
                "plain_update",
                timed(lambda update=update: update(fixed)),
            ),
        ]
    if not args.no_torchrl:
        torchrl_nll, torchrl_mse = make_torchrl_update("nll"), make_torchrl_update("mse")
        rows += [
            (
                "torchrl BCLoss, tanh-Gaussian NLL",
                "whole update, buffer.sample()",
                "plain",
                timed(lambda: torchrl_nll(buffer.sample())),
            ),
            (
                "torchrl BCLoss, MSE (deterministic actor)",
                "whole update, buffer.sample()",
                "plain",
                timed(lambda: torchrl_mse(buffer.sample())),
            ),
        ]
    imitation_info = {}
    for name, worker in list(workers.items()):
        try:
            imitation_info[name] = worker.wait_ready()
            rows.append((name, "whole update, BC.train()", "plain", worker.chunk))
        except RuntimeError as err:
            notes.append(f"{name} skipped: {err}")
            worker.close()
            del workers[name]

    try:
        times = interleaved({name: chunk for name, _, _, chunk in rows}, args.updates, args.repeats)
    finally:
        for worker in workers.values():
            worker.close()

    samples = args.updates * batch_size
    wall = {name: samples / statistics.median(t for t, _ in ts) for name, ts in times.items()}
    cpu = {name: samples / statistics.median(c for _, c in ts) for name, ts in times.items()}
    base_of = {"plain": "plain PyTorch loop", "plain_update": "plain PyTorch loop (update only)"}
    results = []
    for name, what, base, _ in rows:
        rates = [samples / t for t, _ in times[name]]
        results.append(
            {
                "row": name,
                "timed": what,
                "samples_per_s": wall[name],
                "samples_per_s_min": min(rates),
                "samples_per_s_max": max(rates),
                "samples_per_cpu_s": cpu[name],
                "us_per_batch": 1e6 * batch_size / wall[name],
                "ratio_vs": base_of.get(base),
                "ratio": wall[name] / wall[base_of[base]] if base else None,
                "ratio_cpu": cpu[name] / cpu[base_of[base]] if base else None,
            }
        )
    machine["loadavg_end"] = os.getloadavg()

    pairs = {
        "ilrl_rb_vs_plain": ("ilrl BCLoss + TensorDictReplayBuffer", "plain PyTorch loop"),
        "ilrl_tdindex_vs_plain": ("ilrl BCLoss + TensorDict indexing", "plain PyTorch loop"),
        "ilrl_recipe_vs_plain": (RECIPE_ROW, "plain PyTorch loop"),
        "ilrl_recipe_vs_plain_default_adam": (RECIPE_ROW, "plain PyTorch loop, default Adam"),
        "ilrl_recipe_vs_imitation": (RECIPE_ROW, IMITATION_ROW),
        "ilrl_recipe_compiled_vs_imitation": (COMPILED_ROW, IMITATION_ROW),
        "ilrl_recipe_compiled_vs_plain": (COMPILED_ROW, "plain PyTorch loop"),
        "ilrl_recipe_compiled_vs_recipe": (COMPILED_ROW, RECIPE_ROW),
        "ilrl_update_only_vs_plain_update_only": (
            "ilrl BCLoss (update only)",
            "plain PyTorch loop (update only)",
        ),
        "ilrl_rb_vs_imitation": ("ilrl BCLoss + TensorDictReplayBuffer", IMITATION_ROW),
        "ilrl_tdindex_vs_imitation": ("ilrl BCLoss + TensorDict indexing", IMITATION_ROW),
        "ilrl_rb_vs_imitation_no_value_net": ("ilrl BCLoss + TensorDictReplayBuffer", IMITATION_NO_VF_ROW),
        "plain_vs_imitation": ("plain PyTorch loop", IMITATION_ROW),
        "plain_default_adam_vs_imitation": ("plain PyTorch loop, default Adam", IMITATION_ROW),
    }
    for path in args.candidate_bcloss:
        label, key = f"candidate {Path(path).stem}", Path(path).stem
        pairs[f"{key}_rb_vs_plain"] = (f"{label} + TensorDictReplayBuffer", "plain PyTorch loop")
        pairs[f"{key}_tdindex_vs_plain"] = (f"{label} + TensorDict indexing", "plain PyTorch loop")
        pairs[f"{key}_update_only_vs_plain_update_only"] = (
            f"{label} (update only)",
            "plain PyTorch loop (update only)",
        )
        pairs[f"{key}_rb_vs_imitation"] = (f"{label} + TensorDictReplayBuffer", IMITATION_ROW)
        pairs[f"{key}_vs_ilrl_update_only"] = (f"{label} (update only)", "ilrl BCLoss (update only)")
    ratios = {
        key: {"wall": wall[a] / wall[b], "cpu": cpu[a] / cpu[b]}
        for key, (a, b) in pairs.items()
        if a in wall and b in wall
    }

    print(
        f"\n## BC update throughput (batch {batch_size}, 2x256 ReLU MLP, tanh-Gaussian NLL, {n} transitions)\n"
    )
    print(
        f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
        f"{machine['torchrl']}, tensordict {machine['tensordict']}, {args.threads} torch thread(s); load average "
        f"{machine['loadavg_start'][0]:.2f} at start, {machine['loadavg_end'][0]:.2f} at end; {args.repeats} interleaved "
        f"chunks of {args.updates} updates per row, medians"
    )
    print(f"plain loop's loss equals ilrl's on copied weights (|difference| = {loss_gap:.1e})\n")
    print("| row | timed | samples/s (median) | min-max | ratio | ratio, CPU time | vs |")
    print("|---|---|---:|---:|---:|---:|---|")
    for r in results:
        vs = r["ratio_vs"] or f"{r['us_per_batch']:.0f} us per batch"
        print(
            f"| {r['row']} | {r['timed']} | {r['samples_per_s']:,.0f} | {r['samples_per_s_min']:,.0f}-{r['samples_per_s_max']:,.0f} "
            f"| {fmt(r['ratio'])} | {fmt(r['ratio_cpu'])} | {vs} |"
        )
    print()
    for key, value in ratios.items():
        print(f"- {key}: {value['wall']:.2f}x (CPU time: {value['cpu']:.2f}x)")
    for note in notes:
        print(f"- note: {note}")

    report = {
        "benchmark": "bc_throughput",
        "command": command_line(argv),
        "config": {k: v for k, v in vars(args).items()},
        "machine": machine,
        "imitation": imitation_info,
        "loss_gap_plain_vs_ilrl": loss_gap,
        "rows": results,
        "ratios": ratios,
        "notes": notes,
    }
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
