"""ilrl.fast.direct's network calls: a TensorDictModule's network is called on tensors only where
that is what the module computes (the same outputs as the module's own call, bitwise), and the
module itself runs for anything else. The losses and reward transforms that call their networks
this way give what they give through the module's own call, which a no-op hook forces."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import NormalParamExtractor, TensorDictModule
from torchrl.data import Bounded, Categorical
from torchrl.modules import SafeModule, ValueOperator

from ilrl.fast.direct import direct_network, module_output, module_outputs
from ilrl.modules import make_actor, make_discriminator
from ilrl.objectives import BCLoss, DiscriminatorLoss
from ilrl.rewards import DiscriminatorReward


def observations(n: int = 16, dim: int = 4) -> TensorDict:
    gen = torch.Generator().manual_seed(0)
    return TensorDict({"observation": torch.randn(n, dim, generator=gen),
                       "action": torch.randint(3, (n,), generator=gen)}, [n])


def with_stock_call(module: TensorDictModule) -> TensorDictModule:
    """``module`` with a no-op forward hook: direct_network refuses it, so it runs as a module."""
    module.register_forward_hook(lambda *args: None)
    assert direct_network(module) is None
    return module


@pytest.mark.parametrize("network, out_keys", [
    (torch.nn.Linear(4, 2), ["logits"]),
    (torch.nn.Sequential(torch.nn.Linear(4, 6), torch.nn.Tanh(), NormalParamExtractor()), ["loc", "scale"]),
])
def test_module_outputs_equal_the_modules_call(network, out_keys):
    module = TensorDictModule(network, ["observation"], out_keys)
    assert direct_network(module) is network
    data = observations()
    direct = module_outputs(module, data)
    stock = module(data.clone())
    assert list(direct) == out_keys
    assert all(torch.equal(direct[key], stock[key]) for key in out_keys)
    assert torch.equal(module_output(module, data), stock[out_keys[0]])
    assert set(data.keys()) == {"observation", "action"}  # nothing written back


def test_other_modules_run_as_modules():
    data = observations()
    hooked = with_stock_call(TensorDictModule(torch.nn.Linear(4, 2), ["observation"], ["logits"]))
    assert torch.equal(module_output(hooked, data), hooked(data.clone())["logits"])
    safe = SafeModule(torch.nn.Linear(4, 2), ["observation"], ["logits"])
    assert direct_network(safe) is None
    assert torch.equal(module_output(safe, data), safe(data.clone())["logits"])
    value = ValueOperator(torch.nn.Linear(4, 1), in_keys=["observation"])
    assert direct_network(value) is None  # a subclass, unless the caller accepts it
    assert direct_network(value, "state_value", subclasses=(ValueOperator,)) is value.module
    assert direct_network(TensorDictModule(torch.nn.Linear(4, 2), ["observation"], ["a"]), "b") is None


def test_bc_loss_equals_it_through_the_actors_own_call():
    torch.manual_seed(0)
    actor = make_actor(4, Categorical(3))
    data = observations()
    direct = BCLoss(actor, distribution="categorical")(data.clone())
    with_stock_call(actor.module[0])
    stock = BCLoss(actor, distribution="categorical")(data.clone())
    assert set(direct.keys()) == set(stock.keys())
    assert all(torch.equal(direct[key], stock[key]) for key in stock.keys())


def test_tanh_normal_bc_loss_equals_it_through_the_actors_own_call():
    torch.manual_seed(0)
    actor = make_actor(4, Bounded(-1.0, 1.0, shape=(2,)))
    data = observations()
    data["action"] = torch.rand(16, 2) * 1.8 - 0.9
    direct = BCLoss(actor, distribution="tanh_normal")(data.clone())
    with_stock_call(actor.module[0])
    stock = BCLoss(actor, distribution="tanh_normal")(data.clone())
    assert all(torch.equal(direct[key], stock[key]) for key in stock.keys())


def test_discriminator_loss_and_reward_equal_them_through_the_modules_own_call():
    torch.manual_seed(0)
    disc = make_discriminator(4, Categorical(3))
    data = observations()
    batch = TensorDict({"expert": data[:8], "policy": data[8:]}, [])
    sample = data.clone()
    sample["next"] = TensorDict({"reward": torch.zeros(16, 1)}, [16])
    torch.manual_seed(1)
    direct_loss = DiscriminatorLoss(disc)(batch.clone())
    direct_reward = DiscriminatorReward(disc)(sample.clone())["next", "reward"]
    with_stock_call(disc)
    torch.manual_seed(1)  # the gradient penalty's interpolation draws
    stock_loss = DiscriminatorLoss(disc)(batch.clone())
    stock_reward = DiscriminatorReward(disc)(sample.clone())["next", "reward"]
    assert torch.equal(direct_reward, stock_reward)
    assert set(direct_loss.keys()) == set(stock_loss.keys())
    for key in stock_loss.keys():  # the penalty's norm sums its squares in another order
        torch.testing.assert_close(direct_loss[key], stock_loss[key], rtol=1e-6, atol=1e-7, msg=key)


def test_a_stack_of_layers_is_called_layer_by_layer_and_a_later_hook_is_seen():
    # module_outputs calls a Linear/ReLU stack's layers one by one; it reads them afresh on every
    # call, so a hook registered on an inner layer after a first call still runs.
    network = torch.nn.Sequential(torch.nn.Linear(4, 6), torch.nn.ReLU(), torch.nn.Linear(6, 2))
    module = TensorDictModule(network, ["observation"], ["logits"])
    data = observations()
    assert torch.equal(module_output(module, data), module(data.clone())["logits"])
    calls = []
    network[2].register_forward_hook(lambda *args: calls.append(1))
    assert torch.equal(module_output(module, data), module(data.clone())["logits"])
    assert len(calls) == 2  # the direct call and the module's own
