"""The toy memory kind of tests/tools/toy_memory.cpp ("step_count"), registered in its one file and
linked into a second build of the module (tests/python/CMakeLists.txt), flies through the Python
seam as built-in kinds do: a model sdnav_with_toys trained with it keeps one memory per row of a
VectorEnv, restarted by reset(rows), and acts as `sdnav act` does on rows that spell the memory's
column out; the module without the toy refuses the model in one line naming the kind.

Run by CTest with PYTHONPATH at the toy build of the package, SDNAV_BINARY at sdnav_with_toys and
SDNAV_PLAIN_PYTHONPATH at the plain build."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import support
import sdnav


class ToyMemory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.model = support.train_memory_model(cls.tmp.name, "step_count")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rows_count_their_own_steps_as_sdnav_act_reads_them(self):
        n, steps = 3, 90
        vec = sdnav.VectorEnv(n, "ENV-I", autoreset_mode=sdnav.AutoresetMode.SAME_STEP, max_steps=25)
        policy = sdnav.load_policy(self.model, vec)
        self.assertTrue(policy.stateful)
        self.assertEqual(policy.description["actor_memory"], "step_count")
        obs, _ = vec.reset(seed=12)
        counts = np.zeros(n, dtype=int)  # each row's steps since its episode began
        ended = 0
        rows, actions = [], []
        for _ in range(steps):
            batch = policy(obs)
            rows.extend(list(o) + [0.25 * c] for o, c in zip(obs, counts))
            actions.append(batch)
            obs, _, terminated, truncated, _ = vec.step(batch)
            counts += 1
            done = terminated | truncated
            policy.reset(done)
            counts[done] = 0
            ended += int(done.sum())
        self.assertGreaterEqual(ended, n * (steps // 25))  # every row restarted its count
        with tempfile.TemporaryDirectory() as tmp:
            states, out = os.path.join(tmp, "states.csv"), os.path.join(tmp, "actions.csv")
            with open(states, "w") as f:
                f.writelines(",".join("%.9g" % v for v in row) + "\n" for row in rows)
            subprocess.run([support.SDNAV_BINARY, "act", "--model", self.model, "--input", states, "--output", out],
                           check=True, capture_output=True)
            expected = np.loadtxt(out, delimiter=",", skiprows=1)
        np.testing.assert_allclose(np.concatenate(actions), expected, atol=1e-5)
        # The count matters: the same rows read as first steps act otherwise.
        first_steps = np.stack([(policy.reset(), policy(np.array(r[:-1], dtype=np.float32)))[1] for r in rows[-n * 20:]])
        self.assertGreater(np.max(np.abs(first_steps - np.concatenate(actions)[-n * 20:])), 1e-4)

    def test_the_module_without_the_toy_refuses_the_model_in_one_line(self):
        plain = dict(os.environ, PYTHONPATH=os.environ["SDNAV_PLAIN_PYTHONPATH"])
        done = subprocess.run([sys.executable, "-c", "import sys, sdnav\n"
                               "try:\n    sdnav.load_policy(sys.argv[1])\n"
                               "except Exception as e:\n    print(e)\n    sys.exit(1)\n", self.model],
                              env=plain, capture_output=True, text=True)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertEqual(len(done.stdout.strip().splitlines()), 1, done.stdout)
        self.assertIn("step_count", done.stdout)


if __name__ == "__main__":
    unittest.main()
