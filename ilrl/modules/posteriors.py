"""InfoGAIL's posterior Q(c | s, a) as a TensorDictModule (Li et al. 2017, Sec. 4).

It shares the discriminator's inputs and structure and differs only in its last layer (source
002: "the posterior approximation network Q shares the same inputs and network structure with D,
except for the final output layer"): logits over the codes for a categorical code
(``posterior_logits``), or the mean of a unit-variance Gaussian for a continuous one
(``posterior_loc``). :class:`ilrl.objectives.InfoGAILPosteriorLoss` trains it and
:class:`ilrl.rewards.MutualInformationBonus` reads the same object to reward the policy.
"""

from __future__ import annotations

from collections.abc import Sequence

from tensordict.nn import TensorDictModule
from torch import nn
from torchrl.data import TensorSpec

from ilrl.data import keys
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
