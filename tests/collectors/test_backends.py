"""Collection backends: options, the policy that carries the reward networks, the worker-side
relinking, and (multi-process / Ray) that a discriminator update reaches the workers' rewards."""

import copy
import sys

import pytest
import torch
from omegaconf import OmegaConf
from torchrl.envs import TransformedEnv

from ilrl.builders import build_actor, build_discriminator, build_env
from ilrl.collectors.backends import (
    PolicyWithRewards,
    ReseededEnv,
    RewardSyncCollector,
    batches,
    build_collector,
    collector_options,
    reward_transforms,
    sync_weights,
)
from ilrl.envs import DoorsEnv
from ilrl.recipes import compose_config, run_recipe
from ilrl.rewards import DiscriminatorReward

GAIL = OmegaConf.create({"discriminator": {"input": "state_action", "hidden_sizes": [16], "activation": "tanh",
                                           "encoding": "grid"},
                         "policy": {"hidden_sizes": [16], "activation": "tanh", "distribution": None,
                                    "encoding": "grid"}})


def rewarded_env(num_envs=4, seed=0):
    env = build_env("doors", num_envs=num_envs, seed=seed)
    discriminator = build_discriminator(GAIL.discriminator, env)
    env.append_transform(DiscriminatorReward(discriminator, reward="airl"))
    return env, discriminator, build_actor(GAIL.policy, env)


def recomputed(batch, discriminator):
    return DiscriminatorReward(discriminator, reward="airl")(batch.clone())["next", "reward"]


def test_options_defaults_and_errors():
    options = collector_options(None)
    assert options["backend"] == "direct" and options["rewards_on"] == "learner" and options["gpus_per_worker"] == 0
    with pytest.raises(ValueError, match="collector.backend"):
        collector_options({"backend": "threads"})
    with pytest.raises(ValueError, match="collector.rewards_on"):
        collector_options({"rewards_on": "both"})
    with pytest.raises(ValueError, match="collector.num_workers"):
        collector_options({"backend": "ray", "num_workers": 0})
    with pytest.raises(ValueError, match="num_worker"):
        collector_options({"num_worker": 4})


def test_frames_per_batch_must_split_over_workers():
    env, _, actor = rewarded_env(num_envs=4)
    with pytest.raises(ValueError, match="num_workers=2"):
        build_collector(env, actor, frames_per_batch=12, options={"backend": "process", "num_workers": 2})


def test_every_collecting_recipe_has_the_collector_options():
    for name in ("ppo", "dqn", "sac", "td3", "gail_ppo", "airl_ppo", "infogail_ppo", "rilco_ppo", "dac_sac", "dac_td3",
                 "dagger", "valuedice"):
        cfg = compose_config(name, ["collector.backend=ray", "collector.num_workers=3"])
        assert collector_options(cfg.collector)["num_workers"] == 3, name
    for name in ("gail_ppo", "airl_ppo", "infogail_ppo", "rilco_ppo"):
        assert compose_config(name).collector.rewards_on == "learner", name


def test_policy_with_rewards_acts_as_the_policy_and_carries_the_networks():
    env, discriminator, actor = rewarded_env()
    carried = PolicyWithRewards(actor, [t.shared_network for t in reward_transforms(env)])
    td = env.reset()
    torch.manual_seed(0)
    expected = actor(td.clone())["action"]
    torch.manual_seed(0)
    assert torch.equal(carried(td.clone())["action"], expected)
    names = {name for name, _ in carried.named_parameters()}
    assert any(name.startswith("reward_models.0.") for name in names)
    assert any(name.startswith("policy.") for name in names)


def test_worker_collector_reads_the_networks_its_policy_carries():
    env, discriminator, actor = rewarded_env()
    worker_env = ReseededEnv(env, 7)()
    worker_policy = copy.deepcopy(PolicyWithRewards(actor, [discriminator]))
    collector = RewardSyncCollector(worker_env, worker_policy, frames_per_batch=8, total_frames=-1,
                                    auto_register_policy_transforms=False)
    assert reward_transforms(collector.env)[0].shared_network is collector.policy.reward_models[0]
    batch = next(iter(collector))
    with torch.no_grad():  # a weight update on the worker's carried copy changes its rewards
        for p in collector.policy.reward_models[0].parameters():
            p.add_(0.5)
    after = next(iter(collector))
    assert torch.allclose(after["next", "reward"], recomputed(after, collector.policy.reward_models[0]), atol=1e-5)
    assert not torch.allclose(after["next", "reward"], recomputed(after, discriminator), atol=1e-5)
    assert batch["next", "reward"].shape == after["next", "reward"].shape
    collector.shutdown()


