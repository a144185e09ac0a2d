import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule, TensorDictModuleBase
from torchrl.envs import TransformedEnv

from ilrl.envs import DoorsEnv, make_env
from ilrl.envs.transforms import LatentCodeTransform
from ilrl.evaluation import (
    UniformRandomPolicy,
    dip_and_recovery,
    doors_door_modes,
    evaluate,
    evaluate_modes,
    first_episode_mask,
    mode_recovery,
    normalized_return,
    ranking_auc,
    rollout_returns,
)
from ilrl.experts import DoorsExpert


def test_doors_default_is_one_episode_per_start_column():
    metrics = evaluate(DoorsExpert(), make_env("doors", num_envs=4))
    assert metrics["n_episodes"] == 15
    # each start column's return is its initial distance to the goal: sqrt(14² + (14 - 2c)²)
    expected = [((14**2 + (14 - 2 * c) ** 2) ** 0.5) for c in range(15)]
    assert metrics["returns"] == pytest.approx(expected, abs=1e-4)
    assert metrics["normalized_return"] == pytest.approx(1.0)
    assert metrics["imitation_gap"] == pytest.approx(0.0, abs=1e-6)


def test_random_policy_is_the_zero_of_the_normalised_score():
    env = DoorsEnv(batch_size=15)
    start = TensorDict({"start_column": torch.arange(15)}, [15])
    returns, lengths = rollout_returns(UniformRandomPolicy(env.action_spec, torch.Generator().manual_seed(1)), env,
                                       15, reset_tensordict=start)
    assert lengths.eq(32).all() and returns.mean() < 6
    assert normalized_return(2.0, 10.0, 2.0) == 0.0 and normalized_return(10.0, 10.0, 2.0) == 1.0
    with pytest.raises(ValueError):
        normalized_return(1.0, 3.0, 3.0)


def test_episode_count_on_generic_env():
    env = make_env("gym:Pendulum-v1", num_envs=2, seed=0, max_episode_steps=20)
    metrics = evaluate(UniformRandomPolicy(env.action_spec_unbatched), env, n_episodes=3)
    assert metrics["n_episodes"] == 3 and metrics["episode_length_mean"] == 20
    assert metrics["normalized_return"] is None


