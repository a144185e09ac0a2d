"""Noisy demonstration sets: exact noise rates, units, metadata, no label in the data, determinism
and the Gaussian-action variant (the zoo builder: tests/experts/test_zoo_noisy.py)."""

import pytest
import torch

from ilrl.data import (
    collect_demonstrations,
    gaussian_action_noise,
    load_demonstrations,
    mix_demonstrations,
    noise_count,
    save_demonstrations,
    source_of_transitions,
    validate_demonstrations,
)
from ilrl.data.validate import DemonstrationError, as_tensordict, episode_bounds
from ilrl.envs import DoorsEnv
from ilrl.evaluation import UniformRandomPolicy
from ilrl.experts import DoorsExpert


@pytest.fixture(scope="module")
def sources():
    """Doors: 12 expert episodes (384 transitions) and two random-policy sources of 8 episodes,
    each tagged in an extra field (same key everywhere) so the tests can tell rows apart."""
    env = DoorsEnv(batch_size=12)
    expert = as_tensordict(collect_demonstrations(env, DoorsExpert(), 12))
    random = UniformRandomPolicy(env.action_spec_unbatched)
    others = {f"random{i}": as_tensordict(collect_demonstrations(DoorsEnv(batch_size=8), random, 8)) for i in (1, 2)}
    for tag, td in enumerate([expert, *others.values()]):
        td.set("tag", torch.full((td.shape[0],), tag))
    return expert, others


@pytest.mark.parametrize("rate", [0.0, 0.1, 0.2, 0.3, 0.4])
def test_noise_rate_is_exact(sources, rate):
    expert, others = sources
    mixed = mix_demonstrations(expert, others, noise_rate=rate, n_expert_samples=252, seed=0)
    td = mixed[:]
    n_noise = int((td["tag"] > 0).sum())
    assert int((td["tag"] == 0).sum()) == 252 and n_noise == noise_count(rate, 252)
    assert abs(n_noise / len(td) - rate) <= 0.5 / len(td)  # exact up to rounding one sample
    assert mixed.metadata["noise"]["realised_noise_rate"] == n_noise / len(td)
    if rate in (0.0, 0.1, 0.3):  # 252·η/(1-η) is an integer: 0, 28, 108
        assert n_noise / len(td) == pytest.approx(rate, abs=1e-12)


def test_counts_definitions():
    assert [noise_count(r, 10000) for r in (0.0, 0.1, 0.2, 0.3, 0.4)] == [0, 1111, 2500, 4286, 6667]
    # RIL-Co's code: 5 snapshots x 200, 500, 1000, 1500 samples beside 10,000 expert ones
    assert [noise_count(r, 10000, "ril_co") for r in (0.0, 0.1, 0.2, 0.3, 0.4)] == [0, 1000, 2500, 5000, 7500]
    assert noise_count(0.4, 5000, "ril_co") == 3750
    with pytest.raises(ValueError, match="ril_co"):
        noise_count(0.25, 100, "ril_co")
    with pytest.raises(ValueError, match="noise_rate"):
        noise_count(1.0, 100)


def test_metadata_records_the_mix_and_the_data_carries_no_label(sources):
    expert, others = sources
    mixed = mix_demonstrations(expert.exclude("tag"), {k: v.exclude("tag") for k, v in others.items()},
                               noise_rate=0.4, n_expert_samples=240, seed=3, metadata={"env_name": "doors"})
    td = as_tensordict(mixed)  # what a learner reads (the buffer's own "index" aside)
    assert set(td.keys(True, True)) == set(expert.exclude("tag").keys(True, True))  # no field added
    noise = mixed.metadata["noise"]
    assert noise["counts"] == {"expert": 240, "random1": 80, "random2": 80}
    assert noise["noise_rate"] == 0.4 and noise["seed"] == 3 and noise["unit"] == "segment"
    assert noise["source_names"] == ["expert", "random1", "random2"] and mixed.metadata["env_name"] == "doors"
    assert len(noise["episode_sources"]) == td["episode"].max().item() + 1
    # neither order nor ids give the expert part away: its episodes are spread over the ids
    expert_ids = [i for i, s in enumerate(noise["episode_sources"]) if s == 0]
    assert expert_ids != list(range(len(expert_ids)))


def test_episode_sources_name_each_rows_source(sources):
    expert, others = sources
    mixed = mix_demonstrations(expert, others, noise_rate=0.3, n_expert_samples=200, unit="transition", seed=1)
    td = mixed[:]
    recorded = torch.tensor(mixed.metadata["noise"]["episode_sources"])[td["episode"]]
    assert torch.equal(recorded, td["tag"])
    assert torch.equal(source_of_transitions(td, mixed.metadata), td["tag"])
    assert source_of_transitions(td, {}) is None  # not a mix


