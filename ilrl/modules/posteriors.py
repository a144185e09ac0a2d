"""InfoGAIL's posterior Q(c | s, a) as a TensorDictModule (Li et al. 2017, Sec. 4), and VILD's
posterior q(a | s, u, k) over the clean action (:func:`make_clean_action_posterior`).

It shares the discriminator's inputs and structure and differs only in its last layer (source
002: "the posterior approximation network Q shares the same inputs and network structure with D,
except for the final output layer"): logits over the codes for a categorical code
(``posterior_logits``), or the mean of a unit-variance Gaussian for a continuous one
(``posterior_loc``). :class:`ilrl.objectives.InfoGAILPosteriorLoss` trains it and
:class:`ilrl.rewards.MutualInformationBonus` reads the same object to reward the policy.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict.nn import TensorDictModule
from torch import nn
from torch.nn import functional as F
from torchrl.data import TensorSpec

from ilrl.data import keys
from ilrl.modules.actors import NormalParams, make_mlp
from ilrl.modules.discriminators import INPUTS, DiscriminatorNet, action_size, input_keys

POSTERIOR_KINDS = {"categorical": keys.POSTERIOR_LOGITS, "continuous": keys.POSTERIOR_LOC}


def make_posterior(
    observation_dim: int,
    action_spec_or_dim: TensorSpec | int | None,
    latent_dim: int,
    *,
    kind: str = "categorical",
    input: str = "state_action",
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
    encoder: nn.Module | None = None,
) -> TensorDictModule:
    """Q(c | s, a) over ``latent_dim`` codes: ``kind="categorical"`` writes ``posterior_logits``,
    ``"continuous"`` writes ``posterior_loc``; ``input`` as for
    :func:`~ilrl.modules.make_discriminator` (``module.latent_kind`` records the kind).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import Categorical
        >>> q = make_posterior(4, Categorical(3), latent_dim=2)
        >>> q.in_keys, q.out_keys
        (['observation', 'action'], ['posterior_logits'])
        >>> q(TensorDict({"observation": torch.zeros(5, 4), "action": torch.zeros(5, dtype=torch.long)}, [5]))["posterior_logits"].shape
        torch.Size([5, 2])
    """
    if kind not in POSTERIOR_KINDS:
        raise ValueError(f"kind must be one of {sorted(POSTERIOR_KINDS)}, got {kind!r}")
    if latent_dim < 1 or (kind == "categorical" and latent_dim < 2):
        raise ValueError(f"latent_dim must be >= 1 (>= 2 codes for categorical), got {latent_dim}")
    action_dim, n_actions = action_size(action_spec_or_dim) if "action" in INPUTS.get(input, ()) else (0, None)
    net = DiscriminatorNet(input, observation_dim, action_dim, n_actions, hidden_sizes=hidden_sizes,
                           activation=activation, encoder=encoder, out_features=latent_dim)
    module = TensorDictModule(net, in_keys=input_keys(input), out_keys=[POSTERIOR_KINDS[kind]])
    module.latent_kind = kind
    module.one_hot_sizes = {keys.ACTION: n_actions} if n_actions is not None and keys.ACTION in module.in_keys else {}
    return module


class CleanActionPosteriorNet(nn.Module):
    """mlp(cat(s, u, one_hot(k))) -> (loc, scale) of the pre-tanh Gaussian of q(a | s, u, k)."""

    def __init__(self, observation_dim: int, action_dim: int, n_demonstrators: int, *,
                 hidden_sizes: Sequence[int] = (64, 64), activation: str = "tanh"):
        super().__init__()
        self.n_demonstrators = int(n_demonstrators)
        self.mlp = make_mlp(observation_dim + action_dim + self.n_demonstrators, 2 * action_dim, hidden_sizes,
                            activation)
        self.extract = NormalParams()

    def forward(self, observation: torch.Tensor, noisy_action: torch.Tensor, demonstrator: torch.Tensor):
        code = F.one_hot(demonstrator.long().reshape(observation.shape[:-1]), self.n_demonstrators)
        return self.extract(self.mlp(torch.cat([observation, noisy_action, code.to(observation.dtype)], -1)))


def make_clean_action_posterior(
    observation_dim: int,
    action_dim: int,
    n_demonstrators: int,
    *,
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
) -> TensorDictModule:
    """VILD's variational posterior q_ψ(a | s, u, k) over the clean action a given the state s,
    the recorded (noisy) action u and the demonstrator k (Tangkaratt, Han, Khan & Sugiyama,
    "Variational Imitation Learning with Diverse-quality Demonstrations"): a tanh-Gaussian whose
    pre-tanh mean and scale it writes under ``clean_action_loc`` and ``clean_action_scale``; it
    reads ``observation``, ``action`` (u) and ``demonstrator`` (k, int64 []). The box the tanh maps
    to is the loss's (:class:`~ilrl.objectives.VILDLoss`). VILD's code gives each demonstrator its
    own output layer; here k enters as a one-hot input.

    Example:
        >>> from tensordict import TensorDict
        >>> q = make_clean_action_posterior(3, 2, n_demonstrators=4)
        >>> td = TensorDict({"observation": torch.zeros(5, 3), "action": torch.zeros(5, 2),
        ...                  "demonstrator": torch.tensor([0, 1, 2, 3, 0])}, [5])
        >>> q(td)["clean_action_scale"].shape, q.in_keys
        (torch.Size([5, 2]), ['observation', 'action', 'demonstrator'])
    """
    if n_demonstrators < 1:
        raise ValueError(f"n_demonstrators must be >= 1, got {n_demonstrators}")
    net = CleanActionPosteriorNet(observation_dim, action_dim, n_demonstrators, hidden_sizes=hidden_sizes,
                                  activation=activation)
    return TensorDictModule(net, in_keys=[keys.OBSERVATION, keys.ACTION, keys.DEMONSTRATOR],
                            out_keys=[keys.CLEAN_ACTION_LOC, keys.CLEAN_ACTION_SCALE])