def _returns_summed_step_by_step(policy, env, n_episodes, reset_tensordict=None):
    """The reference: each env's first episodes, their rewards added one step at a time."""
    td = env.reset(reset_tensordict.clone() if reset_tensordict is not None else None)
    width = env.batch_size[0]
    running, returns = torch.zeros(width), [[] for _ in range(width)]
    quota = [n_episodes // width + (i < n_episodes % width) for i in range(width)]
    while any(len(r) < q for r, q in zip(returns, quota)):
        td, next_td = env.step_and_maybe_reset(policy(td))
        running += td["next", "reward"].reshape(width)
        done = td["next", "done"].reshape(width)
        for i in done.nonzero().flatten().tolist():
            if len(returns[i]) < quota[i]:
                returns[i].append(running[i].item())
        running[done] = 0
        td = next_td
    return torch.tensor([r for env_returns in returns for r in env_returns])


@pytest.mark.parametrize("env_id", ["gym:Pendulum-v1", "doors"])
def test_returns_summed_by_reward_sum_are_the_step_by_step_sums(env_id):
    def run(summed_by):
        env = make_env(env_id, num_envs=3, seed=0, **({"max_episode_steps": 25} if env_id != "doors" else {}))
        policy = UniformRandomPolicy(env.action_spec_unbatched, torch.Generator().manual_seed(2))
        returns = summed_by(policy, env, 7)
        return returns[0] if isinstance(returns, tuple) else returns, env

    returns, env = run(rollout_returns)
    assert torch.equal(returns, run(_returns_summed_step_by_step)[0])  # bit for bit
    assert "episode_reward" not in env.observation_spec.keys(True)  # the env itself gets no RewardSum


# -- mode recovery ---------------------------------------------------------------------------------


class CodeToDoorExpert(TensorDictModuleBase):
    """A policy whose code picks the door: the scripted expert pinned to door k for code k."""

    in_keys = ["observation", "latent_code", "position", "start_column"]
    out_keys = ["action"]

    def __init__(self, permutation=(0, 1, 2)):
        super().__init__()
        self.experts = [DoorsExpert(door=d) for d in permutation]

    def forward(self, td):
        codes = td["latent_code"].argmax(-1)
        actions = torch.stack([expert(td.clone())["action"] for expert in self.experts], -1)
        td["action"] = actions.gather(-1, codes.unsqueeze(-1)).squeeze(-1)
        return td


def _multimodal_env():
    return TransformedEnv(DoorsEnv(15, multimodal=True), LatentCodeTransform(3, seed=0))


def test_mode_recovery_counts_codes_that_follow_distinct_modes():
    out = mode_recovery([torch.tensor([1] * 9 + [0]), torch.tensor([1] * 10), torch.tensor([2] * 10)], 3)
    assert out["assignment"][2] == 2 and sorted(out["assignment"]) == [0, 1, 2]
    assert out["modes_recovered"] == 2  # codes 0 and 1 both follow mode 1: only one of them gets it
    same = mode_recovery([torch.tensor([0] * 10)] * 3, 3)
    assert same["modes_recovered"] == 1 and same["mode_accuracy"] == pytest.approx(1 / 3)


def test_evaluate_modes_on_doors_code_experts_and_a_collapsed_policy():
    env = _multimodal_env()
    permuted = evaluate_modes(CodeToDoorExpert((2, 0, 1)), env, doors_door_modes, 3)
    assert permuted["modes_recovered"] == 3 and permuted["assignment"] == [2, 0, 1]
    assert permuted["mode_accuracy"] == 1.0
    assert permuted["return_per_code"] == pytest.approx([16.33] * 3, abs=0.01)
    collapsed = evaluate_modes(DoorsExpert(), env, doors_door_modes, 3)  # nearest door, ignores the code
    assert collapsed["modes_recovered"] == 0 and collapsed["mode_share"][0] == collapsed["mode_share"][1]
    assert env.transform.fixed_code is None  # evaluation leaves the env sampling codes again


def test_doors_door_modes_marks_episodes_that_never_reach_the_wall():
    env = _multimodal_env()
    stay = TensorDictModule(lambda obs: torch.zeros(obs.shape[:-1], dtype=torch.long), ["observation"], ["action"])
    out = evaluate_modes(stay, env, doors_door_modes, 3)
    assert out["mode_share"] == [[0.0, 0.0, 0.0]] * 3 and out["modes_recovered"] == 0
    rollout = env.rollout(40, UniformRandomPolicy(env.action_spec), break_when_any_done=False)
    mask = first_episode_mask(rollout)
    assert mask[:, :32].all() and not mask[:, 32:].any()


class CodeToLaneExpert(TensorDictModuleBase):
    """Code k keeps lane k (the scripted lane experts)."""

    in_keys = ["observation", "latent_code"]
    out_keys = ["action"]

    def __init__(self):
        super().__init__()
        from ilrl.experts import LaneExpert

        self.experts = [LaneExpert(lane=0), LaneExpert(lane=1)]

    def forward(self, td):
        code = td["latent_code"].argmax(-1, keepdim=True)
        actions = torch.stack([expert(td.clone())["action"] for expert in self.experts], 0)
        td["action"] = torch.where(code == 0, actions[0], actions[1])
        return td


def test_lane_modes_are_the_share_of_steps_in_each_lane():
    from ilrl.evaluation import MODES, evaluate_with_modes

    env = make_env("lane-multimodal", num_envs=4, seed=0)
    env.append_transform(LatentCodeTransform(2, seed=0))
    styles = evaluate_with_modes(CodeToLaneExpert(), env, "lane-multimodal", 4)
    assert styles["modes_recovered"] == 2 and styles["assignment"] == [0, 1]
    assert min(styles["mode_share"][0][0], styles["mode_share"][1][1]) > 0.9
    assert MODES["lane-multimodal"][1] == 2


def test_ranking_auc_counts_ordered_pairs_and_halves_ties():
    positive = torch.tensor([True, False, True, False])
    assert ranking_auc(torch.tensor([0.9, 0.1, 0.4, 0.3]), positive) == 1.0
    assert ranking_auc(torch.tensor([0.0, 1.0, 2.0, 3.0]), positive) == 0.25  # 1 of the 4 pairs in order
    assert ranking_auc(torch.tensor([1.0, 1.0, 2.0, 0.0]), positive) == 0.875  # (1 + ½ + 1 + 1) / 4
    assert ranking_auc(torch.ones(3), torch.tensor([True, False, False])) == 0.5
    assert ranking_auc(torch.ones(3), torch.ones(3, dtype=torch.bool)) is None
    scores, labels = torch.randn(50, generator=torch.Generator().manual_seed(0)), torch.arange(50) % 3 == 0
    brute = sum(float(a > b) + 0.5 * float(a == b) for a in scores[labels] for b in scores[~labels])
    assert ranking_auc(scores, labels) == pytest.approx(brute / (labels.sum() * (~labels).sum()).item())


def test_dip_and_recovery_finds_the_lowest_point_and_the_first_climb_back_after_it():
    assert dip_and_recovery([0.9, 0.2, 0.05, 0.5, 0.85, 0.9], recovered=0.8) == (2, 4)
    assert dip_and_recovery([0.9, 0.1, 0.3], recovered=0.8) == (1, None)  # the 0.9 before the dip does not count
    assert dip_and_recovery([0.3, 0.1, 0.1, 0.8], recovered=0.8) == (1, 3)  # first minimum; the threshold is inclusive
    assert dip_and_recovery([0.5], recovered=0.4) == (0, None)
    with pytest.raises(ValueError, match="at least one"):
        dip_and_recovery([], recovered=0.8)


# -- a fixed number of episodes per env -------------------------------------------------------------


def test_each_env_gives_a_fixed_number_of_episodes_whatever_their_length(steps_env):
    env = steps_env([1, 2, 5])
    policy = UniformRandomPolicy(env.action_spec_unbatched)
    returns, lengths = rollout_returns(policy, env, 3)
    # the first three episodes to end would be env 0's twice and env 1's (1, 1, 2): short ones favoured
    assert returns.tolist() == [1.0, 2.0, 5.0] and lengths.tolist() == [1, 2, 5]
    returns, _ = rollout_returns(policy, env, 7)  # quotas 3, 2, 2
    assert returns.tolist() == [1.0, 1.0, 1.0, 2.0, 2.0, 5.0, 5.0]
    assert evaluate(policy, env, 3)["return_mean"] == pytest.approx(8 / 3)


def test_an_env_that_never_ends_is_named(steps_env):
    env = steps_env([1, 10**6])
    with pytest.raises(RuntimeError, match=r"envs \[1\] had not ended"):
        rollout_returns(UniformRandomPolicy(env.action_spec_unbatched), env, 2, max_steps=50)
