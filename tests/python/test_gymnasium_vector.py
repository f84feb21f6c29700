"""sdnav.VectorEnv under the real Gymnasium 1.x vector API (skipped, saying so, where Gymnasium is
not importable; never in CI, support.py): every vector wrapper of gymnasium.wrappers.vector a
trainer reaches for (RecordEpisodeStatistics, NormalizeObservation, NormalizeReward, ClipAction,
RescaleAction, FlattenObservation, TransformObservation) in each autoreset mode, its numbers checked
against the worlds' own (info "episode_return" and "step", the raw observations and rewards) and
against the same wrapper on Gymnasium's own SyncVectorEnv of sdnav.UavEnv worlds; make_vec in its
three vectorization modes; AsyncVectorEnv with fork and spawn. A wrapper that Gymnasium 1.3 does
not support in a mode refuses there on both vector envs alike."""
import copy
import unittest

import numpy as np

import support
import sdnav

N = 6
MAX_STEPS = 60  # short episodes: many ends in a few hundred steps
STEPS = 200
if support.HAS_VECTOR_API:
    import gymnasium
    from gymnasium.vector import AutoresetMode, SyncVectorEnv
    from gymnasium.wrappers import vector as wrappers
    MODES = tuple(AutoresetMode)
    GYMNASIUM_VERSION = tuple(int(p) for p in gymnasium.__version__.split(".")[:3])


def sdnav_vector(mode):
    return sdnav.VectorEnv(N, "ENV-I", autoreset_mode=mode, max_steps=MAX_STEPS)


def gymnasium_vector(mode):
    """Gymnasium's reference: a SyncVectorEnv of N single sdnav worlds."""
    return SyncVectorEnv([lambda: sdnav.UavEnv("ENV-I", max_steps=MAX_STEPS) for _ in range(N)], autoreset_mode=mode)


def fly(env, mode, scale=1.0, steps=STEPS, actions=None):
    """[(observations, rewards, terminated, truncated, info)] of one flight from reset(seed=40), of the
    scripted actions times `scale` (or of `actions`); in DISABLED mode the ended worlds are reset
    (reset_mask) after each step, their first observations replacing the step's rows."""
    results = [env.reset(seed=40)]
    for a in actions if actions is not None else [scale * a for a in support.scripted_actions(steps, N)]:
        obs, rewards, terminated, truncated, info = env.step(a)
        done = terminated | truncated
        if mode is AutoresetMode.DISABLED and done.any():
            info = copy.deepcopy(info)  # RecordEpisodeStatistics's reset clears the mask it returned
            obs = obs.copy()
            obs[done] = env.reset(options={"reset_mask": done})[0][done]
        results.append((obs, rewards, terminated, truncated, info))
    return results


def assert_same_flights(test, a, b):
    """The observations, rewards and ends of two flights are equal, bit for bit."""
    test.assertEqual(len(a), len(b))
    np.testing.assert_array_equal(a[0][0], b[0][0])
    for x, y in zip(a[1:], b[1:]):
        for k in range(4):
            np.testing.assert_array_equal(x[k], y[k])


def episode_statistics(results):
    """(returns, lengths) of the episodes that ended, per step, from the worlds' own info."""
    return [(info["episode_return"][t | u], info["step"][t | u]) for _, _, t, u, info in results[1:]]


@support.needs_gymnasium
class Metadata(unittest.TestCase):
    def test_a_gymnasium_vector_env_in_each_mode(self):
        for mode in MODES:
            vec = sdnav_vector(mode)
            self.assertIsInstance(vec, gymnasium.vector.VectorEnv)
            self.assertIs(vec.metadata["autoreset_mode"], mode)
            self.assertIs(sdnav.AutoresetMode, AutoresetMode)
        self.assertIs(sdnav.VectorEnv(2).metadata["autoreset_mode"], AutoresetMode.NEXT_STEP)  # Gymnasium's default

    def test_the_unwrapped_flight_is_gymnasium_s_sync_vector_env_s(self):
        for mode in MODES:
            with self.subTest(mode=mode):
                assert_same_flights(self, fly(sdnav_vector(mode), mode), fly(gymnasium_vector(mode), mode))


