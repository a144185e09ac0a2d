"""The one observation normalizer: fitted on expert data, saved with the checkpoint, applied everywhere.

One normalizer, fitted on expert data, applied identically to expert batches, learner
batches and discriminator inputs. :class:`ObservationNormalizer` holds the fitted ``loc`` and
``scale``; it normalises tensors (``normalize``), offline TensorDicts such as expert replay-buffer
samples (``apply_to``) and, as a TorchRL ``ObservationNorm`` transform (``as_transform``), what an
env returns. All three compute the same ``(x - loc) / scale``, so the numbers agree exactly.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import NestedKey, TensorDictBase
from torch import nn
from torchrl.envs import ObservationNorm

from ilrl.data import keys


class ObservationNormalizer(nn.Module):
    """Per-feature standardisation ``(x - loc) / scale`` with statistics fitted on expert observations.

    ``loc`` and ``scale`` are buffers, so ``state_dict()`` (and a checkpoint holding the module)
    round-trips them; ``to_dict()``/``from_dict()`` give a JSON-friendly form for run metadata.

    Constant features: a feature whose expert std is below ``min_std`` (Doors' wall cells, cells the
    expert never visits, a sensor that never moves) gets ``scale = 1``, i.e. it is centred but not
    divided by a near-zero std. That is scikit-learn's ``StandardScaler`` convention; clamping the
    scale to ``min_std`` instead would turn a learner visiting a cell the expert never visited into
    an input of size ``1 / min_std``.

    Args:
        loc: float32 [obs_dim] (or any feature shape): subtracted from observations.
        scale: float32, same shape, all positive: observations are divided by it.

    Example:
        >>> expert_obs = torch.tensor([[0.0, 1.0, 5.0], [2.0, 1.0, 7.0]])
        >>> normalizer = ObservationNormalizer.fit(expert_obs)
        >>> normalizer.loc, normalizer.scale
        (tensor([1., 1., 6.]), tensor([1., 1., 1.]))
        >>> normalizer.normalize(torch.tensor([3.0, 1.0, 6.0]))
        tensor([2., 0., 0.])
        >>> restored = ObservationNormalizer.from_dict(normalizer.to_dict())
        >>> torch.equal(restored.scale, normalizer.scale)
        True
    """

    def __init__(self, loc: torch.Tensor, scale: torch.Tensor):
        super().__init__()
        loc = torch.as_tensor(loc, dtype=torch.float32)
        scale = torch.as_tensor(scale, dtype=torch.float32)
        if loc.shape != scale.shape:
            raise ValueError(
                f"loc and scale must have the same shape, got {tuple(loc.shape)} and {tuple(scale.shape)}"
            )
        if not (scale > 0).all():
            raise ValueError("every scale must be positive")
        self.register_buffer("loc", loc.clone())
        self.register_buffer("scale", scale.clone())

    @classmethod
    def fit(
        cls,
        observations: torch.Tensor | TensorDictBase,
        min_std: float = 1e-2,
        key: NestedKey = keys.OBSERVATION,
    ) -> ObservationNormalizer:
        """Fit ``loc`` = mean and ``scale`` = std (population, ``correction=0``) per feature.

        Args:
            observations: a tensor [..., *feature_shape] whose leading dims are samples, or a
                demonstration TensorDict whose ``key`` entry is read (``batch_dims`` leading dims are
                samples). Only ``observation`` is read, not ``("next", "observation")``, so each
                visited state counts once (plus none of the episodes' final states).
            min_std: features with a smaller std get scale 1 (see the class docstring).
            key: the entry read from a TensorDict.

        Example:
            >>> from tensordict import TensorDict
            >>> demos = TensorDict({"observation": torch.tensor([[1.0, -1.0], [3.0, -1.0]])}, [2])
            >>> ObservationNormalizer.fit(demos).loc
            tensor([ 2., -1.])
        """
        if isinstance(observations, TensorDictBase):
            values = observations.get(key)
            feature_shape = values.shape[observations.batch_dims :]
        else:
            values = observations
            feature_shape = values.shape[-1:]
        # float64 sums keep the mean and std accurate over millions of rows
        values = values.reshape(-1, *feature_shape).to(torch.float64)
        if values.shape[0] == 0:
            raise ValueError("cannot fit a normalizer on zero observations")
        if not torch.isfinite(values).all():
            raise ValueError("observations contain non-finite values")
        loc = values.mean(0)
        std = values.std(0, correction=0)
        scale = torch.where(std < min_std, torch.ones_like(std), std)
        return cls(loc.float(), scale.float())

    def normalize(self, observation: torch.Tensor) -> torch.Tensor:
        """``(observation - loc) / scale``, broadcast over leading dims.

        Example:
            >>> ObservationNormalizer(torch.tensor([1.0]), torch.tensor([2.0])).normalize(torch.tensor([[5.0]]))
            tensor([[2.]])
        """
        return (observation - self.loc) / self.scale

    def denormalize(self, observation: torch.Tensor) -> torch.Tensor:
        """The inverse, ``observation * scale + loc``: raw observations for an expert that reads them
        beside a learner that sees normalised ones (DAgger)."""
        return observation * self.scale + self.loc

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        """Same as :meth:`normalize`, so the normalizer can sit in an ``nn.Sequential``."""
        return self.normalize(observation)

    def apply_to(
        self,
        tensordict: TensorDictBase,
        in_keys: Sequence[NestedKey] = (keys.OBSERVATION, (keys.NEXT, keys.OBSERVATION)),
    ) -> TensorDictBase:
        """A shallow copy of ``tensordict`` with the ``in_keys`` present in it normalised.

        For offline data (expert replay-buffer samples, discriminator batches); gives the same
        numbers as the env transform of :meth:`as_transform`. Keys absent from the TensorDict are
        skipped, so a batch without ``("next", "observation")`` is fine. The input is not modified.

        Example:
            >>> from tensordict import TensorDict
            >>> normalizer = ObservationNormalizer(torch.tensor([1.0]), torch.tensor([2.0]))
            >>> batch = TensorDict({"observation": torch.tensor([[3.0]]), "next": {"observation": torch.tensor([[5.0]])}}, [1])
            >>> out = normalizer.apply_to(batch)
            >>> out["observation"], out["next", "observation"], batch["observation"]
            (tensor([[1.]]), tensor([[2.]]), tensor([[3.]]))
        """
        out = tensordict.copy()
        present = out.keys(include_nested=True)
        for key in in_keys:
            if key in present:
                out.set(key, self.normalize(out.get(key)))
        return out

    def as_transform(self, in_keys: Sequence[NestedKey] = (keys.OBSERVATION,)) -> ObservationNorm:
        """A TorchRL ``ObservationNorm`` computing ``(x - loc) / scale`` on the env's ``in_keys``.

        On an env it normalises ``observation`` at reset and ``("next", "observation")`` at each
        step (TorchRL applies observation transforms to the step's output), and rescales the
        observation spec. The transform holds copies of ``loc`` and ``scale``.

        Example:
            >>> from ilrl.envs.make import make_env
            >>> normalizer = ObservationNormalizer(torch.zeros(3), torch.full((3,), 2.0))
            >>> env = make_env("gym:Pendulum-v1")
            >>> _ = env.set_seed(0), torch.manual_seed(0)
            >>> raw = env.rollout(2)
            >>> _ = env.append_transform(normalizer.as_transform())  # what make_env(normalizer=...) does
            >>> _ = env.set_seed(0), torch.manual_seed(0)
            >>> normed = env.rollout(2)
            >>> torch.allclose(normed["next", "observation"], normalizer.normalize(raw["next", "observation"]))
            True
        """
        return ObservationNorm(
            loc=self.loc.clone(), scale=self.scale.clone(), in_keys=list(in_keys), standard_normal=True
        )

    def to_dict(self) -> dict[str, list]:
        """``{"loc": [...], "scale": [...]}`` as nested lists of Python floats (JSON-serialisable)."""
        return {"loc": self.loc.tolist(), "scale": self.scale.tolist()}

    @classmethod
    def from_dict(cls, data: dict[str, list]) -> ObservationNormalizer:
        """The inverse of :meth:`to_dict`."""
        return cls(torch.tensor(data["loc"]), torch.tensor(data["scale"]))

    @classmethod
    def from_state_dict(cls, state_dict: dict[str, torch.Tensor]) -> ObservationNormalizer:
        """Rebuild from ``state_dict()`` without knowing the observation shape in advance.

        Example:
            >>> normalizer = ObservationNormalizer(torch.zeros(2), torch.ones(2))
            >>> ObservationNormalizer.from_state_dict(normalizer.state_dict()).loc
            tensor([0., 0.])
        """
        return cls(state_dict["loc"], state_dict["scale"])

    def extra_repr(self) -> str:
        return f"shape={tuple(self.loc.shape)}"