@pytest.mark.parametrize("unit", ["segment", "trajectory", "transition"])
def test_units_stay_valid_demonstrations(sources, unit, tmp_path):
    expert, others = sources
    mixed = mix_demonstrations(expert, others, noise_rate=0.4, n_expert_samples=200, unit=unit,
                               segment_length=10, seed=0)
    td = mixed[:]
    validate_demonstrations(mixed)  # chained observations, done = terminated | truncated, ends on done
    lengths = [b - a for a, b in episode_bounds(td["episode"])]
    noisy = [n for n, s in zip(lengths, mixed.metadata["noise"]["episode_sources"]) if s > 0]
    if unit == "segment":
        assert max(noisy) <= 10
    elif unit == "transition":
        assert set(noisy) == {1}
    else:
        assert max(noisy) == 32  # Doors episodes are 32 steps; one of them is cut to fit
    # a piece cut where its episode went on is a truncation, never a termination
    assert not (td["next", "terminated"] & td["next", "truncated"]).any()
    loaded = load_demonstrations(save_demonstrations(mixed, tmp_path / unit))
    assert loaded.metadata["noise"]["counts"] == mixed.metadata["noise"]["counts"]


def test_expert_part_is_the_same_for_every_rate_and_seed(sources):
    """The first n_expert expert transitions in episode order (whole episodes, the last one cut)."""
    expert, others = sources
    rows = expert.clone().set("tag", torch.arange(expert.shape[0]))  # a row id for each expert row
    others = {k: v.clone().set("tag", torch.full((v.shape[0],), -1)) for k, v in others.items()}
    for rate, seed in ((0.0, 0), (0.4, 5)):
        td = mix_demonstrations(rows, others, noise_rate=rate, n_expert_samples=100, seed=seed)[:]
        assert sorted(td["tag"][td["tag"] >= 0].tolist()) == list(range(100))


def test_deterministic_given_the_seed(sources):
    expert, others = sources
    a, b, c = (mix_demonstrations(expert, others, noise_rate=0.4, n_expert_samples=200, seed=s)[:] for s in (7, 7, 8))
    assert (a == b).all()
    assert a.shape != c.shape or not (a == c).all()


def test_errors_name_the_problem(sources):
    expert, others = sources
    with pytest.raises(DemonstrationError, match="random1 holds 64 transitions, 200 were asked"):
        mix_demonstrations(expert, {"random1": others["random1"][:64]}, noise_rate=0.4, n_expert_samples=300)
    with pytest.raises(DemonstrationError, match="fields"):
        mix_demonstrations(expert, {"r": others["random1"].exclude("tag")}, noise_rate=0.2, seed=0)
    with pytest.raises(ValueError, match="unit"):
        mix_demonstrations(expert, others, noise_rate=0.2, unit="episode")
    with pytest.raises(ValueError, match="'expert' names"):
        mix_demonstrations(expert, {"expert": expert}, noise_rate=0.2)


def test_gaussian_action_noise_is_clipped_and_seeded():
    td = as_tensordict(collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2))
    with pytest.raises(DemonstrationError, match="continuous"):
        gaussian_action_noise(td, 0.1)
    from tensordict import TensorDict

    clean = TensorDict({"action": torch.full((4000, 2), 0.9)}, [4000])
    noisy = gaussian_action_noise(clean, 0.3, low=-1.0, high=1.0, generator=torch.Generator().manual_seed(0))
    assert noisy["action"].max() <= 1.0 and (noisy["action"] == 1.0).float().mean() > 0.3  # clipped mass
    unclipped = gaussian_action_noise(clean, 0.3, generator=torch.Generator().manual_seed(0))
    assert (unclipped["action"] - 0.9).std().item() == pytest.approx(0.3, rel=0.05)
    assert torch.equal(clean["action"], torch.full((4000, 2), 0.9))  # the input is not modified


def test_demonstrator_labels_only_on_request(sources, tmp_path):
    """demonstrator_key writes each transition's source index (VILD's k) and nothing else changes;
    without it the set has no such field (RIL-Co's label-free sets)."""
    expert, others = sources
    plain = mix_demonstrations(expert, others, noise_rate=0.4, n_expert_samples=252, seed=3)
    labelled = mix_demonstrations(expert, others, noise_rate=0.4, n_expert_samples=252, seed=3,
                                  demonstrator_key="demonstrator")
    td = labelled[:]
    assert "demonstrator" not in plain[:].keys() and plain.metadata["noise"]["demonstrator_key"] is None
    assert torch.equal(td["demonstrator"], td["tag"])  # the source index: 0 expert, i the i-th source
    assert torch.equal(td["demonstrator"], source_of_transitions(td, labelled.metadata))
    assert torch.equal(td.exclude("demonstrator")["action"], plain[:]["action"])
    reloaded = load_demonstrations(save_demonstrations(labelled, tmp_path / "labelled"))
    assert torch.equal(reloaded[:]["demonstrator"], td["demonstrator"])
    with pytest.raises(DemonstrationError, match="already hold a 'tag' field"):
        mix_demonstrations(expert, others, noise_rate=0.4, n_expert_samples=252, demonstrator_key="tag")