@support.needs_gymnasium
class RecordEpisodeStatistics(unittest.TestCase):
    def statistics(self, env, mode):
        """[(returns, lengths)] the wrapper reports per step where episodes ended."""
        wrapped = wrappers.RecordEpisodeStatistics(env)
        out = []
        for result in fly(wrapped, mode)[1:]:
            info, done = result[4], result[2] | result[3]
            if done.any():
                np.testing.assert_array_equal(info["_episode"], done)
                out.append((info["episode"]["r"][done], info["episode"]["l"][done]))
            else:
                self.assertNotIn("episode", info)
                out.append((np.zeros(0), np.zeros(0, int)))
        return out

    def test_next_step_and_disabled_modes_report_the_worlds_own_returns_and_lengths(self):
        for mode in (AutoresetMode.NEXT_STEP, AutoresetMode.DISABLED):
            with self.subTest(mode=mode):
                reported = self.statistics(sdnav_vector(mode), mode)
                truth = episode_statistics(fly(sdnav_vector(mode), mode))
                ended = 0
                for (r, l), (true_r, true_l) in zip(reported, truth):
                    np.testing.assert_allclose(r, true_r, rtol=1e-12)
                    np.testing.assert_array_equal(l, true_l)
                    ended += len(l)
                self.assertGreaterEqual(ended, 2 * N)

    def test_same_step_mode_gets_the_numbers_gymnasium_s_own_vector_env_gets(self):
        mode = AutoresetMode.SAME_STEP
        reported = self.statistics(sdnav_vector(mode), mode)
        for (r, l), (r_ref, l_ref) in zip(reported, self.statistics(gymnasium_vector(mode), mode)):
            np.testing.assert_array_equal(r, r_ref)
            np.testing.assert_array_equal(l, l_ref)
        # Gymnasium 1.3's wrapper counts a world's first episode right and every later one a step
        # short, without its first reward (it skips the step after an end, as in next-step mode;
        # fixed after 1.3 by Gymnasium's pull request 1624). docs/python.md says so.
        results = fly(sdnav_vector(mode), mode)
        fixed = GYMNASIUM_VERSION > (1, 3, 0)
        ended_before, previous_done, first_reward, later = np.zeros(N, bool), np.ones(N, bool), np.zeros(N), 0
        for (r, l), (true_r, true_l), (_, rewards, terminated, truncated, _) in zip(
                reported, episode_statistics(results), results[1:]):
            first_reward = np.where(previous_done, rewards, first_reward)  # this step began an episode
            done = terminated | truncated
            short = ended_before[done] & (not fixed)
            np.testing.assert_allclose(r, np.where(short, true_r - first_reward[done], true_r), rtol=1e-9, atol=1e-9)
            np.testing.assert_array_equal(l, np.where(short, true_l - 1, true_l))
            later += int(short.sum())
            ended_before |= done
            previous_done = done
        self.assertTrue(fixed or later > 0)


