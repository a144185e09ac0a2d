"""ilrl.imitation.dac's pieces: expert transitions mixed into the actor-critic batches (rewarded by the
sample-time transform), the BC warm start, and the config checks."""

import pytest
import torch
from omegaconf import OmegaConf
from tensordict import TensorDict
from torchrl.data import Bounded, LazyTensorStorage, TensorDictReplayBuffer

from ilrl.data.replay import MixedBatchSampler, mixed_batch, stored_sample
from ilrl.imitation.dac import bc_warm_start, check_dac_config, discriminator_batch
from ilrl.modules import make_actor, make_deterministic_actor


def transitions(n, value, **extra):
    td = TensorDict({
        "observation": torch.full((n, 3), float(value)), "action": torch.zeros(n, 1),
        "next": {"observation": torch.full((n, 3), float(value)), "reward": torch.full((n, 1), -7.0),
                 "done": torch.zeros(n, 1, dtype=torch.bool), "terminated": torch.zeros(n, 1, dtype=torch.bool)},
    }, [n])
    for key, tensor in extra.items():
        td[key] = tensor
    return td


class ObservationReward(torch.nn.Module):
    """A stand-in for DiscriminatorReward: reward = 10 × the first observation feature."""

    def forward(self, td):
        td["next", "reward"] = 10 * td["observation"][:, :1]
        return td


def buffers(reward):
    agent = TensorDictReplayBuffer(storage=LazyTensorStorage(50), batch_size=20, transform=reward)
    agent.extend(transitions(50, 0.0, action_log_prob=torch.zeros(50)))  # collector-only entry
    expert = TensorDictReplayBuffer(storage=LazyTensorStorage(40), batch_size=7)
    expert.extend(transitions(40, 1.0, episode=torch.arange(40)))  # demonstration-only entry
    return agent, expert


def test_expert_mix_puts_expert_rows_rewarded_at_sample_time_in_the_batch():
    reward = ObservationReward()
    agent, expert = buffers(reward)
    batch = MixedBatchSampler(agent, expert, batch_size=20, expert_fraction=0.25, agent_reward=reward, expert_reward=reward).sample()
    assert batch.shape == (20,)
    is_expert = batch["observation"][:, 0] == 1.0
    assert int(is_expert.sum()) == 5 and bool(is_expert[-5:].all())
    # both parts rewarded by the transform, none keeps the stored -7
    assert torch.equal(batch["next", "reward"][:, 0], 10 * is_expert.float())
    assert "episode" not in batch.keys() and "action_log_prob" not in batch.keys()  # common entries only


def test_expert_mix_zero_is_the_plain_buffer_sample_and_one_is_all_expert():
    reward = ObservationReward()
    agent, expert = buffers(reward)
    torch.manual_seed(0)
    plain = MixedBatchSampler(agent, expert, batch_size=20, expert_fraction=0.0, agent_reward=reward, expert_reward=reward).sample()
    torch.manual_seed(0)
    assert torch.equal(plain["observation"], agent.sample()["observation"]) and "action_log_prob" in plain.keys()
    only = MixedBatchSampler(agent, expert, batch_size=20, expert_fraction=1.0, agent_reward=reward, expert_reward=reward).sample()
    assert only.shape == (20,) and bool((only["observation"] == 1.0).all())
    with pytest.raises(ValueError, match="expert_fraction"):
        MixedBatchSampler(agent, expert, batch_size=20, expert_fraction=1.5)
    with pytest.raises(TypeError, match="agent_reward"):
        MixedBatchSampler(agent, expert, batch_size=20, agent_reward="ten")


def test_stored_sample_draws_the_rows_buffer_sample_draws_without_the_transform():
    reward = ObservationReward()
    agent = TensorDictReplayBuffer(storage=LazyTensorStorage(50), batch_size=20, transform=reward)
    data = transitions(50, 0.0)
    data["observation"] = torch.arange(150.0).reshape(50, 3)  # every row distinct
    agent.extend(data)
    torch.manual_seed(3)
    sampled = agent.sample()
    torch.manual_seed(3)
    stored = stored_sample(agent)
    assert torch.equal(stored["observation"], sampled["observation"])
    assert bool((stored["next", "reward"] == -7.0).all())  # the stored reward: no transform ran
    assert torch.equal(stored["index"], sampled["index"]) and stored_sample(agent, 5).shape == (5,)
    torch.manual_seed(3)
    batch = MixedBatchSampler(agent, agent, batch_size=20, expert_fraction=0.0, agent_reward=reward).sample()
    assert (batch == sampled).all()  # what buffer.sample() returns


