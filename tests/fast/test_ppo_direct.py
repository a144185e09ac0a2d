"""PPOUpdater's direct path computes what torchrl's ClipPPOLoss computes: the same losses,
diagnostics and gradients (bitwise, under the same seed), the same updates, and it falls back to
ClipPPOLoss for the configurations, layouts and batches it does not reproduce."""

from __future__ import annotations

import warnings

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import InteractionType, TensorDictModule, set_interaction_type
from torchrl.envs import TransformedEnv
from torchrl.modules import ValueOperator
from torchrl.objectives import ClipPPOLoss

from ilrl.envs import DoorsEnv, LaneEnv, LatentCodeTransform
from ilrl.fast.ppo import DirectPPOLoss
from ilrl.modules import make_actor, make_value
from ilrl.modules.doors import DoorsEgocentricEncoder
from ilrl.rl import PPOUpdater

warnings.filterwarnings("ignore", category=UserWarning, module="torchrl")

# name: (env, latent code dim, Doors encoder); Doors is categorical on 225 cells, Lane a tanh-Gaussian
CASES = {
    "doors": ("doors", 0, False),
    "doors_encoder": ("doors", 0, True),
    "doors_latent": ("doors", 3, False),
    "lane": ("lane", 0, False),
    "lane_latent": ("lane", 2, False),
}
ENVS, STEPS, MINIBATCH = 4, 32, 64


def make_env(case: str):
    name, latent_dim, _ = CASES[case]
    env = DoorsEnv(batch_size=ENVS) if name == "doors" else LaneEnv(batch_size=ENVS, seed=0)
    return TransformedEnv(env, LatentCodeTransform(latent_dim, seed=0)) if latent_dim else env


def networks(case: str, seed: int = 0):
    _, latent_dim, encoder = CASES[case]
    env = make_env(case)
    obs_dim = env.observation_spec["observation"].shape[-1]
    torch.manual_seed(seed)
    actor = make_actor(obs_dim, env.action_spec_unbatched, latent_dim=latent_dim,
                       encoder=DoorsEgocentricEncoder() if encoder else None)
    critic = make_value(obs_dim, latent_dim=latent_dim, encoder=DoorsEgocentricEncoder() if encoder else None)
    return actor, critic


def make_ppo(case: str, direct: bool = True, **kwargs) -> PPOUpdater:
    actor, critic = networks(case)
    return PPOUpdater(actor, critic, direct=direct, minibatch_size=MINIBATCH, **{"epochs": 2, **kwargs})


def rollout(case: str, actor, seed: int = 0) -> TensorDict:
    """A [envs, steps] batch collected by ``actor`` as a collector does (random actions); Lane's
    first steps are pushed onto the box's edges, where the loss's safe atanh clamps."""
    torch.manual_seed(seed)
    with torch.no_grad(), set_interaction_type(InteractionType.RANDOM):
        batch = make_env(case).rollout(STEPS, actor, break_when_any_done=False)
    if CASES[case][0] == "lane":
        batch["action"][:, :2] = 1.0
        batch["action"][:, 2:4, 0] = -1.0
    return batch


def minibatch(case: str, ppo: PPOUpdater, seed: int = 0) -> TensorDict:
    batch = rollout(case, ppo.actor, seed)
    with torch.no_grad():
        ppo.advantage(batch)
    return batch.reshape(-1)[torch.randperm(ENVS * STEPS, generator=torch.Generator().manual_seed(seed))[:MINIBATCH]]


def gradients(loss: ClipPPOLoss, out: TensorDict) -> list[torch.Tensor | None]:
    loss.zero_grad(set_to_none=True)
    sum(value for name, value in out.items() if name.startswith("loss_")).backward()
    grads = [None if p.grad is None else p.grad.clone() for p in loss.parameters()]
    loss.zero_grad(set_to_none=True)
    return grads


def assert_same_as_clipppoloss(direct: DirectPPOLoss, loss: ClipPPOLoss, data: TensorDict) -> None:
    """Same output keys in the same order, bitwise equal values and gradients, and the same random
    numbers drawn (the tanh-Gaussian's entropy estimate)."""
    torch.manual_seed(11)
    ours = direct(data.clone())
    after_ours = torch.get_rng_state()
    torch.manual_seed(11)
    theirs = loss(data.clone())
    assert torch.equal(after_ours, torch.get_rng_state())
    assert list(ours.keys()) == list(theirs.keys())
    for name in theirs.keys():
        assert ours[name].shape == theirs[name].shape, name
        assert torch.equal(ours[name], theirs[name]), name
    assert ours["loss_objective"].requires_grad
    for i, (a, b) in enumerate(zip(gradients(loss, ours), gradients(loss, theirs))):
        assert (a is None) == (b is None), i
        if a is not None:
            assert torch.equal(a, b), i


