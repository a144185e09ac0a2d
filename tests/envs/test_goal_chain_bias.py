"""Why the goal chain tests absorbing states: on its expert data the absorbing rewrite adds one
self-loop per episode, and with a fixed, hand-made discriminator the reward forms' sign decides
which behaviour is optimal without absorbing states (a positive reward pays hovering, a negative
one pays the pit), while with absorbing states the expert's behaviour is optimal for both.

Values are discounted returns of real rollouts of the env, computed as in the MDP (truncation is
no MDP event: episodes run under a time limit far beyond the discount's horizon, γ^500 < 0.01);
with absorbing states the episode's absorbing self-loop is repeated forever."""

import pytest
import torch

from ilrl.envs import GoalChainEnv
from ilrl.envs.goal_chain import GOAL, goal_chain_expert_action
from ilrl.envs.transforms import DEFAULT_INDICATOR, AbsorbingStateTransform
from ilrl.experts import GoalChainExpert, expert_demonstrations
from ilrl.rewards.functional import reward_function

GAMMA = 0.99
LONG = 500  # steps of a never-ending episode that are counted
EXPERT_LOGIT, OTHER_LOGIT = 1.0, -1.0  # a discriminator that recognises the expert's actions


def hand_made_logits(observation, action, absorbing_logit):
    """+1 where the action is the expert's, -1 elsewhere; ``absorbing_logit`` on the absorbing state."""
    position = observation[..., :1]
    expert_like = (action - goal_chain_expert_action(position)).abs() < 0.05
    logits = torch.where(expert_like, EXPERT_LOGIT, OTHER_LOGIT)
    if observation.shape[-1] == 2:
        logits = torch.where(observation[..., 1:] == DEFAULT_INDICATOR, absorbing_logit, logits)
    return logits


def episode(policy, seed=0):
    env = GoalChainEnv(batch_size=1, seed=seed, horizon=LONG)  # no time limit within the discount's horizon
    return env.rollout(LONG, policy)[0]


def hover(td):
    return td.set("action", torch.full((1, 1), GoalChainEnv().drift))  # holds the point where it is


def dive(td):
    return td.set("action", -torch.ones(1, 1))  # straight into the pit


POLICIES = {"expert": GoalChainExpert(), "hover": hover, "dive": dive}


@pytest.fixture(scope="module")
def episodes():
    return {name: episode(policy) for name, policy in POLICIES.items()}


def value(transitions, form, *, absorbing: bool, absorbing_logit: float = EXPERT_LOGIT) -> float:
    """Discounted return of one episode under reward ``form`` of the hand-made logits."""
    if absorbing:
        transform = AbsorbingStateTransform()
        transitions = transform.absorb(transform.add_indicator(transitions))
    rewards = reward_function(form)(hand_made_logits(transitions["observation"], transitions["action"],
                                                     absorbing_logit)).flatten()
    discounts = GAMMA ** torch.arange(len(rewards), dtype=torch.float64)
    if absorbing and transitions["observation"][-1, -1] == DEFAULT_INDICATOR:  # the self-loop, forever
        discounts[-1] = discounts[-1] / (1 - GAMMA)
    return float((discounts * rewards.double()).sum())


def values(episodes, form, **kwargs):
    return {name: value(transitions, form, **kwargs) for name, transitions in episodes.items()}


def test_expert_data_ends_in_the_goal_then_the_absorbing_self_loop():
    demos = expert_demonstrations("goal-chain", n_trajectories=5)[:]
    terminal = demos["next", "terminated"].flatten()
    assert int(terminal.sum()) == 5 and demos["next", "observation"][terminal].eq(GOAL).all()
    transform = AbsorbingStateTransform()
    out = transform.absorb(transform.add_indicator(demos))
    assert out.shape[0] == demos.shape[0] + 5
    absorbing = torch.tensor([0.0, DEFAULT_INDICATOR])
    assert not out["next", "terminated"].any()  # values bootstrap through the absorbing state
    into = out[: demos.shape[0]][terminal]  # the transitions into the goal now lead to the absorbing state
    assert (into["next", "observation"] == absorbing).all() and into["observation"][:, 1].eq(0).all()
    loops = out[demos.shape[0]:]
    assert (loops["observation"] == absorbing).all() and (loops["next", "observation"] == absorbing).all()
    assert loops["action"].eq(0).all() and loops["next", "reward"].eq(0).all()
    rest = out[: demos.shape[0]][~terminal]
    assert torch.equal(rest["next", "observation"][:, 0], demos["next", "observation"][~terminal][:, 0])


def test_the_three_behaviours_end_as_designed(episodes):
    ends = episodes
    assert ends["expert"]["next", "reward"].sum().item() == 1.0 and ends["expert"]["next", "terminated"][-1].item()
    assert ends["dive"]["next", "reward"].sum().item() == -1.0 and len(ends["dive"]) < len(ends["expert"])
    assert len(ends["hover"]) == LONG and not ends["hover"]["next", "terminated"].any()


def test_without_absorbing_the_sign_of_the_reward_decides(episodes):
    # gail = softplus(logit) > 0: hovering with non-expert actions beats the expert's goal-reaching
    gail = values(episodes, "gail", absorbing=False)
    assert gail["hover"] > gail["expert"] > gail["dive"]
    # log D < 0: the quickest termination, the pit, beats the expert
    log_d = values(episodes, "log_d", absorbing=False)
    assert log_d["dive"] > log_d["expert"] > log_d["hover"]


@pytest.mark.parametrize("form", ["gail", "log_d", "airl"])
def test_with_absorbing_states_the_expert_is_optimal_for_every_form(episodes, form):
    # the absorbing state the expert reaches is scored like the expert's own transitions
    scores = values(episodes, form, absorbing=True)
    assert scores["expert"] > scores["hover"] and scores["expert"] > scores["dive"]


def test_with_absorbing_states_the_absorbing_reward_prices_termination(episodes):
    # a low absorbing logit (the learner's episodes end there far more often than the expert's)
    # makes terminating costly for the positive form too: hovering wins again
    gail = values(episodes, "gail", absorbing=True, absorbing_logit=-3.0)
    assert gail["hover"] > gail["expert"]
