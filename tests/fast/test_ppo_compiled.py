"""PPOUpdater(compile=True): each minibatch step as one compiled function follows the eager
update up to floating-point rounding (the same random draws, the same Adam state), checkpoints
interchangeably with it, and stops on a non-finite loss naming the term."""

from __future__ import annotations

import copy
import warnings

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Categorical

from ilrl.fast.compiled import CompiledPPOStep
from ilrl.modules import make_actor, make_value
from ilrl.rl import PPOUpdater
from ilrl.run import NonFiniteLossError

warnings.filterwarnings("ignore", category=UserWarning, module="torchrl")

OBS, ENVS, STEPS, MINIBATCH = 5, 4, 64, 64


def updater(kind: str, compile: bool, **options) -> PPOUpdater:
    torch.manual_seed(0)
    spec = Bounded(-1, 1, shape=(2,)) if kind == "tanh_normal" else Categorical(3)
    options = {"epochs": 2, "minibatch_size": MINIBATCH, "diagnostics": "minibatch", **options}
    return PPOUpdater(make_actor(OBS, spec, hidden_sizes=(16, 16)), make_value(OBS, hidden_sizes=(16, 16)),
                      compile=compile, **options)


def batch(kind: str, seed: int = 1) -> TensorDict:
    generator = torch.Generator().manual_seed(seed)
    n = ENVS * STEPS
    if kind == "tanh_normal":
        action = torch.rand(n, 2, generator=generator) * 1.8 - 0.9
    else:
        action = torch.randint(0, 3, (n,), generator=generator)
    done = torch.rand(n, 1, generator=generator) < 0.05
    data = TensorDict({
        "observation": torch.randn(n, OBS, generator=generator),
        "action": action,
        "action_log_prob": torch.randn(n, generator=generator) * 0.1 - 1.5,
        "next": {"observation": torch.randn(n, OBS, generator=generator),
                 "reward": torch.randn(n, 1, generator=generator),
                 "done": done, "terminated": done.clone()},
    }, [n])
    return data.reshape(ENVS, STEPS)


def assert_same_parameters(a: PPOUpdater, b: PPOUpdater, atol: float = 2e-5) -> None:
    for (name, x), y in zip(a.loss.named_parameters(), b.loss.parameters()):
        torch.testing.assert_close(x, y, atol=atol, rtol=0, msg=name)


def run_updates(ppo: PPOUpdater, kind: str, n: int = 2, **kwargs) -> list[dict]:
    torch.manual_seed(5)  # the epochs' shuffles and the entropy draws
    return [ppo.update(batch(kind, seed=1 + i), **kwargs) for i in range(n)]


@pytest.mark.parametrize("kind", ["tanh_normal", "categorical"])
def test_compiled_updates_follow_the_eager_ones(kind):
    eager, compiled = updater(kind, False), updater(kind, True)
    assert compiled.compiled is not None
    eager_stats, compiled_stats = run_updates(eager, kind), run_updates(compiled, kind)
    assert_same_parameters(eager, compiled)
    for mine, theirs in zip(compiled_stats, eager_stats):
        assert mine.keys() == theirs.keys()
        for name in mine:
            assert mine[name] == pytest.approx(theirs[name], rel=1e-3, abs=1e-5), name
    # the training moved the parameters: the comparison above is not of two untouched networks
    assert not torch.equal(next(updater(kind, False).loss.parameters()), next(compiled.loss.parameters()))


def test_epoch_diagnostics_and_an_annealed_lr():
    options = {"diagnostics": "epoch", "anneal_lr": True, "total_updates": 4}
    eager, compiled = updater("tanh_normal", False, **options), updater("tanh_normal", True, **options)
    eager_stats, compiled_stats = run_updates(eager, "tanh_normal"), run_updates(compiled, "tanh_normal")
    assert_same_parameters(eager, compiled)
    assert compiled.optimizer.param_groups[0]["lr"] == pytest.approx(eager.optimizer.param_groups[0]["lr"])
    assert compiled.optimizer.param_groups[0]["lr"] < 3e-4
    assert compiled_stats[-1]["entropy"] == pytest.approx(eager_stats[-1]["entropy"], rel=1e-4)


def test_critic_only_leaves_the_actor_untouched():
    eager, compiled = updater("tanh_normal", False), updater("tanh_normal", True)
    actor_before = [p.clone() for p in compiled.actor.parameters()]
    eager_stats, compiled_stats = (run_updates(ppo, "tanh_normal", n=1, critic_only=True) for ppo in (eager, compiled))
    for before, after in zip(actor_before, compiled.actor.parameters()):
        assert torch.equal(before, after)
    assert_same_parameters(eager, compiled)
    assert "loss_objective" not in compiled_stats[0]
    assert compiled_stats[0]["loss_critic"] == pytest.approx(eager_stats[0]["loss_critic"], rel=1e-4)


def test_checkpoints_are_interchangeable_with_the_eager_path():
    compiled = updater("tanh_normal", True)
    run_updates(compiled, "tanh_normal", n=1)
    state = copy.deepcopy(compiled.state_dict())  # as from a file: the live state tensors are not shared
    steps = {float(s["step"]) for s in state["optimizer"]["state"].values()}
    assert steps == {2 * ENVS * STEPS / MINIBATCH}  # Adam's step count, as its own step() keeps it
    eager = updater("tanh_normal", False)
    eager.load_state_dict(state)
    assert_same_parameters(eager, compiled, atol=0)
    torch.manual_seed(7)
    eager.update(batch("tanh_normal", seed=9))
    torch.manual_seed(7)
    compiled.update(batch("tanh_normal", seed=9))
    assert_same_parameters(eager, compiled)


def test_a_non_finite_loss_stops_naming_the_term():
    compiled = updater("tanh_normal", True)
    data = batch("tanh_normal")
    data["action_log_prob"][0, 0] = float("nan")
    with pytest.raises(NonFiniteLossError, match="loss_objective"):
        compiled.update(data)


def test_compile_needs_the_direct_path_and_a_plain_adam():
    with pytest.raises(ValueError, match="direct path"):
        updater("tanh_normal", True, direct=False)
    ppo = updater("tanh_normal", False)
    decaying = torch.optim.Adam(ppo.loss.parameters(), weight_decay=0.1)
    with pytest.raises(ValueError, match="plain torch.optim.Adam"):
        CompiledPPOStep(ppo.direct, decaying, 0.5)
    partial = torch.optim.Adam(ppo.actor.parameters())
    with pytest.raises(ValueError, match="exactly the networks' parameters"):
        CompiledPPOStep(ppo.direct, partial, 0.5)