def test_mixed_batch_names_a_missing_entry_and_rewards_each_half():
    agent = transitions(4, 0.0)
    expert = transitions(2, 1.0).exclude(("next", "terminated"))
    with pytest.raises(KeyError, match="expert rows lack .*terminated"):
        mixed_batch(agent, expert)
    sqil = mixed_batch(transitions(4, 0.0), transitions(2, 1.0), agent_reward=0.0, expert_reward=1.0)
    assert sqil["next", "reward"].flatten().tolist() == [0.0] * 4 + [1.0] * 2
    with pytest.raises(ValueError, match="flat batches"):
        mixed_batch(transitions(4, 0.0).reshape(2, 2), transitions(2, 1.0))


def bc_data(n=256):
    observation = torch.randn(n, 3)
    action = torch.tanh(observation[:, :1]) * 1.5  # inside the [-2, 2] box
    return TensorDict({"observation": observation, "action": action}, [n])


class BoxEnv:
    action_spec_unbatched = Bounded(-2.0, 2.0, shape=(1,))


@pytest.mark.parametrize("kind", ["stochastic", "deterministic"])
def test_bc_warm_start_fits_the_demonstrations(kind):
    torch.manual_seed(0)
    spec = BoxEnv.action_spec_unbatched
    actor = (make_actor(3, spec, hidden_sizes=[32], activation="relu", distribution="tanh_normal")
             if kind == "stochastic" else make_deterministic_actor(3, spec, hidden_sizes=[32]))
    data = bc_data()

    def error():
        with torch.no_grad():
            if kind == "stochastic":
                predicted = actor.module[0](data.select("observation").clone())["loc"]
                predicted = torch.tanh(predicted) * 2.0  # the tanh-Gaussian's mode on the box
            else:
                predicted = actor(data.select("observation").clone())["action"]
        return (predicted - data["action"]).pow(2).mean().item()

    before = [p.detach().clone() for p in actor.parameters()]
    start = error()
    bc_warm_start(actor, data, BoxEnv(), updates=300, lr=3e-3, batch_size=64)
    assert any(not torch.equal(a, b) for a, b in zip(before, actor.parameters()))
    assert error() < 0.2 * start


def config(**overrides):
    base = {"method": "gail", "expert_mix": 0.0, "airl": {"reward": "f"}}
    return OmegaConf.create({**base, **overrides})


def test_config_checks():
    check_dac_config(config(), "td3")
    check_dac_config(config(method="airl"), "sac")
    with pytest.raises(ValueError, match=r"method=airl.*generator=td3"):
        check_dac_config(config(method="airl"), "td3")
    with pytest.raises(ValueError, match="method must be"):
        check_dac_config(config(method="vail"), "sac")
    with pytest.raises(ValueError, match="airl.reward"):
        check_dac_config(config(method="airl", airl={"reward": "logits"}), "sac")
    with pytest.raises(ValueError, match="expert_mix"):
        check_dac_config(config(expert_mix=-0.1), "sac")


def test_discriminator_batch_holds_the_same_rows_with_only_the_keys_asked_for():
    agent = TensorDictReplayBuffer(storage=LazyTensorStorage(50), batch_size=20, transform=ObservationReward())
    expert = TensorDictReplayBuffer(storage=LazyTensorStorage(30), batch_size=20)
    data = transitions(50, 0.0)
    data["observation"] = torch.arange(150.0).reshape(50, 3)
    agent.extend(data)
    expert.extend(transitions(30, 1.0))
    torch.manual_seed(4)
    full = discriminator_batch(expert, agent)
    torch.manual_seed(4)
    lean = discriminator_batch(expert, agent, ["observation", "action"])
    for group in ("expert", "policy"):
        assert sorted(lean[group].keys()) == ["action", "observation"]
        assert (lean[group] == full[group].select("observation", "action")).all()
    assert "next" in full["policy"].keys() and bool((full["policy", "next", "reward"] == -7.0).all())


