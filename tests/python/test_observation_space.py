"""Every observation the world returns lies inside observation_space (issue 23: on a ground
collision the altitude entry was about -1e-17, below its low bound 0, in 13 of 150 random
episodes). Random actions in ENV-I..IV: the first observation of every episode, every step's, and
every episode's last (info["final_obs"]), checked with the space's own contains().

SDNAV_BOUNDS_EPISODES sets the episodes per preset (default 500; 2500 gives the issue's 10,000):
    SDNAV_BOUNDS_EPISODES=2500 PYTHONPATH=build/tools/python python3 tests/python/test_observation_space.py
"""
import os
import sys
import unittest

import numpy as np

import support  # noqa: F401
import sdnav

EPISODES_PER_PRESET = int(os.environ.get("SDNAV_BOUNDS_EPISODES", "500"))
ALTITUDE = 3  # envs::kAltitude


def fly(preset, episodes, seed, n=64):
    """(episodes, observations checked, observations outside, episodes ended on the ground) of
    `episodes` random-action episodes in VectorEnv(n)."""
    env = sdnav.VectorEnv(n, preset, autoreset_mode=sdnav.AutoresetMode.SAME_STEP)  # final_obs: every episode's last
    space = env.single_observation_space
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    checked, outside, ended, on_ground = 0, 0, 0, 0

    def count(rows):
        nonlocal checked, outside
        checked += len(rows)
        outside += sum(not space.contains(row) for row in rows)

    count(obs)
    while ended < episodes:
        obs, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, (n, sdnav.ACTION_SIZE)).astype(np.float32))
        done = info["_final_obs"]
        np.testing.assert_array_equal(done, terminated | truncated)
        count(info["final_obs"])  # every row: this step's observation before any reset
        count(obs[done])          # the first observations of the episodes that start now
        on_ground += int(np.sum(info["final_obs"][done, ALTITUDE] <= 0))
        ended += int(done.sum())
    return ended, checked, outside, on_ground


class ObservationsInTheirSpace(unittest.TestCase):
    def test_random_episodes_in_every_preset(self):
        total = [0, 0, 0, 0]
        for k, preset in enumerate(sdnav.PRESETS):
            with self.subTest(preset=preset):
                ended, checked, outside, on_ground = fly(preset, EPISODES_PER_PRESET, seed=100 + k)
                self.assertEqual(outside, 0, f"{outside} of {checked} observations outside the space in {preset}")
                total = [t + v for t, v in zip(total, (ended, checked, outside, on_ground))]
        print(f"\n{total[0]} episodes in {', '.join(sdnav.PRESETS)}: {total[1]} observations, {total[2]} outside "
              f"observation_space; {total[3]} episodes ended on the ground", file=sys.stderr)
        self.assertGreater(total[3], total[0] // 50, "too few ground collisions to test the case that failed")

    def test_single_env_observations_too(self):
        env = sdnav.UavEnv("ENV-II")
        rng = np.random.default_rng(4)
        for episode in range(60):
            obs, _ = env.reset(seed=episode)
            self.assertTrue(env.observation_space.contains(obs))
            while True:
                obs, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
                self.assertTrue(env.observation_space.contains(obs), f"episode {episode}, step {info['step']}: {obs}")
                if terminated or truncated:
                    break


if __name__ == "__main__":
    unittest.main()
