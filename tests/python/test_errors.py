"""The exceptions a Python user meets (issue 23, "Loose or unclear errors"): TypeError for a value
of the wrong type, ValueError for a value out of range or a bad setting or file content,
FileNotFoundError for a missing file, RuntimeError for a call out of order; each one line naming
the argument."""
import os
import tempfile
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
        self.assert_error(TypeError, r"VectorEnv: n \(the number of worlds\) must be a whole number \(an int\), got 4.9",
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

    def test_policy_inputs(self):
        policy = sdnav.load_policy(MODEL)
        self.assert_error(ValueError, r"observations must be one observation of shape \(20,\) or a batch of shape "
                                      r"\(n, 20\), got shape \(2, 3, 20\)",
                          policy, np.zeros((2, 3, sdnav.OBSERVATION_SIZE), np.float32))
        self.assert_error(ValueError, r"got shape \(\)", policy, np.float32(0))
        self.assert_error(TypeError, r"load_policy: env must be an sdnav.UavEnv or sdnav.VectorEnv \(or a Gymnasium "
                                     r"wrapper of one\), got dict", sdnav.load_policy, MODEL, env={})
        self.assert_error(TypeError, "baseline_policy: env must be", sdnav.baseline_policy, "apf", [1])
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
        self.assert_error(ValueError, r"unknown recipe 'sdnav-9' \(known: paper, sdnav-1, sdnav-2\)", sdnav.UavEnv, recipe="sdnav-9")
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


if __name__ == "__main__":
    unittest.main()
