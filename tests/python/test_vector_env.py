"""sdnav.VectorEnv equals n single sdnav.UavEnv worlds under each of its autoreset modes
(docs/python.md, "Autoreset"); arrays have the promised shapes and dtypes; seeds are Gymnasium's;
a copy is the same worlds; bad actions are refused."""
import copy
import pickle
import unittest

import numpy as np

import support
import sdnav

TERMS = ("target", "obstacle", "step", "terminal", "ground", "overspeed")
NEXT, SAME, DISABLED = sdnav.AutoresetMode.NEXT_STEP, sdnav.AutoresetMode.SAME_STEP, sdnav.AutoresetMode.DISABLED


def actions_at(step, n):
    """A different scheduled action for every world at every step."""
    return np.stack([support.scheduled_action(step + 3 * i) for i in range(n)])


def reset_row(obs, info):
    return dict(obs=obs, final=obs, reward=0.0, terminated=False, truncated=False, outcome=0, step=0,
                distance=info["distance_to_goal"], episode_return=0.0, terms=[0.0] * len(TERMS))


def single_env_rollout(n, preset, seed, steps, mode, **overrides):
    """What VectorEnv promises in `mode`, flown with n UavEnv: reset(seed + i), then reset() after
    each end: in the next step (NEXT_STEP), in the same step (SAME_STEP), or by the caller after the
    step (DISABLED, here at once). One list of row dicts per step (rows of resets: "reset")."""
    envs = [sdnav.UavEnv(preset, **overrides) for _ in range(n)]
    history = [np.stack([env.reset(seed=seed + i)[0] for i, env in enumerate(envs)])]
    returns, pending = np.zeros(n), [False] * n
    for t in range(steps):
        actions = actions_at(t, n)
        rows, resets = [], {}
        for i, env in enumerate(envs):
            if pending[i]:
                rows.append(reset_row(*env.reset()))
                pending[i], returns[i] = False, 0.0
                continue
            o, r, term, trunc, info = env.step(actions[i])
            returns[i] += r
            rows.append(dict(obs=o, final=o, reward=r, terminated=term, truncated=trunc,
                             outcome=sdnav.OUTCOMES.index(info["outcome"]), step=info["step"],
                             distance=info["distance_to_goal"], episode_return=returns[i],
                             terms=[info["reward_terms"][k] for k in TERMS]))
            if term or trunc:
                if mode is SAME:
                    rows[-1]["obs"] = env.reset()[0]
                    returns[i] = 0.0
                elif mode is NEXT:
                    pending[i] = True
                else:
                    resets[i] = env.reset()[0]
                    returns[i] = 0.0
        history.append((rows, resets))
    return history


def vector_rollout(n, preset, seed, steps, mode, **overrides):
    vec = sdnav.VectorEnv(n, preset, autoreset_mode=mode, **overrides)
    obs, _ = vec.reset(seed=seed)
    history = [obs]
    for t in range(steps):
        result = vec.step(actions_at(t, n))
        done = result[2] | result[3]
        resets = vec.reset(options={"reset_mask": done})[0] if mode is DISABLED and done.any() else None
        history.append((result, resets))
    return history


