"""DirectSampler writes what the ProbabilisticActor writes, draw for draw, wherever it wraps one."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import InteractionType, set_interaction_type
from torchrl.data import Bounded, Categorical

from ilrl.builders import build_collector
from ilrl.envs import DoorsEnv
from ilrl.fast.direct import DirectSampler
from ilrl.modules import make_actor

OBS = 6


def observations(n: int = 32) -> TensorDict:
    return TensorDict({"observation": torch.randn(n, OBS, generator=torch.Generator().manual_seed(0))}, [n])


def draw(policy, data: TensorDict, seed: int = 3, grad: bool = True) -> TensorDict:
    torch.manual_seed(seed)
    with set_interaction_type(InteractionType.RANDOM), torch.set_grad_enabled(grad):
        return policy(data.clone())


@pytest.mark.parametrize("grad", [True, False])  # a collector samples under no_grad (no autograd Function)
@pytest.mark.parametrize("spec, distribution, latent", [
    (Categorical(4), None, 0),
    (Bounded(-1.0, 1.0, shape=(3,)), "tanh_normal", 0),
    (Bounded(-1.0, 1.0, shape=(3,)), "tanh_normal", 2),
])
def test_random_draws_equal_the_actor_bitwise(spec, distribution, latent, grad):
    torch.manual_seed(0)
    actor = make_actor(OBS, spec, distribution=distribution, latent_dim=latent)
    policy = DirectSampler.wrap(actor)
    assert isinstance(policy, DirectSampler)
    data = observations()
    data["observation"][:4] *= 1e3  # saturated tanh: the safe tanh's clamp decides these actions
    if latent:
        data["latent_code"] = torch.eye(latent)[torch.arange(32) % latent]
    fast, slow = draw(policy, data, grad=grad), draw(actor, data, grad=grad)
    assert set(fast.keys(True, True)) == set(slow.keys(True, True))
    for key in slow.keys(True, True):
        assert torch.equal(fast[key], slow[key]), key


def test_deterministic_interaction_runs_the_actor_itself():
    actor = make_actor(OBS, Bounded(-1.0, 1.0, shape=(2,)))
    policy = DirectSampler.wrap(actor)
    with set_interaction_type(InteractionType.DETERMINISTIC):
        assert torch.equal(policy(observations())["action"], actor(observations())["action"])
    assert list(policy.parameters()) == list(actor.parameters())  # shared, so collectors see updates
    # The actor's parameter names: checkpoints of collectors made with either load into the other.
    assert policy.state_dict().keys() == actor.state_dict().keys()
    policy.load_state_dict(actor.state_dict())


@pytest.mark.parametrize("spec, distribution", [(Bounded(-2.0, 2.0, shape=(2,)), "tanh_normal"),
                                                (Bounded(-1.0, 1.0, shape=(2,)), "normal")])
def test_other_distributions_are_left_as_they_are(spec, distribution):
    actor = make_actor(OBS, spec, distribution=distribution)
    assert DirectSampler.wrap(actor) is actor


def test_a_collector_with_the_sampler_collects_the_actors_batch():
    def collect(wrap: bool) -> TensorDict:
        env = DoorsEnv(batch_size=[8], seed=0)
        torch.manual_seed(0)
        actor = make_actor(225, env.action_spec_unbatched)
        collector = build_collector(env, actor, frames_per_batch=64, total_frames=64, seed=0, direct_sampler=wrap)
        torch.manual_seed(1)
        batch = next(iter(collector))
        collector.shutdown()
        return batch
    fast, slow = collect(True), collect(False)
    for key in ("action", "action_log_prob", ("next", "observation")):
        assert torch.equal(fast[key], slow[key]), key


@pytest.mark.parametrize("activation", ["tanh", "relu"])
def test_the_actor_network_runs_as_plain_layer_calls(activation):
    """DirectSampler calls a make_actor network's layers one by one; the draws above stay bitwise."""
    from torch import nn

    from ilrl.fast.direct import layer_calls, run_layer_calls

    actor = make_actor(OBS, Bounded(-1.0, 1.0, shape=(2,)), distribution="tanh_normal", activation=activation)
    policy = DirectSampler.wrap(actor)
    assert policy._layer_calls is not None
    x = observations()["observation"]
    assert all(torch.equal(a, b) for a, b in zip(run_layer_calls(policy._layer_calls, x), policy.network(x)))
    hooked = nn.Sequential(nn.Linear(2, 2), nn.Tanh())
    hooked[0].register_forward_hook(lambda *args: None)
    assert layer_calls(hooked) is None
    assert layer_calls(nn.Sequential(nn.Linear(2, 2), nn.ELU())) is None  # not a listed activation
