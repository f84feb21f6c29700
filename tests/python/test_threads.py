"""Python threads sharing one object: each reproducer runs in its own interpreter, so that a crash
(exit -11, as before the per-object locks) fails the test with its exit status instead of taking
the test runner down. Every C++ call runs under the object's lock, taken after releasing the GIL
for a long call or while holding it for a short one when the lock is free (tools/python/bindings.h,
locked), so these pass, and the results are the ones of some serial order of the calls."""
import os
import subprocess
import sys
import textwrap
import unittest

import support  # noqa: F401  (puts the build's sdnav on the path through PYTHONPATH)

PRELUDE = textwrap.dedent("""
    import sys, threading
    import numpy as np
    import sdnav

    def run_threads(*targets):
        errors = []
        def guarded(target):
            try:
                target()
            except BaseException as e:  # reported by the parent test
                errors.append(f"{type(e).__name__}: {e}")
        threads = [threading.Thread(target=guarded, args=(t,)) for t in targets]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        if errors:
            sys.exit("thread failed: " + errors[0])
""")


def run_reproducer(body, timeout=600):
    """(exit status, stdout, stderr) of the reproducer in a fresh interpreter."""
    out = subprocess.run([sys.executable, "-c", PRELUDE + textwrap.dedent(body)], capture_output=True, text=True,
                         timeout=timeout, env=dict(os.environ))
    return out.returncode, out.stdout, out.stderr