@pytest.mark.parametrize("entropy_coeff", [0.01, 0.0])
@pytest.mark.parametrize("case", sorted(CASES))
def test_losses_and_gradients_equal_clipppoloss(case, entropy_coeff):
    ppo = make_ppo(case, entropy_coeff=entropy_coeff)
    assert isinstance(ppo.direct, DirectPPOLoss)
    data = minibatch(case, ppo)
    assert ppo.direct.applies_to(data)
    assert_same_as_clipppoloss(ppo.direct, ppo.loss, data)
    keys = list(ppo.losses(data).keys())
    assert keys == ["loss_objective", "clip_fraction", "kl_approx", "entropy", "loss_entropy", "loss_critic",
                    "explained_variance", "ESS", "max_ratio", "mean_ratio"]


def test_after_updates_the_ratios_move_and_still_match():
    """Past the first minibatch the policy differs from the collecting one: ratios away from 1,
    clipped samples, a non-zero KL estimate."""
    for case in ("doors", "lane"):
        ppo = make_ppo(case, lr=3e-3)
        batch = rollout(case, ppo.actor)
        ppo.update(batch.clone())
        with torch.no_grad():
            ppo.advantage(batch)
        data = batch.reshape(-1)[:MINIBATCH]
        out = ppo.direct(data)
        assert out["clip_fraction"] > 0 and out["kl_approx"] != 0
        assert_same_as_clipppoloss(ppo.direct, ppo.loss, data)


@pytest.mark.parametrize(
    "options",
    [
        {"entropy_bonus": False},
        {"clip_epsilon": (0.1, 0.3)},
        {"loss_critic_type": "l2", "critic_coeff": 1.0, "normalize_advantage": False},
        {"critic_coeff": 0.0},  # no critic term at all
        {"log_explained_variance": False},
    ],
    ids=["no_entropy_bonus", "asymmetric_clip", "l2_critic", "no_critic", "no_explained_variance"],
)
@pytest.mark.parametrize("case", ["doors", "lane"])
def test_other_clipppoloss_settings_are_reproduced(case, options):
    actor, critic = networks(case)
    loss = ClipPPOLoss(actor, critic, **{"entropy_coeff": 0.01, "critic_coeff": 0.5, "normalize_advantage": True,
                                         **options})
    direct = DirectPPOLoss.build(loss)
    assert direct is not None
    ppo = make_ppo(case)
    assert_same_as_clipppoloss(direct, loss, minibatch(case, ppo))


@pytest.mark.parametrize("diagnostics", ["minibatch", "epoch"])
@pytest.mark.parametrize("case", ["doors", "lane_latent"])
def test_update_follows_clipppoloss_updates(case, diagnostics):
    """Full PPOUpdater.update calls from the same seed: the same weights, bitwise, and the same
    statistics (every minibatch's diagnostics) or the same loss statistics and diagnostics keys
    (the last minibatch's of each epoch); the direct updater never calls ClipPPOLoss."""
    direct, reference = make_ppo(case, diagnostics=diagnostics), make_ppo(case, direct=False)
    assert direct.direct is not None and reference.direct is None
    calls = []
    direct.loss.register_forward_pre_hook(lambda *args: calls.append(1))
    for step in range(2):
        batch = rollout(case, direct.actor, seed=step)
        torch.manual_seed(100 + step)
        ours = direct.update(batch.clone())
        torch.manual_seed(100 + step)
        theirs = reference.update(batch.clone())
        if diagnostics == "minibatch":
            assert ours == theirs
        else:
            assert ours.keys() == theirs.keys()
            assert all(ours[k] == theirs[k] for k in theirs if k.startswith("loss"))
    assert not calls
    ours, theirs = direct.state_dict(), reference.state_dict()
    assert ours["loss"].keys() == theirs["loss"].keys()
    assert all(torch.equal(ours["loss"][k], theirs["loss"][k]) for k in theirs["loss"])
    assert ours["optimizer"]["param_groups"] == theirs["optimizer"]["param_groups"]
    for index, state in theirs["optimizer"]["state"].items():
        assert all(torch.equal(ours["optimizer"]["state"][index][k], v) for k, v in state.items())


def test_parameters_and_checkpoints_are_clipppoloss_ones():
    ppo = make_ppo("doors")
    assert [id(p) for p in ppo.optimizer.param_groups[0]["params"]] == [id(p) for p in ppo.loss.parameters()]
    again = make_ppo("doors", direct=False)
    again.load_state_dict(ppo.state_dict())  # the same layout either way
    assert ppo.state_dict()["loss"].keys() == again.state_dict()["loss"].keys()


def test_from_config_takes_direct():
    actor, critic = networks("doors")
    assert PPOUpdater.from_config(actor, critic, {"minibatch_size": 32}).direct is not None
    assert PPOUpdater.from_config(actor, critic, {"minibatch_size": 32, "direct": False}).direct is None


# -- fallbacks -------------------------------------------------------------------------------------


def test_unsupported_distributions_fall_back():
    env = LaneEnv(batch_size=ENVS)
    for kwargs in ({"distribution": "normal"},):
        actor = make_actor(8, env.action_spec_unbatched, **kwargs)
        assert PPOUpdater(actor, make_value(8)).direct is None
    from torchrl.data import Bounded

    off_box = make_actor(8, Bounded(-2.0, 0.5, shape=(2,)), distribution="tanh_normal")
    assert PPOUpdater(off_box, make_value(8)).direct is None


