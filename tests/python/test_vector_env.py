"""sdnav.VectorEnv equals n single sdnav.UavEnv worlds with the documented autoreset; arrays have
the promised shapes and dtypes; bad actions are refused."""
import unittest

import numpy as np

import support
import sdnav


def actions_at(step, n):
    """A different scheduled action for every world at every step."""
    return np.stack([support.scheduled_action(step + 3 * i) for i in range(n)])


def single_env_rollout(n, preset, seed, steps, **overrides):
    """What VectorEnv promises, flown with n UavEnv: reset(seed + i), then reset() after each end."""
    envs = [sdnav.UavEnv(preset, **overrides) for _ in range(n)]
    obs = np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(envs)])
    returns = np.zeros(n)
    history = [obs]
    for t in range(steps):
        actions = actions_at(t, n)
        rows = []
        for i, env in enumerate(envs):
            o, r, term, trunc, info = env.step(actions[i])
            returns[i] += r
            row = dict(obs=o, final=o, reward=r, terminated=term, truncated=trunc,
                       outcome=sdnav.OUTCOMES.index(info["outcome"]), step=info["step"],
                       distance=info["distance_to_goal"], episode_return=returns[i],
                       terms=[info["reward_terms"][k] for k in ("target", "obstacle", "step", "terminal", "ground", "overspeed")])
            if term or trunc:
                row["obs"] = env.reset()[0]
                returns[i] = 0.0
            rows.append(row)
        history.append(rows)
    return history


def vector_rollout(n, preset, seed, steps, **overrides):
    vec = sdnav.VectorEnv(n, preset, **overrides)
    obs, _ = vec.reset(seed=seed)
    history = [obs]
    for t in range(steps):
        history.append(vec.step(actions_at(t, n)))
    return history


class EqualsSingleEnvs(unittest.TestCase):
    def test_vector_env_is_n_single_envs_with_autoreset(self):
        n, steps = 5, 420  # long enough for every world to end episodes (max_steps 300)
        for preset in ("ENV-I", "ENV-IV"):
            with self.subTest(preset=preset):
                single = single_env_rollout(n, preset, 30, steps)
                vector = vector_rollout(n, preset, 30, steps)
                np.testing.assert_array_equal(vector[0], single[0])
                episodes_ended = 0
                for t in range(1, steps + 1):
                    obs, rewards, terminated, truncated, info = vector[t]
                    rows = single[t]
                    np.testing.assert_array_equal(obs, np.stack([r["obs"] for r in rows]))
                    np.testing.assert_array_equal(info["final_obs"], np.stack([r["final"] for r in rows]))
                    np.testing.assert_array_equal(rewards, [r["reward"] for r in rows])
                    np.testing.assert_array_equal(terminated, [r["terminated"] for r in rows])
                    np.testing.assert_array_equal(truncated, [r["truncated"] for r in rows])
                    np.testing.assert_array_equal(info["outcome"], [r["outcome"] for r in rows])
                    np.testing.assert_array_equal(info["step"], [r["step"] for r in rows])
                    np.testing.assert_array_equal(info["distance_to_goal"], [r["distance"] for r in rows])
                    np.testing.assert_array_equal(info["episode_return"], [r["episode_return"] for r in rows])
                    for k, key in enumerate(("target", "obstacle", "step", "terminal", "ground", "overspeed")):
                        np.testing.assert_array_equal(info["reward_terms"][key], [r["terms"][k] for r in rows])
                    episodes_ended += int(np.sum(terminated | truncated))
                self.assertGreaterEqual(episodes_ended, n)

    def test_unseeded_first_reset_is_seed_i_and_seed_lists_are_per_world(self):
        vec = sdnav.VectorEnv(3)
        obs, _ = vec.reset()
        np.testing.assert_array_equal(obs, np.stack([sdnav.UavEnv().reset(seed=i)[0] for i in range(3)]))
        obs, _ = vec.reset(seed=[9, 2, 9])
        np.testing.assert_array_equal(obs[0], obs[2])
        np.testing.assert_array_equal(obs[1], sdnav.UavEnv().reset(seed=2)[0])


class ArraysAndErrors(unittest.TestCase):
    def test_shapes_and_dtypes(self):
        n = 4
        vec = sdnav.VectorEnv(n, "ENV-I")
        self.assertEqual(vec.observation_space.shape, (n, sdnav.OBSERVATION_SIZE))
        self.assertEqual(vec.action_space.shape, (n, sdnav.ACTION_SIZE))
        self.assertEqual(vec.single_observation_space, sdnav.UavEnv().observation_space)
        obs, info = vec.reset(seed=0)
        self.assertEqual((obs.shape, obs.dtype), ((n, sdnav.OBSERVATION_SIZE), np.float32))
        obs, rewards, terminated, truncated, info = vec.step(vec.action_space.sample())
        self.assertEqual((obs.shape, obs.dtype), ((n, sdnav.OBSERVATION_SIZE), np.float32))
        self.assertEqual((rewards.shape, rewards.dtype), ((n,), np.float64))
        self.assertEqual((terminated.dtype, truncated.dtype), (np.bool_, np.bool_))
        self.assertTrue(vec.observation_space.contains(obs))
        for key in ("outcome", "step", "distance_to_goal", "episode_return"):
            self.assertEqual(info[key].shape, (n,), key)

    def test_bad_actions_and_settings(self):
        vec = sdnav.VectorEnv(3)
        vec.reset(seed=0)
        with self.assertRaisesRegex(ValueError, r"actions must have shape \(3, 3\), got \(2, 3\)"):
            vec.step(np.zeros((2, sdnav.ACTION_SIZE), np.float32))
        with self.assertRaisesRegex(ValueError, r"actions must have shape \(3, 3\), got \(3,\)"):
            vec.step(np.zeros(3, np.float32))
        bad = np.zeros((3, sdnav.ACTION_SIZE), np.float32)
        bad[2, 1] = np.nan
        with self.assertRaisesRegex(ValueError, r"actions\[2, 1\] is nan"):
            vec.step(bad)
        with self.assertRaisesRegex(ValueError, r"n \(the number of worlds\) must be in \[1, "):
            sdnav.VectorEnv(0)
        with self.assertRaisesRegex(TypeError, "threads is gone .* step several VectorEnvs from several Python threads"):
            sdnav.VectorEnv(2, threads=2)
        with self.assertRaisesRegex(ValueError, "one seed per world"):
            vec.reset(seed=[1, 2])
        with self.assertRaisesRegex(ValueError, "unknown config key env.speed"):
            sdnav.VectorEnv(2, speed=3)
        with self.assertRaisesRegex(RuntimeError, "call reset first"):
            sdnav.VectorEnv(2).step(np.zeros((2, sdnav.ACTION_SIZE), np.float32))

    def test_lists_and_float64_actions_equal_float32_ones(self):
        a, b = sdnav.VectorEnv(2), sdnav.VectorEnv(2)
        a.reset(seed=5)
        b.reset(seed=5)
        actions = actions_at(0, 2)
        ra, rb = a.step(actions), b.step(actions.astype(np.float64).tolist())
        np.testing.assert_array_equal(ra[0], rb[0])


if __name__ == "__main__":
    unittest.main()
