"""Noisy demonstration sets built from the expert zoo: the zoo expert's demonstrations mixed with
its weaker snapshots' or with Gaussian-noise copies of its own (RIL-Co: Tangkaratt, Charoenphakdee
& Sugiyama, "Robust Imitation Learning from Noisy Demonstrations"), by
:func:`ilrl.data.mix_demonstrations` (its module, :mod:`ilrl.data.noisy`, defines the noise rate,
the units drawn and the metadata).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from torchrl.data import TensorDictReplayBuffer

from ilrl.data import keys
from ilrl.data.demos import demonstration_buffer, load_demonstrations
from ilrl.data.noisy import gaussian_action_noise, mix_demonstrations, noise_count
from ilrl.data.validate import as_tensordict
from ilrl.envs import make_env
from ilrl.experts.zoo import expert_demonstrations, zoo_metadata

NOISE_KINDS = ("snapshots", "gaussian")


def noisy_demonstrations(
    env_id: str,
    *,
    noise_rate: float,
    n_expert_samples: int | None = None,
    noise: str = "snapshots",
    snapshots: Sequence[str] | None = None,
    action_noise_std: Sequence[float] = (0.1, 0.25, 0.5, 1.0),
    unit: str = "segment",
    segment_length: int = 50,
    counts: str = "fraction",
    seed: int = 0,
    label_demonstrators: bool = False,
) -> TensorDictReplayBuffer:
    """A noisy demonstration set for ``env_id`` from the expert zoo (:mod:`ilrl.experts.zoo`).

    ``noise="snapshots"``: the non-expert sources are the zoo's snapshot demonstrations
    (``snapshots`` names them; all of them by default), RIL-Co's protocol (its 5 weaker
    policy snapshots). ``noise="gaussian"``: one source per σ in ``action_noise_std``, the expert
    transitions beyond the expert part (all of them if too few remain) with
    :func:`~ilrl.data.gaussian_action_noise` clipped to the env's action bounds. The rest as
    :func:`~ilrl.data.mix_demonstrations`; the metadata also records ``env_name`` and the builder's arguments.
    ``label_demonstrators``: also write each transition's demonstrator index k under
    ``keys.DEMONSTRATOR`` (0 the expert, i the i-th source: a σ of ``action_noise_std`` or a
    snapshot), for VILD; off by default, so RIL-Co's sets carry no label.

    Example:
        >>> demos = noisy_demonstrations("gym:Pendulum-v1", noise_rate=0.4, n_expert_samples=3000, seed=1)
        >>> len(demos), demos.metadata["noise"]["counts"]["expert"], demos.metadata["noise"]["realised_noise_rate"]
        (5000, 3000, 0.4)
    """
    if noise not in NOISE_KINDS:
        raise ValueError(f"noise must be one of {NOISE_KINDS}, got {noise!r}")
    expert = expert_demonstrations(env_id)
    n_expert = len(expert) if n_expert_samples is None else int(n_expert_samples)
    if noise == "snapshots":
        names = list(snapshots) if snapshots is not None else [s["name"] for s in zoo_metadata(env_id)["snapshots"]]
        sources = {name: expert_demonstrations(env_id, quality=name) for name in names}
    else:
        space = make_env(env_id).action_spec_unbatched.space
        td = as_tensordict(expert)
        pool = td[n_expert:] if td.shape[0] - n_expert >= noise_count(noise_rate, n_expert, counts) else td
        generator = torch.Generator().manual_seed(int(seed) + 1)
        sources = {}
        for std in action_noise_std:
            noisy = gaussian_action_noise(pool, float(std), low=space.low, high=space.high, generator=generator)
            sources[f"gaussian{std:g}"] = demonstration_buffer(noisy, {"quality": "expert + Gaussian action noise",
                                                                        "action_noise_std": float(std)})
    arguments = {"noise": noise, "snapshots": list(sources) if noise == "snapshots" else None,
                 "action_noise_std": list(action_noise_std) if noise == "gaussian" else None}
    buffer = mix_demonstrations(expert, sources, noise_rate=noise_rate, n_expert_samples=n_expert, unit=unit,
                                segment_length=segment_length, counts=counts, seed=seed,
                                metadata={"env_name": env_id},
                                demonstrator_key=keys.DEMONSTRATOR if label_demonstrators else None)
    buffer.metadata["noise"].update(arguments)
    return buffer


NOISY_OPTIONS = ("noise_rate", "n_expert_samples", "noise", "snapshots", "action_noise_std", "unit",
                 "segment_length", "counts", "seed", "label_demonstrators")


def build_noisy_demonstrations(env_id: str, demos: Mapping, *, seed: int) -> TensorDictReplayBuffer:
    """A recipe's ``demos`` sub-config: ``path`` (a saved set, e.g. the one a sweep built once for
    all methods: loaded as is, the noise keys ignored) or :func:`noisy_demonstrations`'s keyword
    arguments; ``demos.seed: null`` takes the run's ``seed``."""
    demos = dict(demos)
    unknown = set(demos) - {"path", *NOISY_OPTIONS}
    if unknown:
        raise ValueError(f"unknown demos option(s) {sorted(unknown)}: expected path or {list(NOISY_OPTIONS)}")
    path = demos.pop("path", None)
    if path:
        return load_demonstrations(path)
    options = {k: v for k, v in demos.items() if v is not None}
    options.setdefault("seed", seed)
    return noisy_demonstrations(env_id, **options)
