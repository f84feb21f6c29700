"""sdnav.UavEnv's own promises, beyond what Gymnasium's checker (gymnasium.utils.env_checker,
run by test_env_contract.py where Gymnasium is importable) asks of any env: the spaces' sizes, the
info's keys and reward terms, outcomes, truncation, step after the end, reproducibility and the
refusal of bad actions. check(make_env) raises AssertionError naming the first broken rule; it
needs numpy only, so a clone without Gymnasium checks these too."""
import inspect

import numpy as np

import sdnav


def _assert_space_member(space, obs, where):
    assert isinstance(obs, np.ndarray), f"{where}: observation is {type(obs)}, not a numpy array"
    assert obs.dtype == space.dtype, f"{where}: observation dtype {obs.dtype} != space dtype {space.dtype}"
    assert obs.shape == space.shape, f"{where}: observation shape {obs.shape} != space shape {space.shape}"
    assert space.contains(obs), f"{where}: observation outside its space: {obs}"


def check_spaces(env):
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.shape == (sdnav.OBSERVATION_SIZE,), f"observation space shape {obs_space.shape}"
    assert act_space.shape == (sdnav.ACTION_SIZE,), f"action space shape {act_space.shape}"
    for name, space in (("observation", obs_space), ("action", act_space)):
        assert space.dtype == np.float32, f"{name} space dtype {space.dtype}"
        assert space.low.dtype == np.float32 and space.high.dtype == np.float32, f"{name} bounds not float32"
        assert space.low.shape == space.shape and space.high.shape == space.shape, f"{name} bounds' shape"
        assert np.all(space.low <= space.high), f"{name} space low above high"
    assert np.all(act_space.low == -1) and np.all(act_space.high == 1), "actions are not [-1, 1]"
    for _ in range(10):
        assert act_space.contains(act_space.sample()), "action space sample outside the space"


def check_signatures(env):
    params = inspect.signature(env.reset).parameters
    assert "seed" in params and "options" in params, "reset must take seed and options"
    assert len(inspect.signature(env.step).parameters) == 1, "step must take exactly the action"


def check_reset(env, seed):
    result = env.reset(seed=seed)
    assert isinstance(result, tuple) and len(result) == 2, "reset must return (observation, info)"
    obs, info = result
    _assert_space_member(env.observation_space, obs, "reset")
    assert isinstance(info, dict), "reset info must be a dict"
    assert info["outcome"] == "none" and info["step"] == 0, f"reset info: {info['outcome']}, step {info['step']}"
    return obs


def check_step_result(env, result, step_index):
    assert isinstance(result, tuple) and len(result) == 5, "step must return a 5-tuple"
    obs, reward, terminated, truncated, info = result
    _assert_space_member(env.observation_space, obs, f"step {step_index}")
    assert isinstance(reward, float) and np.isfinite(reward), f"step {step_index}: reward {reward!r}"
    assert isinstance(terminated, bool) and isinstance(truncated, bool), "terminated/truncated must be bool"
    assert not (terminated and truncated), "an episode ends by termination or truncation, not both"
    assert isinstance(info, dict), "step info must be a dict"
    assert info["outcome"] in sdnav.OUTCOMES, f"unknown outcome {info['outcome']!r}"
    assert (info["outcome"] != "none") == (terminated or truncated), \
        f"step {step_index}: outcome {info['outcome']} but terminated={terminated} truncated={truncated}"
    if truncated:
        assert info["outcome"] == "stray", "a truncated episode's outcome is stray"
    terms = info["reward_terms"]
    assert set(terms) == {"target", "obstacle", "step", "terminal", "ground", "overspeed"}, f"reward terms {sorted(terms)}"
    total = terms["target"] + terms["obstacle"] + terms["step"] + terms["terminal"] + terms["ground"] + terms["overspeed"]
    assert total == reward, f"step {step_index}: reward terms sum to {total}, reward {reward}"
    assert info["step"] == step_index, f"info step {info['step']} != {step_index}"
    return obs, reward, terminated, truncated, info