def test_reseeded_env_is_a_separate_copy_with_its_own_stream():
    env = TransformedEnv(DoorsEnv(8, multimodal=True))
    first, second = ReseededEnv(env, 1)(), ReseededEnv(env, 2)()
    assert first is not env and first.base_env is not env.base_env
    assert not torch.equal(first.reset()["door"], second.reset()["door"])
    assert torch.equal(ReseededEnv(env, 1)().reset()["door"], ReseededEnv(env, 1)().reset()["door"])


def test_batches_flattens_workers_into_envs():
    from tensordict import TensorDict

    stacked = TensorDict({"x": torch.arange(24.0).reshape(2, 3, 4)}, [2, 3, 4])
    (flat,) = list(batches([stacked]))
    assert flat.shape == (6, 4) and torch.equal(flat["x"][3], stacked["x"][1, 0])
    plain = TensorDict({"x": torch.zeros(3, 4)}, [3, 4])
    assert next(batches([plain])).shape == (3, 4)


def check_update_reaches_workers(backend: str, on_workers=None):
    env, discriminator, actor = rewarded_env(num_envs=4)
    collector = build_collector(env, actor, frames_per_batch=64, seed=0,
                                options={"backend": backend, "num_workers": 2, "memory_per_worker_gb": 1})
    try:
        collected = batches(collector)
        before = next(collected)
        assert before.shape == (8, 8)
        if on_workers is not None:  # Ray: a local cluster bound to loopback only
            assert set(on_workers()) == {"127.0.0.1"}
        assert not torch.equal(before["action"][:4], before["action"][4:])  # two seeds, two streams
        assert torch.allclose(before["next", "reward"], recomputed(before, discriminator), atol=1e-5)
        with torch.no_grad():  # a "discriminator update" on the learner
            for p in discriminator.parameters():
                p.add_(0.5)
        sync_weights(collector)
        next(collected)  # may have been collected before the weights arrived (async prefetch)
        after = next(collected)
        assert torch.allclose(after["next", "reward"], recomputed(after, discriminator), atol=1e-5)
        assert not torch.allclose(before["next", "reward"], recomputed(before, discriminator), atol=1e-5)
    finally:
        collector.shutdown()


@pytest.mark.timeout(1800)  # a hang guard only, far above any loaded machine's time
def test_process_workers_get_the_updated_discriminator():
    check_update_reaches_workers("process")


@pytest.mark.slow
@pytest.mark.ray
@pytest.mark.timeout(1800)  # a hang guard only, far above any loaded machine's time
def test_ray_workers_get_the_updated_discriminator():
    ray = pytest.importorskip("ray")
    check_update_reaches_workers("ray", on_workers=lambda: [node["NodeManagerAddress"] for node in ray.nodes()])
    assert not ray.is_initialized()  # the collector's shutdown stopped the Ray it started


class CrashingDoors(DoorsEnv):
    """Doors whose simulator fails after a few steps, as a worker crash."""

    def _step(self, tensordict):
        self._calls = getattr(self, "_calls", 0) + 1
        if self._calls > 3:
            raise RuntimeError("simulator crashed")
        return super()._step(tensordict)


@pytest.mark.slow
@pytest.mark.ray
@pytest.mark.timeout(1800)  # a hang guard only, far above any loaded machine's time
def test_ray_worker_crash_is_an_error_in_the_driver():
    ray = pytest.importorskip("ray")
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import tests/
    env = TransformedEnv(CrashingDoors(4))
    actor = build_actor(GAIL.policy, env)
    collector = build_collector(env, actor, frames_per_batch=64, seed=0,
                                options={"backend": "ray", "num_workers": 2, "memory_per_worker_gb": 1})
    try:
        with pytest.raises(Exception, match="simulator crashed"):
            next(batches(collector))
    finally:
        collector.shutdown()


@pytest.mark.parametrize("name", ["gail_ppo", "infogail_ppo"])
def test_adversarial_recipe_with_rewards_on_the_collectors_env(name, tmp_path):
    tiny = ["total_frames=4096", "frames_per_batch=2048", "num_envs=64", "eval_every=1", "bc_warm_start.updates=5"]
    metrics = run_recipe(name, [*tiny, "collector.rewards_on=workers", f"run_dir={tmp_path}", "progress=false"])
    assert metrics["env_steps"] == 4096 and metrics["updates"] == 2


def test_ppo_recipe_on_worker_processes(tmp_path):
    metrics = run_recipe("ppo", ["total_frames=4096", "frames_per_batch=2048", "num_envs=32", "eval_every=1",
                                 "collector.backend=process", f"run_dir={tmp_path}", "progress=false"])
    assert metrics["env_steps"] == 4096 and metrics["n_episodes"] == 15


def test_dagger_rounds_on_worker_processes(tmp_path):
    metrics = run_recipe("dagger", ["dagger.rounds=1", "dagger.updates_per_round=30", "dagger.frames_per_round=64",
                                    "dagger.num_envs=2", "collector.backend=process", f"run_dir={tmp_path}",
                                    "progress=false"])
    assert metrics["env_steps"] == 64 and metrics["n_episodes"] == 15
