"""sdnav.UavEnv flies exactly the C++ world: the same seed and actions give the same episodes as
episode_fixture.cpp (bit for bit), and replaying `sdnav eval`'s saved missions with the same
policy (apf, a model file, a model with a memory) gives its outcomes, steps, returns and
trajectories."""
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import support
import sdnav


def fixture_episodes(preset, seed, episodes):
    """[(step, terminated, truncated, outcome, reward, observation)] per line of episode_fixture."""
    out = subprocess.run([support.EPISODE_FIXTURE, preset, str(seed), str(episodes)], capture_output=True,
                         text=True, check=True)
    rows = []
    for line in out.stdout.splitlines():
        f = line.split()
        rows.append((int(f[0]), int(f[1]), f[2] == "1", f[3] == "1", f[4], float(f[5]),
                     np.array([np.float32(v) for v in f[6:]], dtype=np.float32)))
    return rows


def python_episodes(preset, seed, episodes):
    env = sdnav.UavEnv(preset, recipe="paper")  # episode_fixture flies the bare preset: the paper's reward
    rows = []
    for e in range(episodes):
        obs, info = env.reset(seed=seed) if e == 0 else env.reset()
        rows.append((e, 0, False, False, info["outcome"], 0.0, obs))
        step = 0
        while True:
            obs, reward, terminated, truncated, info = env.step(support.scheduled_action(step))
            step += 1
            rows.append((e, info["step"], terminated, truncated, info["outcome"], reward, obs))
            if terminated or truncated:
                break
    return rows


class SameSeedSameEpisode(unittest.TestCase):
    def test_matches_the_cpp_world_bit_for_bit(self):
        for preset, seed in (("ENV-I", 5), ("ENV-II", 0), ("ENV-IV", 77)):
            with self.subTest(preset=preset, seed=seed):
                cpp = fixture_episodes(preset, seed, 4)
                py = python_episodes(preset, seed, 4)
                self.assertGreater(len(cpp), 8)
                self.assertEqual(len(py), len(cpp))
                for a, b in zip(cpp, py):
                    self.assertEqual(a[:6], b[:6])  # episode, step, flags, outcome, reward (exact)
                    np.testing.assert_array_equal(a[6], b[6])


class ReplaysOfEval(unittest.TestCase):
    """`sdnav eval --trajectories` writes each mission's scene.json; the Python world replays it."""

    def eval_and_replay(self, policy_args, make_policy, flights=None):
        """The missions' outcomes; `flights`, when a list, gets each mission's (observations, actions)."""
        with tempfile.TemporaryDirectory() as tmp:
            result_path, trajectories = os.path.join(tmp, "result.json"), os.path.join(tmp, "traj")
            subprocess.run([support.SDNAV_BINARY, "eval", *policy_args, "--scenes", "2", "--missions", "3",
                            "--seed", "41", "--out", result_path, "--trajectories", trajectories, "--quiet"],
                           check=True, capture_output=True)
            with open(result_path) as f:
                missions = json.load(f)["missions"]
            env = sdnav.UavEnv("ENV-I")
            policy = make_policy(env)
            mission_dirs = sorted(glob.glob(os.path.join(trajectories, "scene_*", "mission_*")))
            self.assertEqual(len(mission_dirs), len(missions))
            for row, folder in zip(missions, mission_dirs):
                policy.reset()
                obs, info = env.reset(options={"scene": os.path.join(folder, "scene.json")})
                positions, total, seen, sent = [info["position"]], 0.0, [], []
                while True:
                    action = policy(obs)
                    seen.append(obs)
                    sent.append(action)
                    obs, reward, terminated, truncated, info = env.step(action)
                    positions.append(info["position"])
                    total += reward
                    if terminated or truncated:
                        break
                self.assertEqual((info["outcome"], info["step"], total),
                                 (row["outcome"], row["steps"], row["total_reward"]), folder)
                with open(os.path.join(folder, "trajectory.csv")) as f:
                    flown = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in csv.DictReader(f)])
                np.testing.assert_allclose(np.array(positions), flown, rtol=1e-9, atol=1e-9)
                if flights is not None:
                    flights.append((np.array(seen), np.array(sent)))
            return [row["outcome"] for row in missions]

    def test_apf(self):
        outcomes = self.eval_and_replay(["--policy", "apf"], lambda env: sdnav.baseline_policy("apf", env))
        self.assertIn("success", outcomes)  # the missions are worth comparing: apf reaches goals

    def test_model_file(self):
        model = os.path.join(support.MODELS_DIR, "sddpg-ENV-I-seed0.safetensors")
        self.eval_and_replay(["--model", model], lambda env: sdnav.load_policy(model, env))

    def test_model_file_with_memory(self):
        """A trained model that reads its previous action flies eval's missions in Python (the policy
        forgets at each reset), and tools/read_model.py, given each step's observation and the
        action of the step before (zeros at a mission's first), computes the same actions."""
        with tempfile.TemporaryDirectory() as tmp:
            model = support.train_memory_model(tmp)
            flights = []
            self.eval_and_replay(["--model", model], lambda env: sdnav.load_policy(model, env), flights)
            states = [np.hstack([obs, np.vstack([np.zeros((1, 3)), actions[:-1]])]) for obs, actions in flights]
            forgetful = [np.hstack([obs, np.zeros((len(obs), 3))]) for obs, _ in flights]
            expected = np.vstack([actions for _, actions in flights])
            for rows, name in ((states, "remembered"), (forgetful, "forgetful")):
                np.savetxt(os.path.join(tmp, name + ".csv"), np.vstack(rows), fmt="%.9g", delimiter=",")
                subprocess.run([sys.executable, os.path.join(support.SOURCE_DIR, "tools", "read_model.py"),
                                "--quiet", model, "--input", os.path.join(tmp, name + ".csv"),
                                "--output", os.path.join(tmp, name + "-actions.csv")], check=True, capture_output=True)
            remembered = np.loadtxt(os.path.join(tmp, "remembered-actions.csv"), delimiter=",", skiprows=1, ndmin=2)
            np.testing.assert_allclose(remembered, expected, atol=1e-5)
            forgot = np.loadtxt(os.path.join(tmp, "forgetful-actions.csv"), delimiter=",", skiprows=1, ndmin=2)
            self.assertGreater(np.max(np.abs(forgot - expected)), 1e-3, "the memory changes nothing: the test shows nothing")


if __name__ == "__main__":
    unittest.main()