def rollout(env, seed, actions_for, max_steps=None):
    """(observations, rewards, outcomes) of one episode flown with actions_for(step, obs)."""
    obs, _ = env.reset(seed=seed)
    observations, rewards, outcomes = [obs], [], []
    step = 0
    while max_steps is None or step < max_steps:
        obs, reward, terminated, truncated, info = env.step(actions_for(step, obs))
        step += 1
        observations.append(obs)
        rewards.append(reward)
        outcomes.append(info["outcome"])
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), outcomes


def check_episode_contract(env, seed, actions_for):
    obs = check_reset(env, seed)
    step = 0
    while True:
        result = env.step(actions_for(step, obs))
        step += 1
        obs, _, terminated, truncated, _ = check_step_result(env, result, step)
        if terminated or truncated:
            break
    try:
        env.step(env.action_space.sample())
    except RuntimeError as e:
        assert "finished episode" in str(e), f"step after the end: unexpected message {e}"
    else:
        raise AssertionError("step after the episode's end must raise")


def check_determinism(make_env, seed, actions_for):
    a = rollout(make_env(), seed, actions_for)
    b = rollout(make_env(), seed, actions_for)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and a[2] == b[2], \
        "the same seed and actions gave different episodes"
    env = make_env()
    first, _ = env.reset(seed=seed)
    env.step(env.action_space.sample())
    again, _ = env.reset(seed=seed)
    assert np.array_equal(first, again), "reset(seed) twice gave different first observations"
    other, _ = env.reset(seed=seed + 1)
    assert not np.array_equal(first, other), "different seeds gave the same first observation"


def check_bad_actions(make_env, seed):
    env, twin = make_env(), make_env()
    env.reset(seed=seed)
    twin.reset(seed=seed)
    n = sdnav.ACTION_SIZE
    bad = {
        "too short": np.zeros(n - 1, np.float32),
        "too long": np.zeros(n + 1, np.float32),
        "a batch of one": np.zeros((1, n), np.float32),
        "a scalar": np.float32(0),
        "NaN": np.array([0, np.nan, 0][:n], np.float32),
        "inf": np.array([np.inf, 0, 0][:n], np.float32),
        "not numbers": ["a", "b", "c"][:n],
        "a string": "0.5",
        "a dict": {"speed": 0.5},
        "complex numbers": np.array([0.5j, 0, 0][:n]),
        "None": None,
    }
    for name, action in bad.items():
        try:
            env.step(action)
        except (ValueError, TypeError) as e:
            assert str(e) and "\n" not in str(e), f"bad action ({name}): not a one-line message: {e}"
            assert "incompatible function arguments" not in str(e), f"bad action ({name}): pybind's signature dump"
        else:
            raise AssertionError(f"bad action ({name}) was accepted")
    # A refused action leaves the world untouched.
    good = np.full(n, 0.5, np.float32)
    a, b = env.step(good), twin.step(good)
    assert np.array_equal(a[0], b[0]) and a[1] == b[1], "a refused action changed the world"
    # Out-of-range components are clamped to [-1, 1], and float64 or lists are accepted.
    a, b = env.step(np.full(n, 7.0)), twin.step([1.0] * n)
    assert np.array_equal(a[0], b[0]) and a[1] == b[1], "an action beyond [-1, 1] is not the clamped one"


def check(make_env, seed=3):
    """Every check above on envs made by make_env(); actions from the action space's sampler."""
    env = make_env()
    check_spaces(env)
    check_signatures(env)
    rng = np.random.default_rng(seed)
    actions = [rng.uniform(-1, 1, sdnav.ACTION_SIZE).astype(np.float32) for _ in range(5000)]
    actions_for = lambda step, obs: actions[step]  # noqa: E731
    check_episode_contract(env, seed, actions_for)
    check_determinism(make_env, seed, actions_for)
    check_bad_actions(make_env, seed)
