"""sdnav.UavEnv inside the real Gymnasium's single-env wrappers (skipped, saying so, where Gymnasium
is not importable; never in CI, support.py): TimeLimit, RecordEpisodeStatistics,
NormalizeObservation, NormalizeReward, ClipAction, RescaleAction, FlattenObservation,
FrameStackObservation and TransformObservation, each flown for several episodes with its numbers
checked against the bare world's flight of the same seed and actions."""
import unittest

import numpy as np

import support
import sdnav

STEPS = 400
if support.HAS_VECTOR_API:
    import gymnasium
    from gymnasium import wrappers

    class RecordActions(gymnasium.Wrapper):
        """Keeps every action the env below it is sent."""

        def __init__(self, env):
            super().__init__(env)
            self.sent = []

        def step(self, action):
            self.sent.append(np.array(action))
            return self.env.step(action)


def world(**overrides):
    return sdnav.UavEnv("ENV-II", max_steps=120, **overrides)


def fly(env, actions=None, scale=1.0, steps=STEPS):
    """[(obs, reward, terminated, truncated, info)] of a flight from reset(seed=7): the scripted
    actions times `scale` (or `actions`), a reset() after every end; a reset's entry is (obs, info)."""
    flight = [env.reset(seed=7)]
    for t in range(steps):
        result = env.step(actions[t] if actions is not None else scale * support.scheduled_action(t))
        flight.append(result)
        if result[2] or result[3]:
            flight.append(env.reset())
    return flight


def observations(flight):
    return np.array([entry[0] for entry in flight])


def steps_of(flight):
    return [entry for entry in flight if len(entry) == 5]


@support.needs_gymnasium
class SingleEnvWrappers(unittest.TestCase):
    def test_time_limit_truncates_at_its_step_count_and_changes_nothing_else(self):
        limited = fly(wrappers.TimeLimit(world(), max_episode_steps=25))
        length, episodes = 0, 0
        for entry in limited:
            if len(entry) == 2:
                length = 0
                continue
            length += 1
            _, _, terminated, truncated, info = entry
            self.assertEqual(info["step"], length)
            self.assertEqual(truncated, length == 25 and not terminated)
            self.assertLessEqual(length, 25)
            episodes += terminated or truncated
        self.assertGreater(episodes, 10)
        bare = fly(world())
        first_end = next(i for i, e in enumerate(limited) if len(e) == 5 and (e[2] or e[3]))
        np.testing.assert_array_equal(observations(limited[:first_end + 1]), observations(bare[:first_end + 1]))

    def test_record_episode_statistics_reports_the_world_s_returns_and_lengths(self):
        recorded = fly(wrappers.RecordEpisodeStatistics(world()))
        total, ended = 0.0, 0
        for entry in recorded:
            if len(entry) == 2:
                total = 0.0
                continue
            _, reward, terminated, truncated, info = entry
            total += reward
            if terminated or truncated:
                self.assertAlmostEqual(info["episode"]["r"], total, places=9)
                self.assertEqual(info["episode"]["l"], info["step"])
                ended += 1
            else:
                self.assertNotIn("episode", info)
        self.assertGreater(ended, 2)

    def test_normalize_observation_follows_the_raw_observations(self):
        wrapped = wrappers.NormalizeObservation(world())
        normalised = fly(wrapped)
        raw = observations(fly(world())).astype(np.float64)
        rms = wrapped.obs_rms
        np.testing.assert_allclose(rms.mean, raw.mean(axis=0), rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(rms.var, raw.var(axis=0), rtol=1e-4, atol=1e-6)
        np.testing.assert_allclose(normalised[-1][0], (raw[-1] - rms.mean) / np.sqrt(rms.var + wrapped.epsilon),
                                   rtol=1e-6, atol=1e-6)

    def test_normalize_reward_divides_by_the_discounted_returns_spread(self):
        wrapped = wrappers.NormalizeReward(world(), gamma=0.99)
        scaled = steps_of(fly(wrapped))
        raw = steps_of(fly(world()))
        g, returns = 0.0, []
        for _, reward, terminated, _, _ in raw:  # Gymnasium's rule: G = 0.99 G (1 - terminated) + r
            g = g * 0.99 * (1 - terminated) + reward
            returns.append(g)
        self.assertAlmostEqual(wrapped.return_rms.var / np.var(returns), 1.0, places=3)
        self.assertAlmostEqual(scaled[-1][1], raw[-1][1] / np.sqrt(wrapped.return_rms.var + 1e-8), places=12)
        for a, b in zip(scaled, raw):
            np.testing.assert_array_equal(a[0], b[0])
            self.assertEqual(np.sign(a[1]), np.sign(b[1]))

    def test_clip_and_rescale_action_send_the_world_the_mapped_actions(self):
        scripted = [support.scheduled_action(t) for t in range(STEPS)]
        recorder = RecordActions(world())
        clipped = fly(wrappers.ClipAction(recorder), scale=3.0)
        np.testing.assert_array_equal(np.array(recorder.sent), np.clip(3.0 * np.array(scripted), -1, 1))
        np.testing.assert_array_equal(observations(clipped), observations(fly(world(), actions=recorder.sent)))
        recorder = RecordActions(world())  # [0, 10] onto [-1, 1]: a = 5 (x + 1) arrives as x
        rescaled = fly(wrappers.RescaleAction(recorder, np.float32(0), np.float32(10)),
                       actions=[5.0 * (a.astype(np.float64) + 1.0) for a in scripted])
        np.testing.assert_allclose(np.array(recorder.sent), np.array(scripted), atol=1e-6)
        np.testing.assert_array_equal(observations(rescaled), observations(fly(world(), actions=recorder.sent)))

    def test_flatten_transform_and_frame_stack_observation(self):
        raw = fly(world())
        np.testing.assert_array_equal(observations(fly(wrappers.FlattenObservation(world()))), observations(raw))
        space = gymnasium.spaces.Box(-np.inf, np.inf, (sdnav.OBSERVATION_SIZE,), np.float32)
        doubled = fly(wrappers.TransformObservation(world(), lambda o: 2 * o, space))
        np.testing.assert_array_equal(observations(doubled), 2 * observations(raw))
        stacked = fly(wrappers.FrameStackObservation(world(), 4))
        self.assertEqual(stacked[0][0].shape, (4, sdnav.OBSERVATION_SIZE))
        since_reset = []
        for entry, bare in zip(stacked, raw):
            since_reset = [bare[0]] if len(bare) == 2 else since_reset + [bare[0]]
            frames = ([since_reset[0]] * 4 + since_reset)[-4:]  # padded with the reset's observation
            np.testing.assert_array_equal(entry[0], np.stack(frames))


if __name__ == "__main__":
    unittest.main()
