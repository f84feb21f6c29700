"""The exceptions a Python user meets: TypeError for a value of the wrong type, ValueError for a
value out of range or a bad setting or file content, FileNotFoundError for a missing file,
RuntimeError for a call out of order; each one line naming the argument. And a battery of bad
calls run in a fresh interpreter: every one raises, none crashes it."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np

import support
import sdnav

MODEL = os.path.join(support.MODELS_DIR, "sddpg-ENV-I-seed0.safetensors")


class ErrorTypes(unittest.TestCase):
    def assert_error(self, kind, pattern, call, *args, **kwargs):
        with self.assertRaises(kind) as caught:
            call(*args, **kwargs)
        message = str(caught.exception)
        self.assertRegex(message, pattern)
        self.assertNotIn("\n", message, "one line")
        self.assertNotIn("incompatible function arguments", message, "no pybind signature dump")

    def test_numbers_of_worlds(self):
        self.assert_error(TypeError, r"VectorEnv: num_envs \(the number of worlds\) must be a whole number \(an int\), got 4.9",
                          sdnav.VectorEnv, 4.9)
        self.assert_error(TypeError, "got '3' of type str", sdnav.VectorEnv, "3")
        self.assert_error(TypeError, "got True of type bool", sdnav.VectorEnv, True)
        self.assert_error(ValueError, r"must be in \[1, 65536\], got 0", sdnav.VectorEnv, 0)
        self.assert_error(ValueError, r"must be in \[1, 65536\], got 10000000", sdnav.VectorEnv, 10 ** 7)
        # Each world keeps its scene: n times the obstacles an episode may hold is bounded too.
        self.assert_error(ValueError, r"VectorEnv: 1000 worlds of up to 70000 obstacles an episode would hold 7e\+07, "
                                      r"more than the 8e\+06 a VectorEnv may", sdnav.VectorEnv, 1000, "ENV-IV",
                          area_factor=100, density=1.0)
        self.assertEqual(sdnav.VectorEnv(np.int64(2)).num_envs, 2)  # numpy integers are whole numbers

    def test_seeds(self):
        env, vec = sdnav.UavEnv(), sdnav.VectorEnv(3)
        for reset in (env.reset, vec.reset):
            with self.subTest(reset=reset.__qualname__):
                self.assert_error(TypeError, "seed must be a whole number \\(an int\\), got 1.9", reset, seed=1.9)
                self.assert_error(TypeError, "got '7' of type str", reset, seed="7")
                self.assert_error(ValueError, r"seed must be in \[0, 18446744073709551615\], got 18446744073709551616",
                                  reset, seed=2 ** 64)
                self.assert_error(ValueError, r"got -1", reset, seed=-1)
        self.assert_error(TypeError, r"seed\[1\] must be a whole number", vec.reset, seed=[1, 2.5, 3])
        self.assert_error(ValueError, r"seed \+ 2 \(the last world's\) must be below 2\*\*64", vec.reset, seed=2 ** 64 - 2)
        env.reset(seed=2 ** 64 - 1)  # the largest seed is a seed
        vec.reset(seed=[2 ** 64 - 1] * 3)
        for reset in (env.reset, vec.reset):  # a 0-d integer array is a whole number, as np.int64 is
            reset(seed=np.array(5))
            self.assert_error(TypeError, r"seed must be a whole number \(an int\), got array\(5.5\)", reset,
                              seed=np.array(5.5))

    def test_actions_that_are_not_real_numbers(self):
        env, vec = sdnav.UavEnv(), sdnav.VectorEnv(2)
        env.reset(seed=1)
        vec.reset(seed=1)
        cases = [("a str", "0.5", r"action must be real numbers \(a float32 array, or a list of numbers\), got str '0.5'"),
                 ("a dict", {"speed": 1}, r"got dict \{'speed': 1\}"),
                 ("None", None, "got NoneType None"),
                 ("strings", ["a", "b", "c"], r"got list \['a', 'b', 'c'\]"),
                 ("complex", np.array([0.5 + 1j, 0, 0]), r"got complex numbers \(the imaginary part would be dropped\)"),
                 ("an object array", np.array([object()] * 3), "got a numpy array of dtype object")]
        for name, action, pattern in cases:
            with self.subTest(name):
                self.assert_error(TypeError, pattern, env.step, action)
                self.assert_error(TypeError, pattern.replace("action ", "actions "), vec.step,
                                  np.stack([action] * 2) if isinstance(action, np.ndarray) else action)
        policy = sdnav.load_policy(MODEL)
        self.assert_error(TypeError, r"observations must be real numbers .* got complex", policy,
                          np.zeros(sdnav.OBSERVATION_SIZE, complex))
        # A refused action changed nothing: the episode goes on from where it was.
        twin = sdnav.UavEnv()
        twin.reset(seed=1)
        np.testing.assert_array_equal(env.step([0.5, 0, 0])[0], twin.step([0.5, 0, 0])[0])

    def test_policy_inputs(self):
        policy = sdnav.load_policy(MODEL)
        self.assert_error(ValueError, r"observations must be one observation of shape \(20,\) or a batch of shape "
                                      r"\(n, 20\), got shape \(2, 3, 20\)",
                          policy, np.zeros((2, 3, sdnav.OBSERVATION_SIZE), np.float32))
        self.assert_error(ValueError, r"got shape \(\)", policy, np.float32(0))
        self.assert_error(TypeError, r"load_policy: env must be an sdnav.UavEnv or sdnav.VectorEnv \(or a Gymnasium "
                                     r"wrapper of one\), got dict", sdnav.load_policy, MODEL, env={})
        self.assert_error(TypeError, "baseline_policy: env must be", sdnav.baseline_policy, "apf", [1])
        apf = sdnav.baseline_policy("apf", sdnav.UavEnv())
        apf(np.zeros((2, sdnav.OBSERVATION_SIZE), np.float32))
        self.assert_error(TypeError, r"policy.reset: rows must be row indices \(whole numbers\) or a boolean mask, "
                                     r"got \[0.7\]", apf.reset, [0.7])
        self.assert_error(TypeError, "got 'all'", apf.reset, "all")
        self.assert_error(FileNotFoundError, r"\[Errno 2\] No such file or directory: '/nonexistent/m.safetensors'",
                          sdnav.load_policy, "/nonexistent/m.safetensors")
        with tempfile.TemporaryDirectory() as tmp:
            self.assert_error(IsADirectoryError, "Is a directory", sdnav.load_policy, tmp)
            damaged = os.path.join(tmp, "damaged.safetensors")
            with open(MODEL, "rb") as f, open(damaged, "wb") as g:
                g.write(f.read()[:-4])
            self.assert_error(ValueError, "damaged.safetensors", sdnav.load_policy, damaged)

    def test_settings(self):
        self.assert_error(ValueError, r"config key env.density must be in \[0, 1\], got 1.5", sdnav.UavEnv, density=1.5)
        self.assert_error(ValueError, "config key env.density must be a finite number, got nan",
                          sdnav.UavEnv, density=float("nan"))
        self.assert_error(ValueError, "config key env.range_finder_angles must be a finite number, got inf",
                          sdnav.UavEnv, range_finder_angles=[float("inf")] * 12)
        self.assert_error(ValueError, "unknown config key env.densty", sdnav.VectorEnv, 2, densty=0.5)
        self.assert_error(ValueError, "unknown environment preset 'ENV-V'", sdnav.UavEnv, "ENV-V")
        self.assert_error(TypeError, "preset must be a name such as 'ENV-I' \\(a str\\), got 5", sdnav.UavEnv, 5)
        self.assert_error(ValueError, r"unknown recipe 'sdnav-9' \(known: paper, sdnav-1, sdnav-2, sdnav-3, sdnav-4, sdnav-5, sdnav-6\)", sdnav.UavEnv, recipe="sdnav-9")
        self.assert_error(TypeError, "recipe must be a name such as 'paper' \\(a str\\), got 2", sdnav.VectorEnv, 2, recipe=2)
        self.assert_error(ValueError, "config key env.grid_period must be coarse enough for at most 500000 grid cells",
                          sdnav.UavEnv, grid_period=1.0, min_spacing=1.0, cylinder_radius=0.2, box_half_size=0.2)
        self.assert_error(FileNotFoundError, "No such file or directory: '/nonexistent/run.json'",
                          sdnav.UavEnv, config="/nonexistent/run.json")
        with tempfile.TemporaryDirectory() as tmp:
            broken = os.path.join(tmp, "run.json")
            with open(broken, "w") as f:
                f.write('{"env": {"density": 2}}')
            self.assert_error(ValueError, "config key env.density must be in", sdnav.UavEnv, config=broken)

    def test_box_converts_lists_as_gymnasium_does(self):
        space = sdnav.UavEnv().action_space
        self.assertTrue(space.contains([0, 0, 0]))
        self.assertTrue(space.contains((0.5, -1, 1)))
        self.assertFalse(space.contains([0, 0, 2]))
        self.assertFalse(space.contains([0, 0]))
        self.assertFalse(space.contains(["a", "b", "c"]))
        self.assertFalse(space.contains(np.zeros(3, np.float64)))  # an array keeps its dtype: float64 is no float32

    def test_calls_out_of_order(self):
        env = sdnav.UavEnv()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scene.json")
            self.assert_error(RuntimeError, r"save_scene before any reset: there is no episode yet \(call reset first\)",
                              env.save_scene, path)
            self.assertFalse(os.path.exists(path))
            self.assert_error(FileNotFoundError, "No such file or directory", env.save_scene,
                              os.path.join(tmp, "no", "scene.json"))
        self.assert_error(RuntimeError, r"call reset first", env.step, [0.0, 0.0, 0.0])


# Calls with wrong, out-of-range or absurd arguments on every public object and method; each must
# raise a Python exception (any type: the point is that the interpreter survives).
BATTERY = textwrap.dedent('''
    import os, sys, numpy as np, sdnav
    model = os.path.join(os.environ["SDNAV_SOURCE_DIR"], "data", "models", "sddpg-ENV-I-seed0.safetensors")
    env, vec = sdnav.UavEnv(), sdnav.VectorEnv(3)
    apf, actor = sdnav.baseline_policy("apf", env), sdnav.load_policy(model)
    values = [None, True, -1, 2 ** 70, 1.5, float("nan"), float("inf"), 1j, "", "x", b"x", [], [None], {}, {"a": 1},
              object(), np.array([]), np.zeros((0, 3)), np.zeros((2, 2, 2)), np.array(["a"] * 3),
              np.full(3, np.nan), np.zeros(3, complex), np.zeros(10 ** 6), range(3), sdnav]
    calls = []
    for v in values:
        calls += [lambda v=v: sdnav.UavEnv(v), lambda v=v: sdnav.UavEnv(density=v), lambda v=v: sdnav.UavEnv(config=v),
                  lambda v=v: sdnav.UavEnv(recipe=v), lambda v=v: sdnav.UavEnv(render_mode=v),
                  lambda v=v: sdnav.VectorEnv(v), lambda v=v: sdnav.VectorEnv(2, autoreset_mode=v),
                  lambda v=v: sdnav.VectorEnv(2, max_steps=v), lambda v=v: env.reset(seed=v),
                  lambda v=v: env.reset(options=v), lambda v=v: env.reset(options={"scene": v}),
                  lambda v=v: vec.reset(seed=v), lambda v=v: vec.reset(options={"reset_mask": v}),
                  lambda v=v: env.step(v), lambda v=v: vec.step(v), lambda v=v: env.save_scene(v),
                  lambda v=v: apf(v), lambda v=v: actor(v), lambda v=v: apf.reset(v),
                  lambda v=v: sdnav.load_policy(v), lambda v=v: sdnav.load_policy(model, v),
                  lambda v=v: sdnav.baseline_policy(v, env), lambda v=v: sdnav.baseline_policy("apf", v)]
    accepted = 0
    for call in calls:
        try:
            call()
            accepted += 1
        except Exception as e:
            assert str(e) and "\\n" not in str(e) or type(e).__name__ == "AssertionError", repr(e)
    print(len(calls), accepted)
''')


class NoCrash(unittest.TestCase):
    def test_a_battery_of_bad_calls_raises_and_never_crashes(self):
        with tempfile.TemporaryDirectory() as tmp:  # save_scene("x") writes where it runs
            out = subprocess.run([sys.executable, "-c", BATTERY], capture_output=True, text=True, timeout=600, cwd=tmp)
        self.assertEqual(out.returncode, 0, f"exit status {out.returncode} (-11: a segfault)\n{out.stderr[-3000:]}")
        calls, accepted = map(int, out.stdout.split())
        self.assertGreater(calls, 500)
        self.assertLess(accepted, calls // 5)  # a few are valid (reset(seed=-1) is not; seed True is not...)


if __name__ == "__main__":
    unittest.main()
