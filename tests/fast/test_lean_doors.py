"""DoorsEnv's lean step_and_maybe_reset (its default) gives what TorchRL's own gives
(``DoorsEnv(lean=False)``): the same rollouts and collected batches, bitwise."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.collectors import Collector

from ilrl.envs import DoorsEnv
from ilrl.experts import DoorsExpert


def counting_steps(env):
    """Counts EnvBase.step calls, which the lean path skips."""
    calls = []
    env.step = lambda tensordict: calls.append(1) or type(env).step(env, tensordict)
    return calls


@pytest.mark.parametrize("multimodal", [False, True])
def test_rollouts_equal_torchrl_step_and_maybe_reset(multimodal):
    rollouts, steps = [], {}
    for lean in (True, False):
        env = DoorsEnv(batch_size=6, multimodal=multimodal, seed=3, lean=lean)
        steps[lean] = counting_steps(env)
        torch.manual_seed(0)
        rollouts.append(env.rollout(70, break_when_any_done=False))  # through step_and_maybe_reset
    # (env.rollout takes its last step by env.step)
    assert rollouts[0]["next", "done"].any() and len(steps[True]) == 1 and len(steps[False]) == 70
    assert set(rollouts[0].keys(True, True)) == set(rollouts[1].keys(True, True))
    for key in rollouts[1].keys(True, True):
        assert rollouts[0][key].dtype == rollouts[1][key].dtype and torch.equal(rollouts[0][key], rollouts[1][key]), key


# with trajectory ids the carrier holds the collector's nested TensorDict, which the lean path copies
# as step_mdp does
@pytest.mark.parametrize("track_traj_ids", [False, True])
@pytest.mark.parametrize("expert", [False, True])
def test_collected_batches_equal_torchrl(track_traj_ids, expert):
    options = dict(frames_per_batch=5 * 40, total_frames=3 * 5 * 40, track_traj_ids=track_traj_ids,
                   auto_register_policy_transforms=False)
    batches, steps = {}, {}
    for lean in (True, False):
        env = DoorsEnv(batch_size=5, seed=7, lean=lean)
        steps[lean] = counting_steps(env)
        torch.manual_seed(0)
        batches[lean] = [batch.clone() for batch in Collector(env, DoorsExpert() if expert else None, **options)]
    assert not steps[True] and steps[False]
    for got, expected in zip(batches[True], batches[False], strict=True):
        assert set(got.keys(True, True)) == set(expected.keys(True, True))
        for key in expected.keys(True, True):
            assert torch.equal(got[key], expected[key]), key
    assert sum(int(batch["next", "done"].sum()) for batch in batches[True]) > 0  # resets were covered


def test_preset_next_takes_torchrl_path():
    env = DoorsEnv(batch_size=2, seed=0)
    calls = counting_steps(env)
    td = env.reset()
    td["action"] = torch.tensor([1, 4])
    td["next"] = TensorDict({}, [2])
    stepped, _ = env.step_and_maybe_reset(td)
    assert calls and stepped["next", "observation"].shape == (2, 225)
