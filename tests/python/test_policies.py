"""sdnav.load_policy and sdnav.baseline_policy: the C++ loader's actions and checks on batches."""
import copy
import csv
import glob
import json
import os
import pickle
import shutil
import struct
import subprocess
import tempfile
import unittest

import numpy as np

import support
import sdnav

MODELS = sorted(glob.glob(os.path.join(support.MODELS_DIR, "*.safetensors")))
CORPUS = os.path.join(support.SOURCE_DIR, "tests", "data", "models", "fuzz_corpus")


def flown_observations(count, seed=8):
    """Observations the world really produces (a mix of episodes' states)."""
    vec = sdnav.VectorEnv(8, "ENV-I")
    obs, _ = vec.reset(seed=seed)
    rng = np.random.default_rng(seed)
    rows = [obs]
    while sum(len(r) for r in rows) < count:
        obs = vec.step(rng.uniform(-1, 1, (8, sdnav.ACTION_SIZE)).astype(np.float32))[0]
        rows.append(obs)
    return np.concatenate(rows)[:count]


class ModelFiles(unittest.TestCase):
    def test_models_act_like_sdnav_act(self):
        self.assertTrue(MODELS, "no data/models/*.safetensors")
        observations = flown_observations(50)
        with tempfile.TemporaryDirectory() as tmp:
            states = os.path.join(tmp, "states.csv")
            np.savetxt(states, observations, fmt="%.9g", delimiter=",")
            for model in MODELS:
                with self.subTest(model=os.path.basename(model)):
                    actions_csv = os.path.join(tmp, "actions.csv")
                    subprocess.run([support.SDNAV_BINARY, "act", "--model", model, "--input", states,
                                    "--output", actions_csv], check=True, capture_output=True)
                    with open(actions_csv) as f:
                        expected = np.array([[np.float32(v) for v in row.values()] for row in csv.DictReader(f)])
                    policy = sdnav.load_policy(model, sdnav.UavEnv("ENV-I"))
                    self.assertFalse(policy.stateful)
                    actions = policy(observations)
                    self.assertEqual((actions.shape, actions.dtype),
                                     ((len(observations), sdnav.ACTION_SIZE), np.float32))
                    np.testing.assert_array_equal(actions, expected)  # the same batched forward pass
                    # One observation is a one-row pass, bit for bit what `sdnav eval` computes
                    # (test_world_matches_cpp); a batch sums in another order: the last bits differ.
                    np.testing.assert_allclose(policy(observations[3]), expected[3], atol=1e-5)
                    self.assertEqual(policy.description["kind"], "model")
                    self.assertEqual(policy.series, policy.description["algorithm"])

    def test_loader_checks_arrive_with_the_cpp_message(self):
        model = MODELS[0]
        with self.assertRaisesRegex(ValueError, "target_distance_scale.*would mean something else here"):
            sdnav.load_policy(model, sdnav.UavEnv("ENV-I", target_distance_scale=900.0))
        sdnav.load_policy(model, sdnav.UavEnv("ENV-II"))  # density is not a scale of the observation
        cases = [
            (os.path.join(CORPUS, "valid_model_critic_tiny"), "holds a critic, not an actor"),
            (os.path.join(CORPUS, "bad_checksum"), "checksum mismatch"),
            (os.path.join(CORPUS, "bad_not_json"), "bad_not_json"),
        ]
        for path, message in cases:
            with self.subTest(path=os.path.basename(path)), self.assertRaisesRegex(ValueError, message):
                sdnav.load_policy(path)
        with self.assertRaisesRegex(FileNotFoundError, "No such file or directory: '/nonexistent/model.safetensors'"):
            sdnav.load_policy("/nonexistent/model.safetensors")

    def test_an_edited_or_unsigned_model_is_refused(self):
        # A shipped model with its obstacle block moved from the range finders' columns [4, 16) to
        # [5, 17): the same widths and tensors, so only the metadata checksum can tell.
        with open(os.path.join(support.MODELS_DIR, "sddpg-ENV-I-seed0.safetensors"), "rb") as f:
            data = f.read()
        (n,) = struct.unpack("<Q", data[:8])
        header = json.loads(data[8:8 + n])
        network = json.loads(header["__metadata__"]["network"])
        moved = [ref for block in network["blocks"] for ref in block["inputs"] if ref.get("begin") == 4]
        self.assertTrue(moved)
        for ref in moved:
            ref["begin"], ref["end"] = 5, 17
        header["__metadata__"]["network"] = json.dumps(network, separators=(",", ":"))
        unsigned = dict(header, __metadata__={k: v for k, v in header["__metadata__"].items()
                                              if k != "metadata_checksum"})
        with tempfile.TemporaryDirectory() as tmp:
            for name, edited, message in (("edited", header, "metadata checksum mismatch"),
                                          ("unsigned", unsigned, "missing metadata key 'metadata_checksum'")):
                text = json.dumps(edited, separators=(",", ":")).encode()
                path = os.path.join(tmp, name + ".safetensors")
                with open(path, "wb") as f:
                    f.write(struct.pack("<Q", len(text)) + text + data[8 + n:])
                with self.subTest(name), self.assertRaisesRegex(ValueError, message):
                    sdnav.load_policy(path)

    def test_a_five_megabyte_header_is_refused_not_hung_on(self):
        # 80,000 tensor entries (5 MB of JSON): read in linear time, then refused (not a model).
        entries = {f"t{i}": {"dtype": "F32", "shape": [1], "data_offsets": [4 * i, 4 * i + 4]} for i in range(80000)}
        text = json.dumps(dict(entries, __metadata__={}), separators=(",", ":")).encode()
        self.assertGreater(len(text), 5_000_000)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "huge.safetensors")
            with open(path, "wb") as f:
                f.write(struct.pack("<Q", len(text)) + text + b"\0" * (4 * 80000))
            with self.assertRaisesRegex(ValueError, "missing metadata key 'format'"):
                sdnav.load_policy(path)

    def test_bad_observations(self):
        policy = sdnav.load_policy(MODELS[0])
        size = sdnav.OBSERVATION_SIZE
        with self.assertRaisesRegex(ValueError, rf"observations must have shape \(2, {size}\), got \(2, {size - 1}\)"):
            policy(np.zeros((2, size - 1), np.float32))
        bad = np.zeros((2, sdnav.OBSERVATION_SIZE), np.float32)
        bad[1, 4] = np.inf
        with self.assertRaisesRegex(ValueError, r"observations\[1, 4\] is inf"):
            policy(bad)
        with self.assertRaisesRegex(ValueError, "at least one row"):
            policy(np.zeros((0, sdnav.OBSERVATION_SIZE), np.float32))


