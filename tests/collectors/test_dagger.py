import pytest
import torch
from torchrl.data import LazyTensorStorage, ReplayBuffer

from ilrl.collectors import BetaMixturePolicy, ExpertRelabel, beta_schedule, dagger_round
from ilrl.envs import DoorsEnv
from ilrl.experts import DoorsExpert
from ilrl.modules import make_actor


def test_schedules():
    assert beta_schedule("constant", 5, beta0=0.3) == 0.3
    assert [beta_schedule("linear", i, n_rounds=3) for i in range(4)] == [1.0, 0.5, 0.0, 0.0]
    assert beta_schedule("exponential", 2, beta0=0.8, decay=0.5) == pytest.approx(0.2)
    with pytest.raises(ValueError, match="schedule"):
        beta_schedule("cosine", 0)
    with pytest.raises(ValueError, match="beta0"):
        beta_schedule("constant", 0, beta0=1.5)


def test_mixture_fraction_and_relabel():
    torch.manual_seed(0)
    env = DoorsEnv(batch_size=15)
    learner = make_actor(225, env.action_spec_unbatched)
    buffer = ReplayBuffer(storage=LazyTensorStorage(10_000))
    batch = dagger_round(env, BetaMixturePolicy(learner, DoorsExpert(), beta=0.3), ExpertRelabel(DoorsExpert()),
                         buffer, 15 * 32 * 4)
    assert len(buffer) == 15 * 32 * 4
    assert batch["from_expert"].float().mean().item() == pytest.approx(0.3, abs=0.04)
    # labels are the expert's action on the visited state, whoever acted
    expert_labels = DoorsExpert()(batch.select("observation").clone())["action"]
    assert torch.equal(batch["action"], expert_labels)
    acted_by_expert = batch["from_expert"]
    assert torch.equal(batch["executed_action"][acted_by_expert], batch["action"][acted_by_expert])


def test_beta_one_is_the_expert():
    env = DoorsEnv(batch_size=4)
    mixture = BetaMixturePolicy(make_actor(225, env.action_spec_unbatched), DoorsExpert(), beta=1.0)
    td = mixture(env.reset())
    assert td["from_expert"].all()
    assert torch.equal(td["action"], DoorsExpert()(env.reset())["action"])


def test_raw_observation_expert_sees_what_it_was_trained_on():
    from tensordict import TensorDict

    from ilrl.collectors import RawObservationExpert
    from ilrl.data import ObservationNormalizer

    env = DoorsEnv(batch_size=6)
    raw = env.reset()
    normalizer = ObservationNormalizer.fit(torch.randn(50, 225) * 3 + 1)
    normalised = TensorDict({"observation": normalizer.normalize(raw["observation"])}, [6])
    wrapped = RawObservationExpert(DoorsExpert(), normalizer)(normalised)
    assert torch.equal(wrapped["action"], DoorsExpert()(raw.clone())["action"])