@support.needs_gymnasium
class ObservationWrappers(unittest.TestCase):
    def test_normalize_observation_follows_the_raw_observations_in_next_step_mode(self):
        mode = AutoresetMode.NEXT_STEP
        wrapped = wrappers.NormalizeObservation(sdnav_vector(mode))
        normalised = fly(wrapped, mode)
        raw = fly(sdnav_vector(mode), mode)
        assert_same_flights(self, normalised, fly(wrappers.NormalizeObservation(gymnasium_vector(mode)), mode))
        seen = np.concatenate([r[0] for r in raw]).astype(np.float64)
        rms = wrapped.obs_rms
        np.testing.assert_allclose(rms.mean, seen.mean(axis=0), rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(rms.var, seen.var(axis=0), rtol=1e-4, atol=1e-6)
        last = ((raw[-1][0] - rms.mean) / np.sqrt(rms.var + wrapped.epsilon)).astype(np.float32)
        np.testing.assert_array_equal(normalised[-1][0], last)
        for result, reference in zip(normalised[1:], raw[1:]):
            np.testing.assert_array_equal(result[1], reference[1])  # rewards untouched

    def test_flatten_and_transform_observation_in_next_step_and_disabled_modes(self):
        for mode in (AutoresetMode.NEXT_STEP, AutoresetMode.DISABLED):
            with self.subTest(mode=mode):
                raw = fly(sdnav_vector(mode), mode)
                flat = fly(wrappers.FlattenObservation(sdnav_vector(mode)), mode)
                assert_same_flights(self, flat, raw)  # the observation is flat already
                space = gymnasium.spaces.Box(-np.inf, np.inf, (sdnav.OBSERVATION_SIZE,), np.float32)
                doubled = fly(wrappers.TransformObservation(sdnav_vector(mode), lambda o: 2 * o,
                                                            single_observation_space=space), mode)
                for result, reference in zip(doubled[1:], raw[1:]):
                    np.testing.assert_array_equal(result[0], 2 * reference[0])

    def test_in_modes_gymnasium_does_not_support_they_refuse_on_both_vector_envs(self):
        space = gymnasium.spaces.Box(-np.inf, np.inf, (sdnav.OBSERVATION_SIZE,), np.float32)
        refusals = [(wrappers.NormalizeObservation, AutoresetMode.SAME_STEP),
                    (wrappers.NormalizeObservation, AutoresetMode.DISABLED),
                    (wrappers.FlattenObservation, AutoresetMode.SAME_STEP),
                    (lambda env: wrappers.TransformObservation(env, lambda o: o, single_observation_space=space),
                     AutoresetMode.SAME_STEP)]
        for wrap, mode in refusals:
            for make in (sdnav_vector, gymnasium_vector):
                with self.subTest(wrapper=wrap, mode=mode, env=make.__name__), self.assertRaises(AssertionError):
                    wrap(make(mode))


@support.needs_gymnasium
class RewardAndActionWrappers(unittest.TestCase):
    def test_normalize_reward_scales_by_the_discounted_returns_spread(self):
        for mode in MODES:
            with self.subTest(mode=mode):
                wrapped = wrappers.NormalizeReward(sdnav_vector(mode), gamma=0.99)
                scaled = fly(wrapped, mode)
                assert_same_flights(self, scaled, fly(wrappers.NormalizeReward(gymnasium_vector(mode), gamma=0.99),
                                                      mode))
                if mode is not AutoresetMode.NEXT_STEP:
                    continue
                # The rule of Gymnasium's documentation, computed here: G = 0.99 G (1 - terminated) + r
                # per world, skipping next-step resets; rewards are divided by the std of every G.
                raw = fly(sdnav_vector(mode), mode)
                g, active_g, previous_done = np.zeros(N), [], np.zeros(N, bool)
                for _, rewards, terminated, truncated, _ in raw[1:]:
                    active = ~previous_done
                    g[active] = g[active] * 0.99 * (1 - terminated[active]) + rewards[active]
                    active_g.append(g[active].copy())
                    previous_done = terminated | truncated
                spread = np.concatenate(active_g)
                self.assertAlmostEqual(wrapped.return_rms.var / spread.var(), 1.0, places=3)
                np.testing.assert_allclose(scaled[-1][1], raw[-1][1] / np.sqrt(wrapped.return_rms.var + 1e-8),
                                           rtol=1e-12)

    def test_clip_and_rescale_action_send_the_worlds_the_mapped_actions(self):
        scripted = support.scripted_actions(STEPS, N)
        for mode in MODES:
            with self.subTest(mode=mode):
                recorder = RecordActions(sdnav_vector(mode))
                clipped = fly(wrappers.ClipAction(recorder), mode, scale=3.0)
                np.testing.assert_array_equal(np.array(recorder.sent), np.clip(3.0 * np.array(scripted), -1, 1))
                assert_same_flights(self, clipped, fly(sdnav_vector(mode), mode, actions=recorder.sent))
                assert_same_flights(self, clipped, fly(wrappers.ClipAction(gymnasium_vector(mode)), mode, scale=3.0))
                # [0, 10] onto [-1, 1]: a = 5 (x + 1) arrives as x (to rounding), and the worlds fly it.
                recorder = RecordActions(sdnav_vector(mode))
                rescaled = fly(wrappers.RescaleAction(recorder, np.float32(0), np.float32(10)), mode,
                               actions=[5.0 * (a.astype(np.float64) + 1.0) for a in scripted])
                np.testing.assert_allclose(np.array(recorder.sent), np.array(scripted), atol=1e-6)
                assert_same_flights(self, rescaled, fly(sdnav_vector(mode), mode, actions=recorder.sent))


if support.HAS_VECTOR_API:
    class RecordActions(gymnasium.vector.VectorWrapper):
        """Keeps every batch of actions the env below it is sent."""

        def __init__(self, env):
            super().__init__(env)
            self.sent = []

        def step(self, actions):
            self.sent.append(np.array(actions))
            return self.env.step(actions)


@support.needs_gymnasium
class MakeVecAndAsync(unittest.TestCase):
    def test_make_vec_in_its_three_modes_flies_the_same_worlds(self):
        flights = {}
        for vectorization in ("vector_entry_point", "sync", "async"):
            env = gymnasium.make_vec("sdnav/ENV-I-v0", N, vectorization_mode=vectorization, max_steps=MAX_STEPS)
            try:
                if vectorization == "vector_entry_point":
                    self.assertIsInstance(env.unwrapped, sdnav.VectorEnv)
                    self.assertEqual(env.unwrapped.config["max_steps"], MAX_STEPS)
                self.assertIs(env.metadata["autoreset_mode"], AutoresetMode.NEXT_STEP)
                flights[vectorization] = fly(env, AutoresetMode.NEXT_STEP, steps=120)
            finally:
                env.close()
        assert_same_flights(self, flights["vector_entry_point"], flights["sync"])
        assert_same_flights(self, flights["vector_entry_point"], flights["async"])
        # make_vec's max_episode_steps: TimeLimit on each world in sync mode, the same truncation here.
        limited = {}
        for vectorization in ("vector_entry_point", "sync"):
            env = gymnasium.make_vec("sdnav/ENV-I-v0", N, vectorization_mode=vectorization, max_episode_steps=25)
            limited[vectorization] = fly(env, AutoresetMode.NEXT_STEP, steps=120)
        assert_same_flights(self, limited["vector_entry_point"], limited["sync"])
        self.assertTrue(any(r[3].any() for r in limited["sync"][1:]))
        same = gymnasium.make_vec("sdnav/ENV-I-v0", N, vectorization_mode="vector_entry_point",
                                  autoreset_mode=AutoresetMode.SAME_STEP)
        self.assertIs(same.unwrapped.autoreset_mode, AutoresetMode.SAME_STEP)

    def test_async_vector_env_with_fork_and_spawn_equals_sync(self):
        reference = fly(gymnasium_vector(AutoresetMode.NEXT_STEP), AutoresetMode.NEXT_STEP, steps=120)
        for context in ("fork", "spawn"):
            with self.subTest(context=context):
                env = gymnasium.vector.AsyncVectorEnv(
                    [lambda: sdnav.UavEnv("ENV-I", max_steps=MAX_STEPS) for _ in range(N)], context=context)
                try:
                    assert_same_flights(self, fly(env, AutoresetMode.NEXT_STEP, steps=120), reference)
                finally:
                    env.close()


if __name__ == "__main__":
    unittest.main()
