"""LatentCodeTransform: one code per episode, fresh codes across episodes, partial resets."""

import pytest
import torch
from torchrl.collectors import Collector
from torchrl.envs import TransformedEnv
from torchrl.envs.utils import check_env_specs

from ilrl.envs import DoorsEnv, make_env
from ilrl.envs.transforms import LatentCodeTransform


def episodes(batch):
    """Per env, the episode index of every step (from step_count resets)."""
    start = batch["step_count"].squeeze(-1) == 0
    return torch.cumsum(start.long(), -1)


@pytest.mark.parametrize("kind", ["categorical", "uniform", "normal"])
def test_code_is_constant_within_and_resampled_across_episodes(kind):
    env = make_env("doors-multimodal", num_envs=8, seed=0)
    env.append_transform(LatentCodeTransform(3, kind, seed=1))
    check_env_specs(env)
    batch = next(iter(Collector(env, None, frames_per_batch=8 * 32 * 4, total_frames=-1)))  # 4 episodes per env
    code, episode = batch["latent_code"], episodes(batch)
    assert torch.equal(batch["next", "latent_code"], code)
    firsts = []
    for i in range(8):
        for e in episode[i].unique():
            steps = code[i][episode[i] == e]
            assert (steps == steps[0]).all()
            firsts.append(steps[0])
    firsts = torch.stack(firsts)
    assert len(torch.unique(firsts, dim=0)) > 1  # codes differ across episodes
    if kind == "categorical":
        assert torch.equal(firsts.sum(-1), torch.ones(len(firsts)))
        assert set(firsts.argmax(-1).tolist()) == {0, 1, 2}


def test_partial_reset_keeps_the_codes_of_running_episodes():
    env = TransformedEnv(DoorsEnv(4), LatentCodeTransform(5, seed=0))
    td = env.reset()
    before = td["latent_code"].clone()
    td["_reset"] = torch.tensor([[True], [False], [False], [True]])
    after = env.reset(td)["latent_code"]
    assert torch.equal(after[1:3], before[1:3])


def test_fixed_code_and_seeding():
    transform = LatentCodeTransform(3, seed=5)
    transform.fixed_code = 2
    assert torch.equal(transform.sample(4), torch.eye(3)[[2, 2, 2, 2]])
    transform.fixed_code = None
    assert torch.equal(LatentCodeTransform(3, seed=5).sample(6), LatentCodeTransform(3, seed=5).sample(6))


def test_bad_arguments_are_rejected():
    with pytest.raises(ValueError, match="kind"):
        LatentCodeTransform(3, "beta")
    with pytest.raises(ValueError, match=">= 2 codes"):
        LatentCodeTransform(1)