@pytest.mark.parametrize("n, batch_size", [(256, 64), (40, 64)])
def test_bc_warm_start_of_a_stochastic_actor_is_pretrain_bc_drawing_min_batch_rows(n, batch_size):
    """The stochastic path runs ilrl.objectives.bc.pretrain_bc: the same updates as Adam steps of
    BCLoss on ``gather_rows(data, torch.randint(n, (min(batch_size, n),)))`` (the DAC recipes'
    warm start), bit for bit, also when the demonstrations are fewer than a batch."""
    from ilrl.builders import build_bc_loss
    from ilrl.data.rows import gather_rows
    from ilrl.objectives.training import adam, optimizer_step

    spec = BoxEnv.action_spec_unbatched
    data = bc_data(n)
    actors = []
    for _ in range(2):
        torch.manual_seed(0)
        actors.append(make_actor(3, spec, hidden_sizes=[16], activation="relu", distribution="tanh_normal"))
    torch.manual_seed(1)
    bc_warm_start(actors[0], data, BoxEnv(), updates=20, lr=3e-3, batch_size=batch_size)
    torch.manual_seed(1)
    loss, optimizer = build_bc_loss({}, actors[1], BoxEnv()), adam(actors[1].parameters(), lr=3e-3)
    for step in range(20):
        optimizer_step(loss(gather_rows(data, torch.randint(n, (min(batch_size, n),)))), optimizer, step=step)
    for a, b in zip(actors[0].parameters(), actors[1].parameters(), strict=True):
        assert torch.equal(a, b)


def test_bc_warm_start_rejects_bad_input():
    actor = make_deterministic_actor(3, BoxEnv.action_spec_unbatched, hidden_sizes=[8])
    with pytest.raises(TypeError, match="demonstrations"):
        bc_warm_start(actor, bc_data(8).reshape(2, 4), BoxEnv(), updates=1, lr=1e-3)
    with pytest.raises(ValueError, match="batch_size"):
        bc_warm_start(actor, bc_data(8), BoxEnv(), updates=1, lr=1e-3, batch_size=0)


def test_expert_transitions_add_the_indicator_and_the_absorbing_loops():
    from ilrl.envs.transforms import AbsorbingStateTransform
    from ilrl.imitation.dac import expert_transitions

    demos = transitions(5, 2.0)
    demos["next", "terminated"][-1] = True
    demos["next", "done"][-1] = True
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(5))
    buffer.extend(demos)
    plain, same = expert_transitions(buffer)
    assert plain is same and plain["observation"].shape == (5, 3)
    observed, expert = expert_transitions(buffer, absorbing=AbsorbingStateTransform(indicator=10.0))
    assert observed["observation"].shape == (5, 4) and (observed["observation"][:, -1] == 0).all()
    assert expert.shape == (6,) and expert["next", "absorbing"][-2:].all()  # into the absorbing state, its loop
    assert (expert["observation"][-1] == torch.tensor([0.0, 0.0, 0.0, 10.0])).all()
    with pytest.raises(KeyError, match=r"terminated"):
        expert_transitions(demos.exclude(("next", "terminated")))
    with pytest.raises(TypeError, match="demonstrations"):
        expert_transitions(demos.reshape(1, 5))


def test_build_dac_env_appends_the_absorbing_indicator():
    from ilrl.imitation.dac import build_dac_env

    plain = build_dac_env("gym:InvertedPendulum-v5", num_envs=1, seed=0)
    marked = build_dac_env("gym:InvertedPendulum-v5", num_envs=1, seed=0, absorbing_indicator=10.0)
    first, second = plain.reset()["observation"], marked.reset()["observation"]
    assert second.shape[-1] == first.shape[-1] + 1 and torch.equal(second[..., :-1], first)
    assert (second[..., -1] == 0).all()


def test_discriminator_batch_with_a_policy_carries_its_current_log_prob():
    from ilrl.imitation.adversarial import policy_log_prob

    actor = make_actor(3, BoxEnv.action_spec_unbatched, hidden_sizes=[8], distribution="tanh_normal")
    agent, expert = buffers(ObservationReward())
    torch.manual_seed(2)
    pair = discriminator_batch(expert, agent, policy=actor)
    for group in ("expert", "policy"):
        expected = policy_log_prob(actor, pair[group].exclude("action_log_prob"))
        assert torch.equal(pair[group, "action_log_prob"], expected)
    with pytest.raises(ValueError, match="action"):
        discriminator_batch(expert, agent, ["observation"], policy=actor)