class EqualsSingleEnvs(unittest.TestCase):
    def check_mode(self, mode, presets=("ENV-I", "ENV-IV"), n=5, steps=420):
        # long enough for every world to end episodes (max_steps 300)
        for preset in presets:
            with self.subTest(preset=preset, mode=mode):
                single = single_env_rollout(n, preset, 30, steps, mode)
                vector = vector_rollout(n, preset, 30, steps, mode)
                np.testing.assert_array_equal(vector[0], single[0])
                episodes_ended = 0
                for t in range(1, steps + 1):
                    (obs, rewards, terminated, truncated, info), vector_resets = vector[t]
                    rows, single_resets = single[t]
                    np.testing.assert_array_equal(obs, np.stack([r["obs"] for r in rows]))
                    np.testing.assert_array_equal(rewards, [r["reward"] for r in rows])
                    np.testing.assert_array_equal(terminated, [r["terminated"] for r in rows])
                    np.testing.assert_array_equal(truncated, [r["truncated"] for r in rows])
                    np.testing.assert_array_equal(info["outcome"], [r["outcome"] for r in rows])
                    np.testing.assert_array_equal(info["step"], [r["step"] for r in rows])
                    np.testing.assert_array_equal(info["distance_to_goal"], [r["distance"] for r in rows])
                    np.testing.assert_array_equal(info["episode_return"], [r["episode_return"] for r in rows])
                    for k, key in enumerate(TERMS):
                        np.testing.assert_array_equal(info["reward_terms"][key], [r["terms"][k] for r in rows])
                    self.assertEqual("final_obs" in info, mode is SAME)
                    if mode is SAME:
                        np.testing.assert_array_equal(info["final_obs"], np.stack([r["final"] for r in rows]))
                    for i, first in single_resets.items():
                        np.testing.assert_array_equal(vector_resets[i], first)
                    episodes_ended += int(np.sum(terminated | truncated))
                self.assertGreaterEqual(episodes_ended, n)

    def test_next_step_mode_is_n_single_envs(self):
        self.check_mode(NEXT)

    def test_same_step_mode_is_n_single_envs(self):
        self.check_mode(SAME)

    def test_disabled_mode_is_n_single_envs_reset_by_the_caller(self):
        self.check_mode(DISABLED, presets=("ENV-I",))

    def test_next_step_is_the_default_and_ignores_the_action_of_a_world_that_resets(self):
        vec = sdnav.VectorEnv(3, max_steps=5, density=0.0)
        self.assertIs(vec.metadata["autoreset_mode"], NEXT)
        self.assertIs(vec.autoreset_mode, NEXT)
        vec.reset(seed=2)
        for _ in range(5):
            _, _, _, truncated, _ = vec.step(np.zeros((3, 3), np.float32))
        self.assertTrue(truncated.all())
        reference = sdnav.VectorEnv(3, max_steps=5, density=0.0)
        reference.reset(seed=2)
        for _ in range(5):
            reference.step(np.zeros((3, 3), np.float32))
        a = vec.step(np.ones((3, 3), np.float32))
        b = reference.step(-np.ones((3, 3), np.float32))
        for x, y in zip(a[:4], b[:4]):
            np.testing.assert_array_equal(x, y)
        np.testing.assert_array_equal(a[1], 0.0)
        np.testing.assert_array_equal(a[4]["step"], 0)

    def test_first_unseeded_resets_draw_fresh_worlds_and_seed_lists_are_per_world(self):
        a, b = sdnav.VectorEnv(3), sdnav.VectorEnv(3)
        obs_a, obs_b = a.reset()[0], b.reset()[0]
        for i in range(3):
            for j in range(3):
                self.assertFalse(np.array_equal(obs_a[i], obs_b[j]), "unseeded worlds drew the same task")
            for j in range(i):
                self.assertFalse(np.array_equal(obs_a[i], obs_a[j]))
        obs, _ = a.reset(seed=[9, 2, 9])
        np.testing.assert_array_equal(obs[0], obs[2])
        np.testing.assert_array_equal(obs[1], sdnav.UavEnv().reset(seed=2)[0])
        obs, _ = a.reset(seed=np.array(5))  # a 0-d array is one seed, as an int
        np.testing.assert_array_equal(obs, np.stack([sdnav.UavEnv().reset(seed=5 + i)[0] for i in range(3)]))
        after = a.reset(seed=[None, 4, None])[0]  # None: that world's stream goes on
        single = sdnav.UavEnv()
        single.reset(seed=5)
        np.testing.assert_array_equal(after[0], single.reset()[0])
        np.testing.assert_array_equal(after[1], sdnav.UavEnv().reset(seed=4)[0])

    def test_a_reset_mask_resets_only_those_worlds(self):
        vec = sdnav.VectorEnv(4, autoreset_mode=DISABLED)
        first, _ = vec.reset(seed=20)
        stepped = vec.step(actions_at(0, 4))[0]
        mask = np.array([False, True, False, True])
        obs, info = vec.reset(seed=50, options={"reset_mask": mask})
        np.testing.assert_array_equal(obs[~mask], stepped[~mask])  # the others keep their latest rows
        np.testing.assert_array_equal(obs[1], sdnav.UavEnv().reset(seed=51)[0])
        np.testing.assert_array_equal(obs[3], sdnav.UavEnv().reset(seed=53)[0])
        self.assertFalse(np.array_equal(obs[1], first[1]))
        self.assertEqual(info["distance_to_goal"].shape, (4,))

    def test_disabled_mode_refuses_to_step_a_finished_world_and_moves_none(self):
        vec = sdnav.VectorEnv(2, autoreset_mode=DISABLED, max_steps=3, density=0.0)
        twin = sdnav.VectorEnv(2, autoreset_mode=DISABLED, max_steps=3, density=0.0)
        for env in (vec, twin):
            env.reset(seed=1)
            env.step(np.zeros((2, 3), np.float32))
        vec.reset(seed=[None, 7], options={"reset_mask": np.array([False, True])})
        twin.reset(seed=[None, 7], options={"reset_mask": np.array([False, True])})
        for env in (vec, twin):
            env.step(np.zeros((2, 3), np.float32))
            env.step(np.zeros((2, 3), np.float32))  # world 0's third step: truncated
        with self.assertRaisesRegex(RuntimeError, r"world 0 has no episode in flight: call reset first"):
            vec.step(np.zeros((2, 3), np.float32))
        # The refused call moved no world: world 1 goes on as the twin's.
        twin_next = twin.reset(options={"reset_mask": np.array([True, False])})[0]
        vec_next = vec.reset(options={"reset_mask": np.array([True, False])})[0]
        np.testing.assert_array_equal(vec_next, twin_next)
        a, b = vec.step(np.zeros((2, 3), np.float32)), twin.step(np.zeros((2, 3), np.float32))
        np.testing.assert_array_equal(a[0], b[0])


