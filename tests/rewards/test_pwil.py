"""PWIL's reward (Dadashi et al. 2021): the greedy coupling against a hand computation and an
independent brute-force implementation, the reward's sign, and its per-episode reset."""

import math

import pytest
import torch
from tensordict import TensorDict

from ilrl.rewards import PWILReward, greedy_coupling, pwil_reward


def brute_force_costs(points, atoms, horizon):
    """The paper's Algorithm 1 loop, one atom at a time, in plain Python."""
    weights = [1.0 / len(atoms)] * len(atoms)
    costs = []
    for point in points:
        need, cost = 1.0 / horizon, 0.0
        while need > 1e-12 and any(w > 1e-12 for w in weights):
            nearest = min((k for k in range(len(atoms)) if weights[k] > 1e-12),
                          key=lambda k: math.dist(point, atoms[k]))
            moved = min(need, weights[nearest])
            cost += moved * math.dist(point, atoms[nearest])
            weights[nearest] -= moved
            need -= moved
        costs.append(cost)
    return costs


def pairs(observation, action):
    return TensorDict({"observation": observation, "action": action}, [observation.shape[0]])


def test_greedy_coupling_by_hand():
    """Atoms 0, 1, 3 (weight 1/3 each), two steps of weight 1/2: at 0.9 the step takes all of
    atom 1 (distance 0.1) and 1/6 of atom 0 (0.9): 1/30 + 3/20; then at 0 the last 1/6 of atom 0
    (distance 0) and all of atom 3 (distance 3): 1."""
    atoms = torch.tensor([[0.0], [1.0], [3.0]], dtype=torch.float64)
    weights = torch.full((1, 3), 1 / 3, dtype=torch.float64)
    cost, weights = greedy_coupling(torch.tensor([[0.9]]), atoms, weights, 0.5)
    assert cost.item() == pytest.approx(1 / 30 + 0.9 / 6)
    assert weights[0].tolist() == pytest.approx([1 / 6, 0.0, 1 / 3])
    cost, weights = greedy_coupling(torch.tensor([[0.0]]), atoms, weights, 0.5)
    assert cost.item() == pytest.approx(1.0) and weights[0].tolist() == pytest.approx([0.0, 0.0, 0.0])


def test_reward_formula():
    cost = torch.tensor([0.0, 0.002])
    assert pwil_reward(cost, horizon=100, dim=9).tolist() == pytest.approx([5.0, 5 * math.exp(-5 * 100 * 0.002 / 3)])
    assert pwil_reward(cost, horizon=100, dim=9, alpha=1.0, beta=0.0).tolist() == [1.0, 1.0]


@pytest.mark.parametrize("n_atoms, horizon", [(7, 5), (5, 7), (6, 6)])
def test_rewards_of_an_episode_match_a_brute_force_coupling(n_atoms, horizon):
    generator = torch.Generator().manual_seed(n_atoms)
    expert = pairs(torch.randn(n_atoms, 2, generator=generator), torch.randn(n_atoms, 1, generator=generator))
    agent = pairs(torch.randn(horizon, 2, generator=generator), torch.randn(horizon, 1, generator=generator))
    pwil = PWILReward(expert, horizon=horizon)
    # The brute force on the same standardised features (each divided by its expert std).
    scale = torch.cat([expert["observation"], expert["action"]], -1).double().std(0)
    standardised = lambda td: (torch.cat([td["observation"], td["action"]], -1).double() / scale).tolist()  # noqa: E731
    expected = pwil_reward(torch.tensor(brute_force_costs(standardised(agent), standardised(expert), horizon),
                                        dtype=torch.float64), horizon, dim=3)
    pwil.reset_weights(1)
    rewards = [pwil.reward(agent[t:t + 1].get).item() for t in range(horizon)]
    assert rewards == pytest.approx(expected.tolist(), rel=1e-9)
    # A new episode refills the atoms: the same steps get the same rewards again.
    pwil.reset_weights(1)
    assert [pwil.reward(agent[t:t + 1].get).item() for t in range(horizon)] == pytest.approx(rewards, rel=1e-12)


