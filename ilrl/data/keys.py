"""Every TensorDict key that ilrl reads or writes, with its shape and meaning.

Shapes are given per transition; a batch adds leading dimensions. TorchRL's own keys
(``observation``, ``action``, ``("next", ...)``, ``done``/``terminated``/``truncated``)
keep their TorchRL meaning and are listed here so that one file documents the whole data layout.
"""

OBSERVATION = "observation"  # float32 [obs_dim]: what a policy reads
ACTION = "action"  # int64 [] (discrete, an index) or float32 [act_dim] (continuous)
REWARD = "reward"  # float32 [1]: stored under ("next", REWARD) as in TorchRL
DONE = "done"  # bool [1]: terminated or truncated
TERMINATED = "terminated"  # bool [1]: the MDP ended (no bootstrap, absorbing state follows)
TRUNCATED = "truncated"  # bool [1]: a time limit cut the episode (values bootstrap through it)
NEXT = "next"
ABSORBING = "absorbing"  # bool [1]: written by AbsorbingStateTransform.absorb: the state is the absorbing one (its self-loops)
NEXT_ABSORBING = (NEXT, ABSORBING)  # bool [1]: written by AbsorbingStateTransform.absorb: the next state is the absorbing one
STEP_COUNT = "step_count"  # int64 [1]: steps taken in the current episode
EPISODE = "episode"  # int64 []: episode id inside a demonstration set (TED layout)

# Doors grid
POSITION = "position"  # int64 [2]: (row, column) of the agent; for metrics and rendering, not for policies
START_COLUMN = "start_column"  # int64 []: the column the episode started in (goal column = 14 - start)
DOOR = "door"  # int64 []: multi-modal Doors, the door index (0, 1, 2) the episode's expert uses

# Lane keeping (ilrl.envs.lane)
POSE = "pose"  # float32 [4]: (x, y, heading, speed) of the car; for metrics and pictures, not for policies
LANE = "lane"  # int64 []: multi-modal lane keeping, the episode's target lane (0 left, 1 right), hidden from policies
ROAD_LANE = "road_lane"  # int64 []: highway-env's racetrack, the lane the car is on (0 left, 1 right); for metrics, not for policies

# Multi-modal imitation (InfoGAIL)
LATENT_CODE = "latent_code"  # float32 [code_dim]: the episode's latent code c (one-hot or continuous), fixed within an episode
POSTERIOR_LOGITS = "posterior_logits"  # float32 [code_dim]: Q(c | s, a) logits over discrete codes
POSTERIOR_LOC = "posterior_loc"  # float32 [code_dim]: mean of the unit-variance Gaussian Q(c | s, a), continuous codes

# Diverse-quality demonstrations (VILD)
DEMONSTRATOR = "demonstrator"  # int64 []: the index k of the demonstrator who recorded the transition; written only on request (mix_demonstrations(demonstrator_key=...)), never for RIL-Co's label-free sets
CLEAN_ACTION_LOC = "clean_action_loc"  # float32 [act_dim]: pre-tanh mean of VILD's posterior q(a | s, u, k) over the clean action
CLEAN_ACTION_SCALE = "clean_action_scale"  # float32 [act_dim]: pre-tanh standard deviation of that posterior

# Policy outputs
LOGITS = "logits"  # float32 [n_actions]: categorical policy logits
LOC = "loc"  # float32 [act_dim]: Gaussian mean
SCALE = "scale"  # float32 [act_dim]: Gaussian standard deviation
SAMPLE_LOG_PROB = "action_log_prob"  # float32 []: log-probability of the sampled action

# Imitation data groups: expert and policy data as nested groups of one TensorDict
EXPERT = "expert"
POLICY = "policy"


def as_tuple(key) -> tuple:
    """A nested key as a tuple (``"action"`` -> ``("action",)``), so keys join: ``(*as_tuple(group), *as_tuple(key))``."""
    return key if isinstance(key, tuple) else (key,)
