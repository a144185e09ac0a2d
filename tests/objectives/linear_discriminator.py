"""A linear discriminator for closed-form tests of the discriminator losses (imported by them)."""

import torch
from tensordict.nn import TensorDictModule
from torch import nn


class Linear(nn.Module):
    """z = w·[s, a] + b: logits and input gradients (w, for every sample) by hand."""

    def __init__(self, w, b=0.0):
        super().__init__()
        self.w = nn.Parameter(torch.as_tensor(w, dtype=torch.float32))
        self.b = nn.Parameter(torch.tensor(float(b)))

    def forward(self, observation, action):
        return (torch.cat([observation, action], -1) * self.w).sum(-1, keepdim=True) + self.b


def linear(w, b=0.0) -> TensorDictModule:
    """:class:`Linear` as a discriminator module reading ``observation`` and ``action``."""
    return TensorDictModule(Linear(w, b), ["observation", "action"], ["logits"])