class Copies(unittest.TestCase):
    def test_a_copy_is_the_same_worlds_and_streams_awaiting_a_reset(self):
        def flown():
            vec = sdnav.VectorEnv(3, "ENV-II", autoreset_mode=SAME, max_steps=50)
            vec.reset(seed=30)
            for t in range(70):  # past some episode ends: the streams have moved on
                vec.step(actions_at(t, 3))
            return vec
        vec = flown()
        for make_copy in (lambda v: pickle.loads(pickle.dumps(v)), copy.deepcopy):
            with self.subTest(copy=make_copy):
                twin = make_copy(vec)
                self.assertEqual((twin.num_envs, twin.config, twin.autoreset_mode), (3, vec.config, SAME))
                with self.assertRaisesRegex(RuntimeError, "call reset first"):
                    twin.step(actions_at(0, 3))
                np.testing.assert_array_equal(twin.reset()[0], flown().reset()[0])
        unseeded = [pickle.loads(pickle.dumps(sdnav.VectorEnv(2))).reset()[0] for _ in range(2)]
        self.assertFalse(np.array_equal(unseeded[0], unseeded[1]))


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
        with self.assertRaisesRegex(ValueError, r"num_envs \(the number of worlds\) must be in \[1, "):
            sdnav.VectorEnv(0)
        with self.assertRaisesRegex(TypeError, "threads is gone .* step several VectorEnvs from several Python threads"):
            sdnav.VectorEnv(2, threads=2)
        with self.assertRaisesRegex(ValueError, "one seed per world"):
            vec.reset(seed=[1, 2])
        with self.assertRaisesRegex(ValueError, "unknown config key env.speed"):
            sdnav.VectorEnv(2, speed=3)
        with self.assertRaisesRegex(ValueError, r"autoreset_mode must be one of \['NEXT_STEP', 'SAME_STEP', "
                                                r"'DISABLED'\].*got 'sometimes'"):
            sdnav.VectorEnv(2, autoreset_mode="sometimes")
        with self.assertRaisesRegex(ValueError, r"options\['reset_mask'\] must be a numpy bool array of shape \(3,\)"):
            vec.reset(options={"reset_mask": [True, False, True]})
        with self.assertRaisesRegex(ValueError, r"unknown option\(s\) \['scene'\]"):
            vec.reset(options={"scene": "x.json"})
        with self.assertRaisesRegex(RuntimeError, "call reset first"):
            sdnav.VectorEnv(2).step(np.zeros((2, sdnav.ACTION_SIZE), np.float32))
        self.assertIs(sdnav.VectorEnv(2, autoreset_mode="SameStep").autoreset_mode, SAME)

    def test_lists_and_float64_actions_equal_float32_ones(self):
        a, b = sdnav.VectorEnv(2), sdnav.VectorEnv(2)
        a.reset(seed=5)
        b.reset(seed=5)
        actions = actions_at(0, 2)
        ra, rb = a.step(actions), b.step(actions.astype(np.float64).tolist())
        np.testing.assert_array_equal(ra[0], rb[0])


if __name__ == "__main__":
    unittest.main()