def test_expert_like_steps_earn_more_than_random_ones():
    generator = torch.Generator().manual_seed(0)
    horizon = 50
    expert = pairs(torch.randn(horizon, 3, generator=generator), torch.rand(horizon, 1, generator=generator))
    pwil = PWILReward(expert, horizon=horizon)

    def episode_rewards(agent):
        pwil.reset_weights(1)
        return torch.stack([pwil.reward(agent[t:t + 1].get) for t in range(horizon)])

    replayed = episode_rewards(expert.flip(0))  # the expert's own pairs: each step sits on an unused atom
    assert torch.allclose(replayed, torch.full_like(replayed, 5.0))
    like_expert = episode_rewards(pairs(torch.randn(horizon, 3, generator=generator),
                                        torch.rand(horizon, 1, generator=generator)))
    random = episode_rewards(pairs(torch.randn(horizon, 3, generator=generator) * 3 + 2,
                                   torch.rand(horizon, 1, generator=generator) * 4 - 2))
    assert (replayed > 0).all() and (random > 0).all() and (replayed <= 5.0).all()
    assert replayed.mean() > like_expert.mean() > random.mean() * 2
    # Staying on one expert pair uses it up: the same step earns less and less.
    stuck = episode_rewards(pairs(expert["observation"][:1].expand(horizon, 3), expert["action"][:1].expand(horizon, 1)))
    assert stuck[0] == pytest.approx(5.0) and (stuck[1:] < stuck[:-1]).all()


def test_batched_episodes_reset_independently():
    expert = pairs(torch.randn(20, 2), torch.randn(20, 1))
    pwil = PWILReward(expert, horizon=10)
    steps = pairs(torch.zeros(2, 2), torch.zeros(2, 1))
    pwil._reset(TensorDict({}, [2]), TensorDict({}, [2]))
    first = pwil.reward(steps.get)
    second = pwil.reward(steps.get)
    assert torch.equal(first[0], first[1]) and (second < first).all()
    # Only episode 1 restarts: it earns the first step's reward again, episode 0 goes on.
    pwil._reset(TensorDict({"_reset": torch.tensor([[False], [True]])}, [2]), TensorDict({}, [2]))
    third = pwil.reward(steps.get)
    assert third[1] == pytest.approx(first[1].item()) and third[0] < second[0]


def test_env_transform_writes_the_reward_and_restarts_each_episode():
    from torchrl.envs import TransformedEnv

    from ilrl.envs import make_env

    expert = pairs(torch.randn(100, 3), torch.rand(100, 1) * 4 - 2)
    env = TransformedEnv(make_env("gym:Pendulum-v1", seed=0), PWILReward(expert, horizon=20))
    torch.manual_seed(0), env.set_seed(0)  # the same start and the same random actions
    first = env.rollout(20, break_when_any_done=False)["next", "reward"]
    torch.manual_seed(0), env.set_seed(0)
    assert torch.equal(env.rollout(20, break_when_any_done=False)["next", "reward"], first)
    assert ((first > 0) & (first <= 5)).all()


def test_contracts():
    expert = pairs(torch.randn(5, 2), torch.randn(5, 1))
    with pytest.raises(ValueError, match="horizon"):
        PWILReward(expert, horizon=0)
    with pytest.raises(KeyError, match="action"):
        PWILReward(expert.exclude("action"), horizon=5)
    assert PWILReward(expert.exclude("action"), horizon=5, state_only=True).dim == 2
    pwil = PWILReward(expert, horizon=2)
    pwil.reset_weights(1)
    for _ in range(2):
        pwil.reward(expert[:1].get)
    with pytest.raises(RuntimeError, match="past horizon=2"):
        pwil.reward(expert[:1].get)
    with pytest.raises(RuntimeError, match="env transform"):
        pwil(expert)
