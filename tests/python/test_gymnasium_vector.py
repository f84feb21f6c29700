"""sdnav.VectorEnv against the rules of Gymnasium 1.x's vector API, as its documentation states
them (gymnasium.vector.VectorEnv; "Autoreset Mode"; the vector wrappers RecordEpisodeStatistics,
ClipAction, NormalizeObservation). Gymnasium is not a Debian package, so the rules are encoded
here and checked directly; where Gymnasium 1.1 or later is importable, the real wrappers run on
the env too (skipped, saying so, where it is not)."""
import unittest

import numpy as np

import support
import sdnav
from sdnav._gym import gymnasium

N = 6


def scripted_actions(steps, n=N):
    return [np.stack([support.scheduled_action(t + 7 * i) for i in range(n)]) for t in range(steps)]


class MetadataAndSpaces(unittest.TestCase):
    def test_autoreset_mode_is_declared_as_same_step(self):
        # Gymnasium's enum has these three members and values; the wrappers read the member.
        self.assertEqual({m.name: m.value for m in sdnav.AutoresetMode},
                         {"NEXT_STEP": "NextStep", "SAME_STEP": "SameStep", "DISABLED": "Disabled"})
        self.assertIs(sdnav.VectorEnv(2).metadata["autoreset_mode"], sdnav.AutoresetMode.SAME_STEP)

    def test_batched_spaces_are_the_single_spaces_stacked(self):
        vec = sdnav.VectorEnv(N)
        single = vec.single_observation_space
        self.assertEqual(single, sdnav.UavEnv().observation_space)
        self.assertEqual(vec.observation_space.shape, (N,) + single.shape)
        np.testing.assert_array_equal(vec.observation_space.low, np.tile(single.low, (N, 1)))
        np.testing.assert_array_equal(vec.observation_space.high, np.tile(single.high, (N, 1)))
        self.assertEqual(vec.action_space.shape, (N,) + vec.single_action_space.shape)
        self.assertEqual((vec.num_envs, vec.observation_space.dtype, vec.action_space.dtype), (N, np.float32, np.float32))

    def test_gymnasium_env_attributes(self):
        vec = sdnav.VectorEnv(N)
        self.assertIs(vec.unwrapped, vec)
        self.assertIsNone(vec.render_mode)
        self.assertIsNone(vec.spec)
        self.assertIsNone(vec.render())
        vec.reset(seed=11)
        self.assertEqual(vec.np_random_seed, 11)
        first = vec.np_random.random()
        vec.reset(seed=11)
        self.assertEqual(vec.np_random.random(), first)  # np_random is reseeded by reset(seed=int)
        self.assertFalse(vec.closed)
        vec.close()
        vec.close()  # idempotent, as Gymnasium's
        self.assertTrue(vec.closed)


class SameStepAutoreset(unittest.TestCase):
    """Same-step mode: a world whose episode ends is reset within that step; the step's observation
    row is the new episode's first, and the ended episode's last is info["final_obs"][i], with the
    mask info["_final_obs"] (final_info, _final_info the same for the info)."""

    def setUp(self):
        self.vec = sdnav.VectorEnv(N, "ENV-I", max_steps=60)
        self.singles = [sdnav.UavEnv("ENV-I", max_steps=60) for _ in range(N)]
        self.obs, _ = self.vec.reset(seed=40)
        for i, env in enumerate(self.singles):
            env.reset(seed=40 + i)

    def test_keys_masks_and_rows(self):
        ended = 0
        for actions in scripted_actions(150):
            obs, rewards, terminated, truncated, info = self.vec.step(actions)
            done = terminated | truncated
            for key in ("_final_obs", "_final_info"):
                self.assertEqual(info[key].dtype, np.bool_)
                np.testing.assert_array_equal(info[key], done)
            self.assertEqual((info["final_obs"].shape, info["final_obs"].dtype), ((N, sdnav.OBSERVATION_SIZE), np.float32))
            final_info = info["final_info"]
            for key in ("outcome", "reward_terms", "distance_to_goal", "step", "episode_return"):
                self.assertIs(final_info[key], info[key])
                np.testing.assert_array_equal(final_info["_" + key], done)
            for i, env in enumerate(self.singles):
                last, reward, term, trunc, single_info = env.step(actions[i])
                np.testing.assert_array_equal(info["final_obs"][i], last)
                self.assertEqual((rewards[i], terminated[i], truncated[i]), (reward, term, trunc))
                if term or trunc:
                    self.assertNotEqual(sdnav.OUTCOMES[final_info["outcome"][i]], "none")
                    np.testing.assert_array_equal(obs[i], env.reset()[0])  # the next episode's first
                    ended += 1
                else:
                    np.testing.assert_array_equal(obs[i], last)
        self.assertGreaterEqual(ended, N)

    def test_episode_statistics_follow_the_same_step_rule(self):
        # What RecordEpisodeStatistics computes in same-step mode: an episode's return and length
        # count every step from the one after the previous end up to and including its own end.
        # They must be the world's own episode_return and step count.
        returns, lengths, checked = np.zeros(N), np.zeros(N, int), 0
        for actions in scripted_actions(200):
            _, rewards, terminated, truncated, info = self.vec.step(actions)
            returns += rewards
            lengths += 1
            done = terminated | truncated
            np.testing.assert_array_equal(returns[done], info["episode_return"][done])
            np.testing.assert_array_equal(lengths[done], info["step"][done])
            checked += int(done.sum())
            returns[done], lengths[done] = 0.0, 0
        self.assertGreaterEqual(checked, N)

    def test_clipping_actions_to_the_space_changes_nothing(self):
        # ClipAction clips to action_space before the env sees the actions; the world clamps too.
        clipped = sdnav.VectorEnv(N, "ENV-I", max_steps=60)
        clipped.reset(seed=40)
        for actions in scripted_actions(80):
            wild = 3.0 * actions
            a = self.vec.step(wild)
            b = clipped.step(np.clip(wild, self.vec.action_space.low, self.vec.action_space.high))
            for x, y in zip(a[:4], b[:4]):
                np.testing.assert_array_equal(x, y)


@unittest.skipIf(gymnasium is None or not hasattr(gymnasium.vector, "AutoresetMode"),
                 "Gymnasium 1.1 or later is not importable here (not a Debian 12 package): the real vector wrappers "
                 "are not run; the rules they rely on are checked above")
class RealGymnasiumWrappers(unittest.TestCase):
    def test_the_three_wrappers_take_the_env(self):
        from gymnasium.wrappers.vector import ClipAction, NormalizeObservation, RecordEpisodeStatistics
        vec = sdnav.VectorEnv(N, "ENV-I", max_steps=60)
        self.assertIsInstance(vec, gymnasium.vector.VectorEnv)
        env = RecordEpisodeStatistics(NormalizeObservation(ClipAction(vec)))
        env.reset(seed=40)
        episodes = 0
        for actions in scripted_actions(200):
            obs, rewards, terminated, truncated, info = env.step(3.0 * actions)
            self.assertEqual(obs.shape, (N, sdnav.OBSERVATION_SIZE))
            if "episode" in info:
                done = info["_episode"]
                np.testing.assert_allclose(info["episode"]["r"][done], info["episode_return"][done], rtol=1e-6)
                np.testing.assert_array_equal(info["episode"]["l"][done], info["step"][done])
                episodes += int(done.sum())
        self.assertGreaterEqual(episodes, N)


if __name__ == "__main__":
    unittest.main()