class SharedObjects(unittest.TestCase):
    def assert_ran(self, body):
        status, stdout, stderr = run_reproducer(body)
        self.assertEqual(status, 0, f"exit status {status} (-11: a segfault)\n{stderr[-2000:]}")
        return stdout

    def test_one_apf_policy_called_with_300_and_3_rows_from_two_threads(self):
        # Before the locks: BatchPolicy::call resized its controllers under the GIL, released it,
        # then used them while the other thread's call replaced them (a jump into freed heap, 2 runs
        # in 3). Here a long call (300 rows: it releases the GIL under the lock) meets short ones
        # (3 rows: they keep the GIL while the lock is free, and wait without it when it is not).
        out = self.assert_ran("""
            env = sdnav.VectorEnv(300, "ENV-I")
            obs, _ = env.reset(seed=3)
            policy = sdnav.baseline_policy("apf", env)
            fresh = {rows: sdnav.baseline_policy("apf", env)(obs[:rows]) for rows in (300, 3)}
            calls = {300: 0, 3: 0}
            def caller(rows, count):
                def run():
                    for _ in range(count):
                        actions = policy(obs[:rows])
                        assert actions.shape == (rows, sdnav.ACTION_SIZE) and actions.dtype == np.float32
                        assert np.all(np.abs(actions) <= 1)
                        calls[rows] += 1
                return run
            run_threads(caller(300, 400), caller(3, 4000))
            # A call is atomic: with rows of one number after the other's, it starts fresh controllers.
            policy(obs[:3])
            assert np.array_equal(policy(obs[:300]), fresh[300])
            print(calls[300], calls[3])
        """)
        self.assertEqual(out.split(), ["400", "4000"])

    def test_one_world_stepped_and_reset_from_two_threads(self):
        # Before: reset(seed) rebuilt the scene and its grid while a step cast rays into them
        # (1 crash in 3 runs). Now every reset is whole: it returns seed i's own first observation.
        out = self.assert_ran("""
            env = sdnav.UavEnv("ENV-IV")
            resets = 2000
            expected = [sdnav.UavEnv("ENV-IV").reset(seed=i)[0] for i in range(resets)]
            env.reset(seed=0)
            stop = threading.Event()
            counts = {"steps": 0, "refused": 0}
            def stepper():
                rng = np.random.default_rng(1)
                while not stop.is_set():
                    try:
                        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
                    except RuntimeError as e:  # the episode ended: the other thread resets
                        assert "call reset first" in str(e), e
                        counts["refused"] += 1
                        continue
                    assert env.observation_space.contains(obs) and 1 <= info["step"] <= 300
                    counts["steps"] += 1
            def resetter():
                try:
                    for i in range(resets):
                        obs, info = env.reset(seed=i)
                        assert np.array_equal(obs, expected[i]), f"reset(seed={i}) torn"
                        assert info["step"] == 0
                finally:
                    stop.set()
            run_threads(stepper, resetter)
            print(counts["steps"] > 0)
        """)
        self.assertEqual(out.split(), ["True"])

    def test_one_vector_env_stepped_from_two_threads(self):
        # Before: no crash, but the worlds were stepped by both threads at once: 212 spurious
        # "call reset first" errors. Now the steps are serialised; with the same actions in both
        # threads their order does not matter, so the worlds end where 2 x 1500 serial steps end.
        out = self.assert_ran("""
            n, calls = 16, 1500
            actions = np.random.default_rng(2).uniform(-1, 1, (n, sdnav.ACTION_SIZE)).astype(np.float32)
            shared, serial = sdnav.VectorEnv(n, "ENV-I"), sdnav.VectorEnv(n, "ENV-I")
            shared.reset(seed=5)
            serial.reset(seed=5)
            def stepper():
                for _ in range(calls):
                    obs, rewards, terminated, truncated, info = shared.step(actions)
                    assert shared.observation_space.contains(obs)
            run_threads(stepper, stepper)
            for _ in range(2 * calls):
                serial.step(actions)
            a, b = shared.step(actions), serial.step(actions)
            assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
            assert np.array_equal(a[4]["episode_return"], b[4]["episode_return"])
            print("same")
        """)
        self.assertEqual(out.split(), ["same"])

    def test_many_threads_in_any_order_never_crash(self):
        # Eight threads calling everything public on shared objects in random orders: the only
        # exceptions allowed are the documented refusals of calls out of order.
        out = self.assert_ran("""
            import os, random, tempfile
            folder = tempfile.mkdtemp()
            model = os.path.join(os.environ["SDNAV_SOURCE_DIR"], "data", "models", "sddpg-ENV-I-seed0.safetensors")
            world = sdnav.UavEnv("ENV-IV", render_mode="rgb_array")
            vec = sdnav.VectorEnv(8, "ENV-IV")
            apf, actor = sdnav.baseline_policy("apf", vec), sdnav.load_policy(model, vec)
            calls = [
                lambda r: world.reset(seed=r.randrange(50)),
                lambda r: world.reset(),
                lambda r: world.step(world.action_space.sample()),
                lambda r: world.render(),
                lambda r: world.save_scene(os.path.join(folder, f"s{r.randrange(3)}.json")),
                lambda r: world.reset(options={"scene": os.path.join(folder, f"s{r.randrange(3)}.json")}),
                lambda r: world.episode_config,
                lambda r: vec.reset(seed=r.randrange(50)),
                lambda r: vec.step(vec.action_space.sample()),
                lambda r: apf(np.zeros((r.choice([1, 3, 8]), sdnav.OBSERVATION_SIZE), np.float32)),
                lambda r: apf.reset(r.choice([None, [0], np.ones(3, bool)])),
                lambda r: actor(np.zeros((r.choice([1, 8]), sdnav.OBSERVATION_SIZE), np.float32)),
            ]
            allowed = ("call reset first", "no episode yet", "No such file", "is not one of the")
            finished = []  # list.append is atomic under the GIL; an int's += is not
            def worker(seed):
                def run():
                    r = random.Random(seed)
                    for _ in range(400):
                        try:
                            r.choice(calls)(r)
                        except (RuntimeError, IndexError, FileNotFoundError, ValueError) as e:
                            assert any(a in str(e) for a in allowed), f"{type(e).__name__}: {e}"
                        finished.append(seed)
                return run
            run_threads(*(worker(s) for s in range(8)))
            print(len(finished))
        """)
        self.assertEqual(out.split(), ["3200"])


if __name__ == "__main__":
    unittest.main()
