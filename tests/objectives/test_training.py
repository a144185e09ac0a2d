"""ilrl.objectives.training: the optimizer every recipe builds (fused Adam) and one optimisation step."""

import pytest
import torch
from tensordict import TensorDict

from ilrl.builders import build_optimizer
from ilrl.objectives.training import adam, fused_default, optimizer_step


def test_adam_is_fused_by_default_and_steps_like_the_default_implementation():
    torch.manual_seed(0)
    fused_net, plain_net = torch.nn.Linear(5, 3), torch.nn.Linear(5, 3)
    plain_net.load_state_dict(fused_net.state_dict())
    fused, plain = adam(fused_net.parameters(), lr=1e-2), torch.optim.Adam(plain_net.parameters(), lr=1e-2)
    assert fused.defaults["fused"] is True and not plain.defaults["fused"]
    x = torch.randn(16, 5)
    for _ in range(20):
        for net, opt in ((fused_net, fused), (plain_net, plain)):
            opt.zero_grad()
            net(x).pow(2).mean().backward()
            opt.step()
    # the same update rule: equal to float rounding after 20 steps, and the weights moved
    assert torch.allclose(fused_net.weight, plain_net.weight, atol=1e-6)
    assert not torch.allclose(fused_net.weight, torch.nn.Linear(5, 3).weight)


def test_adam_keeps_an_explicit_choice_and_build_optimizer_fuses_adam_and_adamw():
    params = [torch.nn.Parameter(torch.randn(3))]
    assert not adam(params, lr=1e-3, fused=False).defaults["fused"]
    assert adam(params, lr=1e-3, foreach=True).defaults["foreach"] is True
    assert build_optimizer(params, {"name": "adamw", "lr": 1e-3}).defaults["fused"] is True
    assert isinstance(build_optimizer(params, {"name": "adamw", "lr": 1e-3}), torch.optim.AdamW)
    assert not build_optimizer(params, {"name": "adam", "lr": 1e-3, "fused": False}).defaults["fused"]
    with pytest.raises(ValueError, match="optim.name"):
        build_optimizer(params, {"name": "lion"})


def test_fused_default_reads_param_groups_and_refuses_non_float_tensors():
    weight = torch.nn.Parameter(torch.randn(2))
    groups, fusable = fused_default([{"params": [weight], "lr": 0.1}])
    assert fusable and groups[0]["lr"] == 0.1
    assert not fused_default([torch.zeros(2, dtype=torch.int64)])[1]
    assert not fused_default([])[1]


def test_a_fused_adam_checkpoint_resumes_to_the_same_weights():
    def train(steps, state=None):
        torch.manual_seed(0)
        net = torch.nn.Linear(4, 1)
        opt = adam(net.parameters(), lr=1e-2)
        if state is not None:
            net.load_state_dict(state[0])
            opt.load_state_dict(state[1])
        x = torch.linspace(-1, 1, 32).reshape(8, 4)
        for _ in range(steps):
            optimizer_step(TensorDict({"loss_fit": net(x).pow(2).mean()}, []), opt)
        return net, opt

    whole, _ = train(10)
    half, opt = train(5)
    resumed, _ = train(5, (half.state_dict(), opt.state_dict()))
    assert torch.equal(whole.weight, resumed.weight)
