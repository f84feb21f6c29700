"""UavEnv's render_mode as Gymnasium has it: None (render() returns None) or "rgb_array", the top
view of the current flight drawn by the figures' map code (tools/plot/top_view.h) as an
(RENDER_HEIGHT, RENDER_WIDTH, 3) uint8 RGB array."""
import os
import tempfile
import unittest

import numpy as np

import support  # noqa: F401
import render_picture
import sdnav


def near(frame, rgb, tolerance=30):
    """How many pixels are within `tolerance` of colour `rgb` in every channel."""
    return int(np.sum(np.all(np.abs(frame.astype(int) - np.array(rgb)) <= tolerance, axis=2)))


class RenderModes(unittest.TestCase):
    def test_none_is_the_default_and_renders_nothing(self):
        env = sdnav.UavEnv()
        self.assertIsNone(env.render_mode)
        env.reset(seed=1)
        self.assertIsNone(env.render())
        self.assertIsNone(sdnav.UavEnv(render_mode=None).render_mode)

    def test_declared_modes_and_refusals(self):
        self.assertEqual(sdnav.UavEnv.metadata["render_modes"], ["rgb_array"])
        self.assertGreater(sdnav.UavEnv.metadata["render_fps"], 0)
        with self.assertRaisesRegex(ValueError, r"render_mode must be None or one of \['rgb_array'\], got 'human'"):
            sdnav.UavEnv(render_mode="human")
        with self.assertRaisesRegex(RuntimeError, "render before any reset: there is no episode yet"):
            sdnav.UavEnv(render_mode="rgb_array").render()


class RgbArray(unittest.TestCase):
    def setUp(self):
        self.env = sdnav.UavEnv("ENV-II", render_mode="rgb_array")
        self.policy = sdnav.baseline_policy("apf", self.env)

    def fly(self, steps):
        obs = self.obs
        for _ in range(steps):
            obs, _, terminated, truncated, _ = self.env.step(self.policy(obs))
            if terminated or truncated:
                break
        self.obs = obs
        return self.env.render()

    def test_frame_shape_and_type(self):
        self.obs, _ = self.env.reset(seed=3)
        frame = self.env.render()
        self.assertEqual(frame.shape, (sdnav.RENDER_HEIGHT, sdnav.RENDER_WIDTH, 3))
        self.assertEqual(frame.dtype, np.uint8)
        self.assertTrue(frame.flags.c_contiguous)

    def test_markers_are_in_rgb_order(self):
        # The figures' start marker is red (220, 40, 40) and the goal green (40, 170, 60), in RGB;
        # a frame left in OpenCV's BGR order would show the start blue.
        self.obs, _ = self.env.reset(seed=3)
        frame = self.env.render()
        self.assertGreater(near(frame, (220, 40, 40)), 20)
        self.assertGreater(near(frame, (40, 170, 60)), 20)
        self.assertEqual(near(frame, (40, 40, 220)), 0)

    def test_the_frame_follows_the_flight(self):
        self.obs, _ = self.env.reset(seed=3)
        start = self.env.render()
        np.testing.assert_array_equal(self.env.render(), start)  # drawing changes nothing
        later = self.fly(40)
        changed = np.any(later != start, axis=2).sum()
        self.assertGreater(changed, 200, "40 steps of path drawn")
        self.obs, _ = self.env.reset(seed=3)  # a reset starts a new path: the first frame again
        np.testing.assert_array_equal(self.env.render(), start)

    def test_the_picture_script_writes_a_png_of_the_frame(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "frame.png")
            render_picture.write_png(path, render_picture.flight_frame("ENV-I", seed=2, steps=5))
            with open(path, "rb") as f:
                data = f.read()
        self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
        width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
        self.assertEqual((height, width), (sdnav.RENDER_HEIGHT, sdnav.RENDER_WIDTH))


if __name__ == "__main__":
    unittest.main()