class Copies(unittest.TestCase):
    def test_a_pickled_model_acts_as_the_original_without_its_file(self):
        observations = flown_observations(40)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "actor.safetensors")
            shutil.copy(MODELS[0], path)
            policy = sdnav.load_policy(path, sdnav.UavEnv("ENV-I"))
            data = pickle.dumps(policy)
        twin = pickle.loads(data)  # the file is gone: the policy came from the bytes loaded
        np.testing.assert_array_equal(twin(observations), policy(observations))
        self.assertEqual((twin.description, twin.series), (policy.description, policy.series))
        np.testing.assert_array_equal(copy.deepcopy(policy)(observations), policy(observations))

    def test_a_pickled_baseline_starts_fresh_controllers_of_the_same_world(self):
        env = sdnav.UavEnv("ENV-III")
        apf = sdnav.baseline_policy("apf", env)
        observations = flown_observations(16)
        apf(observations)  # the controllers now hold state
        twin = pickle.loads(pickle.dumps(apf))
        self.assertTrue(twin.stateful)
        np.testing.assert_array_equal(twin(observations), sdnav.baseline_policy("apf", env)(observations))


class Memory(unittest.TestCase):
    """A model that reads its previous action keeps one memory per row, as a controller does."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.model = support.train_memory_model(cls.tmp.name)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rows_remember_their_own_actions_and_forget_them_at_reset(self):
        n, steps = 3, 80
        vec = sdnav.VectorEnv(n, "ENV-I", autoreset_mode=sdnav.AutoresetMode.SAME_STEP)
        batch = sdnav.load_policy(self.model, vec)
        self.assertTrue(batch.stateful)
        self.assertEqual(batch.description["actor_memory"], "previous_action")
        singles = [sdnav.load_policy(self.model, vec) for _ in range(n)]
        obs, _ = vec.reset(seed=70)
        ended = 0
        for _ in range(steps):
            actions = batch(obs)
            np.testing.assert_allclose(actions, np.stack([p(o) for p, o in zip(singles, obs)]), atol=1e-5)
            obs, _, terminated, truncated, _ = vec.step(actions)
            done = terminated | truncated
            batch.reset(done)  # the rows whose episodes ended start over with zeros
            for i in np.flatnonzero(done):
                singles[i].reset()
            ended += int(done.sum())
        self.assertGreater(ended, 0)
        # A fresh policy acts as one after reset(), and not as one that remembers.
        fresh = sdnav.load_policy(self.model, vec)
        first = fresh(obs)
        self.assertFalse(np.array_equal(fresh(obs), first), "the memory changes nothing: the test shows nothing")
        fresh.reset()
        np.testing.assert_array_equal(fresh(obs), first)

    def test_a_pickled_policy_starts_with_an_empty_memory(self):
        env = sdnav.UavEnv("ENV-I")
        policy = sdnav.load_policy(self.model, env)
        observations = flown_observations(8)
        first = policy(observations)
        policy(observations)  # now it remembers
        twin = pickle.loads(pickle.dumps(policy))
        self.assertTrue(twin.stateful)
        np.testing.assert_array_equal(twin(observations), first)


class LocalMapMemory(unittest.TestCase):
    """A memory of what the rays saw (actor_memory local_map), and a recurrent actor's state, go
    through the same seam in Python as in `sdnav act --episodes`: one flight's actions agree, row by
    row."""

    def test_a_flight_acts_as_sdnav_act_with_episodes(self):
        self.fly_as_sdnav_act("local_map", 0)

    def test_a_recurrent_actors_flight_acts_as_sdnav_act_with_episodes(self):
        self.fly_as_sdnav_act("none", 8)

    def fly_as_sdnav_act(self, memory, recurrent_width):
        with tempfile.TemporaryDirectory() as tmp:
            model = support.train_memory_model(tmp, memory, recurrent_width)
            env = sdnav.UavEnv("ENV-II")
            policy = sdnav.load_policy(model, env)
            self.assertEqual(policy.description["actor_memory"], memory)
            self.assertTrue(policy.stateful)
            rows, actions = [], []
            for episode, seed in enumerate((5, 6)):
                obs, _ = env.reset(seed=seed)
                policy.reset()
                for _ in range(40):
                    action = policy(obs)
                    rows.append([episode] + list(obs))
                    actions.append(action)
                    obs, _, terminated, truncated, _ = env.step(action)
                    if terminated or truncated:
                        break
            states, out = os.path.join(tmp, "states.csv"), os.path.join(tmp, "actions.csv")
            with open(states, "w") as f:
                f.writelines(",".join("%.9g" % v for v in row) + "\n" for row in rows)
            subprocess.run([support.SDNAV_BINARY, "act", "--model", model, "--env", "ENV-II", "--input", states,
                            "--episodes", "--output", out], check=True, capture_output=True)
            np.testing.assert_allclose(np.loadtxt(out, delimiter=",", skiprows=1), np.array(actions), atol=1e-5)
            # The memory matters: the same rows acted on one by one, each a fresh flight, differ.
            forgetful = np.stack([(policy.reset(), policy(np.array(r[1:], dtype=np.float32)))[1] for r in rows])
            self.assertGreater(np.max(np.abs(forgetful - np.array(actions))), 1e-4)


class Baselines(unittest.TestCase):
    def test_rows_are_independent_controllers(self):
        """A controller on a batch of n rows flies like n single-row controllers, one per world:
        apf in ENV-I, and the wall-follower in WALLS-SPARSE, where its memory of walls matters."""
        for name, world in (("apf", "ENV-I"), ("wallfollow", "WALLS-SPARSE")):
            with self.subTest(policy=name):
                self.rows_fly_like_single_controllers(name, world)

    def rows_fly_like_single_controllers(self, name, world):
        n, steps = 4, 150
        vec = sdnav.VectorEnv(n, world, autoreset_mode=sdnav.AutoresetMode.SAME_STEP)
        batch = sdnav.baseline_policy(name, vec)
        self.assertTrue(batch.stateful)
        envs = [sdnav.UavEnv(world) for _ in range(n)]
        singles = [sdnav.baseline_policy(name, env) for env in envs]
        obs, _ = vec.reset(seed=60)
        single_obs = [env.reset(seed=60 + i)[0] for i, env in enumerate(envs)]
        ended = 0
        for _ in range(steps):
            actions = batch(obs)
            single_actions = [p(o) for p, o in zip(singles, single_obs)]
            np.testing.assert_array_equal(actions, np.stack(single_actions))
            obs, _, terminated, truncated, _ = vec.step(actions)
            done = terminated | truncated
            batch.reset(done)  # the rows whose episodes ended start over
            for i, env in enumerate(envs):
                single_obs[i], _, term, trunc, _ = env.step(single_actions[i])
                if term or trunc:
                    single_obs[i] = env.reset()[0]
                    singles[i].reset()
            ended += int(done.sum())
        self.assertGreater(ended, 0)

    def test_names_and_errors(self):
        env = sdnav.UavEnv()
        self.assertEqual(sdnav.baseline_policy("straight", env).series, "straight")
        self.assertEqual(sdnav.baseline_policy("wallfollow", env).series, "wallfollow")
        with self.assertRaisesRegex(ValueError, r"unknown policy 'pid' \(known: straight, apf, wallfollow\)"):
            sdnav.baseline_policy("pid", env)
        with self.assertRaisesRegex(ValueError, "needs the env"):
            sdnav.baseline_policy("apf", None)
        policy = sdnav.baseline_policy("apf", env)
        policy(np.zeros((3, sdnav.OBSERVATION_SIZE), np.float32))
        with self.assertRaisesRegex(IndexError, "row 3 is not one of the 3 rows"):
            policy.reset([3])


if __name__ == "__main__":
    unittest.main()