def test_unsupported_network_layouts_fall_back():
    actor, critic = networks("doors")
    actor.module[0].register_forward_hook(lambda *args: None)
    assert PPOUpdater(actor, critic).direct is None

    actor, critic = networks("doors")
    critic.register_forward_hook(lambda *args: None)
    assert PPOUpdater(actor, critic).direct is None

    actor, critic = networks("doors")

    class Critic(ValueOperator):
        def forward(self, tensordict):
            return super().forward(tensordict)

    assert PPOUpdater(actor, Critic(critic.module, in_keys=["observation"])).direct is None
    # a plain TensorDictModule critic is called directly too
    plain = TensorDictModule(critic.module, in_keys=["observation"], out_keys=["state_value"])
    assert PPOUpdater(actor, plain).direct is not None


@pytest.mark.parametrize(
    "options",
    [{"clip_value": True}, {"delay_actor": True}, {"separate_losses": True}, {"max_importance_ratio": 2.0},
     {"reduction": "sum"}, {"entropy_coeff": {"action": 0.01}}, {"normalize_advantage_exclude_dims": (-1,)}],
    ids=lambda options: next(iter(options)),
)
def test_unsupported_clipppoloss_settings_fall_back(options):
    actor, critic = networks("doors")
    assert DirectPPOLoss.build(ClipPPOLoss(actor, critic, **options)) is None


def test_a_sampled_entropy_with_several_draws_falls_back():
    actor, critic = networks("lane")
    assert DirectPPOLoss.build(ClipPPOLoss(actor, critic, samples_mc_entropy=2)) is None
    actor, critic = networks("doors")  # a closed-form entropy: the option does not matter
    assert DirectPPOLoss.build(ClipPPOLoss(actor, critic, samples_mc_entropy=2)) is not None


@pytest.mark.parametrize("mask_key", [("collector", "mask"), "shifted_valid"])
def test_masked_batches_fall_back_to_clipppoloss(mask_key):
    ppo = make_ppo("doors")
    data = minibatch("doors", ppo)
    mask = torch.ones(MINIBATCH, dtype=torch.bool)
    mask[::3] = False
    data.set(mask_key, mask)
    assert not ppo.direct.applies_to(data)
    torch.manual_seed(0)
    ours = ppo.losses(data)
    theirs = ppo.loss(data)
    assert all(torch.equal(ours[k], theirs[k]) for k in theirs.keys())
    ppo.update(rollout("doors", ppo.actor).set(mask_key, torch.ones(ENVS, STEPS, dtype=torch.bool)))


def test_batches_without_advantage_or_target_fall_back():
    ppo = make_ppo("doors")
    data = minibatch("doors", ppo)
    assert not ppo.direct.applies_to(data.exclude("advantage"))
    assert not ppo.direct.applies_to(data.exclude("value_target"))


def test_unexpected_shapes_fail_as_in_clipppoloss():
    ppo = make_ppo("doors")
    data = minibatch("doors", ppo)
    data.set("advantage", data["advantage"].squeeze(-1))  # a flat advantage: an outer product
    for loss in (ppo.direct, ppo.loss):
        with pytest.raises(ValueError, match="outer product"):
            loss(data.clone())


def test_diagnostics_option_is_checked_and_skips_only_diagnostics():
    with pytest.raises(ValueError, match="diagnostics must be"):
        make_ppo("doors", diagnostics="never")
    ppo = make_ppo("doors")
    batch = minibatch("doors", ppo)
    torch.manual_seed(0)
    full = ppo.losses(batch)
    torch.manual_seed(0)
    lean = ppo.losses(batch, diagnostics=False)
    assert list(lean.keys()) == [k for k in full.keys() if k.startswith("loss")]
    assert all(torch.equal(lean[k], full[k]) for k in lean.keys())


# -- the early stop on KL --------------------------------------------------------------------------

@pytest.mark.parametrize("direct", [True, False])
def test_target_kl_ends_the_update_after_the_epoch_that_passes_it(direct):
    """Two minibatches an epoch: the first epoch's last one is measured after one step, so a tiny
    target stops the update there; a huge one, or none, runs every epoch. Checked as given."""
    batch = rollout("lane", networks("lane")[0])
    assert make_ppo("lane", direct=direct, epochs=5).update(batch.clone())["epochs"] == 5
    assert make_ppo("lane", direct=direct, epochs=5, target_kl=1e6).update(batch.clone())["epochs"] == 5
    stopped = make_ppo("lane", direct=direct, epochs=5, target_kl=1e-12)
    before = [p.clone() for p in stopped.loss.parameters()]
    stats = stopped.update(batch.clone())
    assert stats["epochs"] == 1 and stats["kl_approx"] != 0
    assert any(not torch.equal(a, b) for a, b in zip(before, stopped.loss.parameters()))  # it did update
    for bad in (0.0, -0.1):
        with pytest.raises(ValueError, match="target_kl must be"):
            make_ppo("lane", target_kl=bad)
