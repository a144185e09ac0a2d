"""CompiledStep: a loss's terms, their gradient, clipping and Adam as one compiled function give
the eager optimizer_step's update up to floating-point rounding, on the optimizer's own state."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded

from ilrl.fast.compiled import CompiledStep
from ilrl.modules import make_actor
from ilrl.objectives import BCLoss
from ilrl.objectives.training import adam, optimizer_step
from ilrl.run import NonFiniteLossError

OBS, ACT, BATCH = 5, 2, 32


def bc(seed: int = 0, entropy_coef: float = 0.0) -> tuple[BCLoss, torch.optim.Optimizer]:
    torch.manual_seed(seed)
    actor = make_actor(OBS, Bounded(-1.0, 1.0, shape=(ACT,)), hidden_sizes=(16, 16))
    loss = BCLoss(actor, distribution="tanh_normal", entropy_coef=entropy_coef)
    return loss, adam(loss.parameters(), lr=1e-2)


def batches(n: int) -> list[TensorDict]:
    generator = torch.Generator().manual_seed(1)
    return [TensorDict({"observation": torch.randn(BATCH, OBS, generator=generator),
                        "action": torch.rand(BATCH, ACT, generator=generator) * 1.8 - 0.9}, [BATCH]) for _ in range(n)]


def assert_close_parameters(a: torch.nn.Module, b: torch.nn.Module, atol: float = 1e-5) -> None:
    for (name, x), y in zip(a.named_parameters(), b.parameters()):
        torch.testing.assert_close(x, y, atol=atol, rtol=0, msg=name)


@pytest.mark.parametrize("max_grad_norm", [None, 0.1])
def test_steps_follow_optimizer_step(max_grad_norm):
    (eager, eager_opt), (mine, mine_opt) = bc(), bc()
    step = CompiledStep(mine.actor_network, mine, mine_opt, max_grad_norm)
    for i, batch in enumerate(batches(6)):
        theirs = optimizer_step(eager(batch), eager_opt, max_grad_norm=max_grad_norm)
        ours = step(batch)
        assert ours.keys() == theirs.keys()
        for name in ours:
            assert ours[name] == pytest.approx(theirs[name], rel=1e-4, abs=1e-6), (i, name)
    assert_close_parameters(eager.actor_network, mine.actor_network)
    assert not torch.equal(next(bc()[0].parameters()), next(mine.parameters()))  # the steps moved it
    # Adam's state is the optimizer's own: the same step counts and moments as eager Adam's
    for p, q in zip(eager.parameters(), mine.parameters()):
        assert float(eager_opt.state[p]["step"]) == float(mine_opt.state[q]["step"]) == 6
        torch.testing.assert_close(eager_opt.state[p]["exp_avg_sq"], mine_opt.state[q]["exp_avg_sq"], atol=1e-7, rtol=1e-3)


def test_a_changed_learning_rate_is_read_on_every_call():
    (eager, eager_opt), (mine, mine_opt) = bc(), bc()
    step = CompiledStep(mine.actor_network, mine, mine_opt)
    for i, batch in enumerate(batches(4)):
        for opt in (eager_opt, mine_opt):
            opt.param_groups[0]["lr"] = 1e-2 / (i + 1)
        optimizer_step(eager(batch), eager_opt)
        step(batch)
    assert_close_parameters(eager.actor_network, mine.actor_network)


def test_excluded_terms_are_neither_trained_nor_returned():
    (eager, eager_opt), (mine, mine_opt) = bc(entropy_coef=0.5), bc(entropy_coef=0.5)
    step = CompiledStep(mine.actor_network, mine, mine_opt)
    batch = batches(1)[0]
    torch.manual_seed(3)  # the entropy estimate's draw
    theirs = optimizer_step(eager(batch).exclude("loss_entropy"), eager_opt)
    torch.manual_seed(3)
    ours = step(batch, exclude=("loss_entropy",))
    assert "loss_entropy" not in ours and ours.keys() == theirs.keys()
    assert_close_parameters(eager.actor_network, mine.actor_network)


def test_a_non_finite_loss_stops_naming_the_term():
    loss, optimizer = bc()
    step = CompiledStep(loss.actor_network, loss, optimizer)
    batch = batches(1)[0]
    batch["observation"][0, 0] = float("nan")
    with pytest.raises(NonFiniteLossError, match="loss_bc is nan at step 7"):
        step(batch, step=7)


def test_only_a_plain_adam_over_exactly_the_networks_parameters():
    loss, _ = bc()
    with pytest.raises(ValueError, match="plain torch.optim.Adam"):
        CompiledStep(loss.actor_network, loss, torch.optim.SGD(loss.parameters(), lr=0.1))
    with pytest.raises(ValueError, match="plain torch.optim.Adam"):
        CompiledStep(loss.actor_network, loss, torch.optim.Adam(loss.parameters(), weight_decay=0.1))
    first_layer = list(loss.parameters())[:2]
    with pytest.raises(ValueError, match="exactly the networks' parameters"):
        CompiledStep(loss.actor_network, loss, torch.optim.Adam(first_layer))
