"""ObservationNormalizer: fitted statistics, constant features, transform == apply_to, persistence."""

import io
import json

import pytest
import torch
from tensordict import TensorDict

from ilrl.data.normalize import ObservationNormalizer
from ilrl.envs.make import make_env


def test_fit_on_known_tensor():
    observations = torch.tensor([[1.0, 10.0], [3.0, 20.0], [5.0, 30.0], [7.0, 40.0]])
    normalizer = ObservationNormalizer.fit(observations)
    assert torch.allclose(normalizer.loc, torch.tensor([4.0, 25.0]))
    # population std (correction=0): sqrt(mean of squared deviations)
    assert torch.allclose(normalizer.scale, torch.tensor([5.0**0.5, 125.0**0.5]))
    normed = normalizer.normalize(observations)
    assert torch.allclose(normed.mean(0), torch.zeros(2), atol=1e-6)
    assert torch.allclose(normed.std(0, correction=0), torch.ones(2), atol=1e-6)
    assert normalizer.loc.dtype == normalizer.scale.dtype == torch.float32


def test_fit_on_demonstration_tensordict_reads_observation_over_all_batch_dims():
    observations = torch.randn(3, 5, 4, generator=torch.Generator().manual_seed(0)) * 3 + 1
    demos = TensorDict({"observation": observations, "next": {"observation": observations + 100}}, [3, 5])
    normalizer = ObservationNormalizer.fit(demos)
    flat = observations.reshape(15, 4)
    assert torch.allclose(normalizer.loc, flat.mean(0))
    assert torch.allclose(normalizer.scale, flat.std(0, correction=0))


def test_constant_features_are_centred_not_blown_up():
    # columns: a wall cell, a cell the expert never visits, a varying feature
    observations = torch.tensor([[-1.0, 0.0, 1.0], [-1.0, 0.0, 3.0], [-1.0, 0.0, 5.0]])
    normalizer = ObservationNormalizer.fit(observations)
    assert torch.equal(normalizer.scale[:2], torch.ones(2))
    learner_visits = torch.tensor([[-1.0, 1.0, 3.0]])  # a cell the expert never visited
    normed = normalizer.normalize(learner_visits)
    assert torch.isfinite(normed).all()
    assert torch.allclose(normed, torch.tensor([[0.0, 1.0, 0.0]]))


def test_min_std_threshold():
    observations = torch.tensor([[0.0, 0.0], [0.01, 1.0]])  # stds 0.005 and 0.5
    assert torch.allclose(
        ObservationNormalizer.fit(observations, min_std=1e-2).scale, torch.tensor([1.0, 0.5])
    )
    assert torch.allclose(
        ObservationNormalizer.fit(observations, min_std=1e-3).scale, torch.tensor([0.005, 0.5])
    )


def test_doors_expert_data_normalises_finitely():
    demos = make_env("doors", num_envs=15, seed=0).rollout(32)
    normalizer = ObservationNormalizer.fit(demos)
    assert (normalizer.scale > 0).all()
    assert torch.isfinite(normalizer.apply_to(demos)["next", "observation"]).all()


def test_transform_equals_apply_to():
    demos = make_env("doors", num_envs=15, seed=0).rollout(32)
    normalizer = ObservationNormalizer.fit(demos)
    raw = make_env("doors", num_envs=5, seed=3).rollout(10)
    env = make_env("doors", num_envs=5, seed=3, normalizer=normalizer)
    # Replay the raw rollout's actions so both runs visit the same states.
    actions = iter(raw["action"].unbind(1))
    online = env.rollout(10, policy=lambda td: td.set("action", next(actions)))
    offline = normalizer.apply_to(raw)
    assert torch.equal(online["observation"], offline["observation"])
    assert torch.equal(online["next", "observation"], offline["next", "observation"])
    # The transform used as a plain module on a TensorDict gives the same numbers too.
    transformed = normalizer.as_transform()(raw.select("observation").clone())
    assert torch.equal(transformed["observation"], offline["observation"])


def test_apply_to_leaves_input_and_other_keys_alone():
    normalizer = ObservationNormalizer(torch.tensor([1.0, 2.0]), torch.tensor([2.0, 4.0]))
    batch = TensorDict({"observation": torch.tensor([[3.0, 6.0]]), "action": torch.tensor([[0.5]])}, [1])
    out = normalizer.apply_to(batch)  # no ("next", "observation"): skipped, not an error
    assert torch.equal(out["observation"], torch.tensor([[1.0, 1.0]]))
    assert torch.equal(batch["observation"], torch.tensor([[3.0, 6.0]]))
    assert out["action"] is batch["action"]
    nested = TensorDict({"expert": {"observation": torch.tensor([[3.0, 6.0]])}}, [1])
    out = normalizer.apply_to(nested, in_keys=[("expert", "observation")])
    assert torch.equal(out["expert", "observation"], torch.tensor([[1.0, 1.0]]))


def test_state_dict_round_trip():
    normalizer = ObservationNormalizer.fit(torch.randn(50, 6, generator=torch.Generator().manual_seed(1)))
    buffer = io.BytesIO()
    torch.save(normalizer.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer)
    assert set(state) == {"loc", "scale"}
    fresh = ObservationNormalizer(torch.zeros(6), torch.ones(6))
    fresh.load_state_dict(state)
    rebuilt = ObservationNormalizer.from_state_dict(state)
    for other in (fresh, rebuilt):
        assert torch.equal(other.loc, normalizer.loc) and torch.equal(other.scale, normalizer.scale)


def test_dict_round_trip_through_json():
    normalizer = ObservationNormalizer.fit(torch.randn(50, 3, generator=torch.Generator().manual_seed(2)))
    restored = ObservationNormalizer.from_dict(json.loads(json.dumps(normalizer.to_dict())))
    assert torch.equal(restored.loc, normalizer.loc) and torch.equal(restored.scale, normalizer.scale)


def test_invalid_inputs():
    with pytest.raises(ValueError, match="same shape"):
        ObservationNormalizer(torch.zeros(2), torch.ones(3))
    with pytest.raises(ValueError, match="positive"):
        ObservationNormalizer(torch.zeros(2), torch.tensor([1.0, 0.0]))
    with pytest.raises(ValueError, match="zero observations"):
        ObservationNormalizer.fit(torch.zeros(0, 3))
    with pytest.raises(ValueError, match="non-finite"):
        ObservationNormalizer.fit(torch.tensor([[float("nan")]]))
