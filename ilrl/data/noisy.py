"""Noisy demonstrations: expert transitions mixed with non-expert ones at a noise rate (RIL-Co:
Tangkaratt, Charoenphakdee & Sugiyama, "Robust Imitation Learning from Noisy Demonstrations"), or
expert transitions with Gaussian action noise.

**Noise rate.** ``noise_rate`` η is the fraction of non-expert *samples* (transitions) in the
mixed set, so ``n_expert`` expert samples get ``n_noise = round(η · n_expert / (1 - η))``
non-expert ones (``counts="fraction"``, the default; exact up to that rounding). The RIL-Co paper
reads differently: its summary calls 10,000 expert + 7,500 non-expert samples "noise rate 0.4"
(7,500 / 17,500 = 0.43), and RIL-Co's code (``load_expert_data``) draws 200, 500, 1,000, 1,500
or 2,000 samples from *each* of 5 non-expert snapshots for η = 0.1 ... 0.5 beside 10,000 expert
samples, i.e. fractions 0.09, 0.2, 0.33, 0.43, 0.5, while its README says "0.4 means 40% of
data samples come from non-expert policies". ``counts="ril_co"`` reproduces the code's totals
(1,000, 2,500, 5,000, 7,500, 10,000 per 10,000 expert samples, scaled to ``n_expert``).

**Units.** The expert part is the first ``n_expert`` transitions of the expert set in episode
order (whole trajectories, the last one cut), the same for every noise rate and seed, as the
paper keeps its 10,000 expert samples. The non-expert samples are split evenly over the sources
(snapshots) and drawn from each without replacement as ``unit="segment"`` (runs of
``segment_length`` consecutive transitions inside an episode: RIL-Co's default
``demo_sub_traj=1`` with 50-pair sub-trajectories), whole ``"trajectory"`` s, or single
``"transition"`` s. A piece that stops where its episode did not is marked ``truncated`` (so
the set stays valid TED: a demonstration cut is a truncation, never a termination).

**No label leaks.** The pieces are shuffled and their episode ids renumbered, so neither row
order nor ids tell expert from non-expert, and no field says which is which. The mix (rate,
realised rate, counts per source, units, seed, and each episode's source for diagnostics) lives
in ``buffer.metadata["noise"]`` only. What TorchRL lacks: nothing here is in TorchRL.

**Demonstrator labels, on request.** Methods that model each demonstrator's quality (VILD:
Tangkaratt, Han, Khan & Sugiyama, "Variational Imitation Learning with Diverse-quality
Demonstrations") are given who recorded each trajectory, not how good they are.
``demonstrator_key`` (e.g. ``keys.DEMONSTRATOR``) writes each transition's source index k there
(0: the expert part, i > 0: the i-th non-expert source); without it no such field exists, so a
label-free method (RIL-Co) never sees one.

The mixing here takes any demonstration sets; :func:`ilrl.experts.noisy_demonstrations` builds
noisy sets from the expert zoo's demonstrations and snapshots with it.

Example:
    >>> import torch
    >>> from ilrl.envs import DoorsEnv
    >>> from ilrl.experts import DoorsExpert
    >>> from ilrl.data import collect_demonstrations
    >>> from ilrl.evaluation import UniformRandomPolicy
    >>> env = DoorsEnv(batch_size=8)
    >>> expert = collect_demonstrations(env, DoorsExpert(), 8)
    >>> random = collect_demonstrations(env, UniformRandomPolicy(env.action_spec_unbatched), 8)
    >>> mixed = mix_demonstrations(expert, {"random": random}, noise_rate=0.2, n_expert_samples=160, seed=0)
    >>> len(mixed), mixed.metadata["noise"]["counts"]
    (200, {'expert': 160, 'random': 40})
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from tensordict import TensorDictBase
from torchrl.data import TensorDictReplayBuffer

from ilrl.data import keys
from ilrl.data.demos import demonstration_buffer
from ilrl.data.validate import NEXT_DONE, NEXT_TRUNCATED, DemonstrationError, as_tensordict, episode_bounds

UNITS = ("segment", "trajectory", "transition")
COUNTS = ("fraction", "ril_co")
# RIL-Co's code: non-expert samples beside 10,000 expert ones (5 snapshots x 200 ... 2,000).
RIL_CO_NOISE_COUNTS = {0.0: 0, 0.1: 1000, 0.2: 2500, 0.3: 5000, 0.4: 7500, 0.5: 10000}


def noise_count(noise_rate: float, n_expert: int, counts: str = "fraction") -> int:
    """Non-expert samples to add to ``n_expert`` expert ones (see the module docstring).

    Example:
        >>> noise_count(0.4, 6000), noise_count(0.4, 10000, counts="ril_co")
        (4000, 7500)
    """
    if not 0.0 <= noise_rate < 1.0:
        raise ValueError(f"noise_rate must be in [0, 1), got {noise_rate}")
    if counts == "fraction":
        return round(noise_rate * n_expert / (1.0 - noise_rate))
    if counts == "ril_co":
        rate = round(noise_rate, 6)
        if rate not in RIL_CO_NOISE_COUNTS:
            raise ValueError(f"counts='ril_co' knows noise rates {sorted(RIL_CO_NOISE_COUNTS)}, got {noise_rate}")
        return round(RIL_CO_NOISE_COUNTS[rate] * n_expert / 10000)
    raise ValueError(f"counts must be one of {COUNTS}, got {counts!r}")


def _pieces(td: TensorDictBase, unit: str, segment_length: int, generator: torch.Generator) -> list[tuple[int, int]]:
    """Row ranges (start, stop) of the drawable units of one source, in storage order."""
    bounds = episode_bounds(td.get(keys.EPISODE))
    if unit == "trajectory":
        return bounds
    if unit == "transition":
        return [(i, i + 1) for i in range(td.shape[0])]
    pieces = []
    for start, stop in bounds:  # a random grid offset per episode, so segment starts vary
        cut = start + int(torch.randint(segment_length, (), generator=generator))
        edges = [start, *(e for e in range(cut, stop, segment_length) if e > start), stop]
        pieces += list(zip(edges[:-1], edges[1:]))
    return pieces


def _draw(td: TensorDictBase, n: int, name: str, *, unit: str, segment_length: int,
          generator: torch.Generator | None, ordered: bool = False) -> list[TensorDictBase]:
    """Pieces of ``td`` totalling exactly ``n`` rows, without replacement (in storage order with
    ``ordered``, else in random order); the last piece is cut to fit."""
    if n > td.shape[0]:
        raise DemonstrationError(f"{name} holds {td.shape[0]} transitions, {n} were asked of it")
    pieces = _pieces(td, unit, segment_length, generator)
    order = range(len(pieces)) if ordered else torch.randperm(len(pieces), generator=generator).tolist()
    drawn, total = [], 0
    for i in order:
        if total == n:
            break
        start, stop = pieces[i]
        stop = min(stop, start + n - total)
        drawn.append(td[start:stop])
        total += stop - start
    return drawn


def _as_truncated_piece(piece: TensorDictBase) -> TensorDictBase:
    """Mark a piece that ends where its episode did not as truncated (done = terminated | truncated)."""
    if not bool(piece.get(NEXT_DONE)[-1]):
        piece = piece.clone()
        piece.get(NEXT_TRUNCATED)[-1] = True
        piece.get(NEXT_DONE)[-1] = True
    return piece


def _source_summary(source) -> dict:
    """What the metadata keeps of a source's own metadata (its returns are those of the clean
    actions for a Gaussian-noise source, so they are left out there)."""
    meta = getattr(source, "metadata", {})
    wanted = ("quality", "action_noise_std", "n_transitions")
    if "action_noise_std" not in meta:
        wanted += ("return_mean", "return_std")
    return {k: meta[k] for k in wanted if k in meta}


def mix_demonstrations(
    expert: TensorDictBase | TensorDictReplayBuffer,
    non_expert: Mapping[str, TensorDictBase | TensorDictReplayBuffer],
    *,
    noise_rate: float,
    n_expert_samples: int | None = None,
    unit: str = "segment",
    segment_length: int = 50,
    counts: str = "fraction",
    seed: int = 0,
    metadata: dict | None = None,
    demonstrator_key: str | None = None,
) -> TensorDictReplayBuffer:
    """Expert demonstrations mixed with the ``non_expert`` sources (name -> demonstrations) at
    ``noise_rate``, as one shuffled, unlabelled TED buffer (module docstring: counts, units,
    metadata). Deterministic given ``seed``.

    Args:
        expert: the expert set; its first ``n_expert_samples`` transitions (all by default).
        non_expert: the non-expert sources; ``n_noise`` is split evenly over them (the first
            ones take one more when it does not divide).
        noise_rate: the fraction of non-expert samples.
        counts: how that fraction is counted (module docstring).
        unit: how non-expert samples are drawn (``UNITS``: segments, whole trajectories or transitions).
        segment_length: the length of a drawn segment.
        seed: the draw's and the shuffle's seed.
        metadata: extra metadata (e.g. the env id) for the buffer.
        demonstrator_key: where to write each transition's source index k (int64 []), for
            methods given the demonstrator of each trajectory (VILD); None (default) writes no
            such field.
    """
    if unit not in UNITS:
        raise ValueError(f"unit must be one of {UNITS}, got {unit!r}")
    if segment_length < 1:
        raise ValueError(f"segment_length must be >= 1, got {segment_length}")
    if "expert" in non_expert:
        raise ValueError("'expert' names the expert part; give the non-expert sources other names")
    if not non_expert and noise_rate > 0:
        raise ValueError("noise_rate > 0 needs at least one non-expert source")
    generator = torch.Generator().manual_seed(int(seed))
    expert_td = as_tensordict(expert)
    n_expert = expert_td.shape[0] if n_expert_samples is None else int(n_expert_samples)
    n_noise = noise_count(noise_rate, n_expert, counts)
    names = list(non_expert)
    shares = [n_noise // len(names) + (i < n_noise % len(names)) for i in range(len(names))] if names else []
    sources = {"expert": expert_td, **{name: as_tensordict(non_expert[name]) for name in names}}
    fields = set(expert_td.keys(include_nested=True, leaves_only=True))
    for name, td in sources.items():
        if set(td.keys(include_nested=True, leaves_only=True)) != fields:
            raise DemonstrationError(f"source {name!r} has fields {sorted(map(str, td.keys(True, True)))}, "
                                     f"the expert set {sorted(map(str, fields))}")
    pieces: list[tuple[int, TensorDictBase]] = [
        (0, p) for p in _draw(expert_td, n_expert, "expert", unit="trajectory", segment_length=segment_length,
                              generator=generator, ordered=True)
    ]
    for index, (name, share) in enumerate(zip(names, shares), start=1):
        pieces += [(index, p) for p in _draw(sources[name], share, name, unit=unit, segment_length=segment_length,
                                             generator=generator)]
    order = torch.randperm(len(pieces), generator=generator).tolist()
    pieces = [pieces[i] for i in order]
    parts = [_as_truncated_piece(piece) for _, piece in pieces]
    lengths = torch.tensor([part.shape[0] for part in parts])
    mixed = torch.cat(parts)
    mixed.set(keys.EPISODE, torch.repeat_interleave(torch.arange(len(parts), dtype=torch.int64), lengths))
    if demonstrator_key is not None:
        if demonstrator_key in fields:
            raise DemonstrationError(f"the demonstrations already hold a {demonstrator_key!r} field")
        source_index = torch.tensor([i for i, _ in pieces], dtype=torch.int64)
        mixed.set(demonstrator_key, torch.repeat_interleave(source_index, lengths))
    source_names = ["expert", *names]
    taken = {name: int(sum(len(p) for i, p in pieces if i == index)) for index, name in enumerate(source_names)}
    noise = {
        "noise_rate": float(noise_rate),
        "realised_noise_rate": n_noise / (n_expert + n_noise),
        "counts": taken,
        "counts_definition": counts,
        "unit": unit,
        "segment_length": segment_length if unit == "segment" else None,
        "seed": int(seed),
        "sources": {name: _source_summary(non_expert.get(name, expert)) for name in source_names},
        "source_names": source_names,
        "episode_sources": [i for i, _ in pieces],  # diagnostics; in a field only as demonstrator_key asks
        "demonstrator_key": demonstrator_key,
    }
    return demonstration_buffer(mixed, {**(metadata or {}), "noise": noise})


def gaussian_action_noise(
    demonstrations: TensorDictBase | TensorDictReplayBuffer,
    std: float,
    *,
    low: torch.Tensor | float | None = None,
    high: torch.Tensor | float | None = None,
    generator: torch.Generator | None = None,
) -> TensorDictBase:
    """The transitions with actions a + ε, ε ~ N(0, std²) per dimension (in action units),
    clipped to [low, high]: RIL-Co's Gaussian-noise datasets (Fig. 5, VILD's noise model).
    States are not re-simulated, so s' still follows the clean action (a state-action
    discriminator sees (s, a + ε) pairs, as in a recorded noisy dataset).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> td = TensorDict({"action": torch.zeros(1000, 2)}, [1000])
        >>> noisy = gaussian_action_noise(td, 0.5, low=-1.0, high=1.0, generator=torch.Generator().manual_seed(0))
        >>> round(noisy["action"].std().item(), 1), noisy["action"].abs().max().item() <= 1.0
        (0.5, True)
    """
    td = as_tensordict(demonstrations).clone()
    action = td.get(keys.ACTION)
    if not action.is_floating_point():
        raise DemonstrationError("Gaussian action noise needs continuous (float) actions")
    noisy = action + std * torch.randn(action.shape, generator=generator, dtype=action.dtype)
    low = None if low is None else torch.as_tensor(low, dtype=action.dtype)
    high = None if high is None else torch.as_tensor(high, dtype=action.dtype)
    td.set(keys.ACTION, noisy.clamp(min=low, max=high) if low is not None or high is not None else noisy)
    return td


def source_of_transitions(demonstrations: TensorDictBase, metadata: Mapping) -> torch.Tensor | None:
    """Each transition's source in a mixed set, from its metadata (0: the expert, i > 0: the
    i-th non-expert source, ``metadata["noise"]["source_names"]``), or None for a set that is
    not a mix. For diagnostics only: a learner never reads it."""
    sources = (metadata.get("noise") or {}).get("episode_sources")
    if not sources:
        return None
    return torch.tensor(sources, dtype=torch.int64)[demonstrations[keys.EPISODE].reshape(-1)]
