"""sdnav.UavEnv against the Gymnasium contract (env_checker.py), plus its own promises: info,
scenes, config files, C++ errors as exceptions, and the Gymnasium-or-numpy fallback."""
import json
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np

import support
import env_checker
import sdnav


class GymnasiumContract(unittest.TestCase):
    def test_every_preset_passes_the_checker(self):
        for preset in sdnav.PRESETS:
            with self.subTest(preset=preset):
                env_checker.check_env(lambda: sdnav.UavEnv(preset), seed=11)

    def test_sizes_are_the_cpp_constants(self):
        blocks = sdnav.OBSERVATION_BLOCKS
        self.assertEqual(blocks["internal"][0], 0)
        self.assertEqual(blocks["internal"][1], blocks["ranges"][0])
        self.assertEqual(blocks["ranges"][1], blocks["target"][0])
        self.assertEqual(blocks["target"][1], sdnav.OBSERVATION_SIZE)
        self.assertEqual(blocks["ranges"][1] - blocks["ranges"][0], sdnav.RANGE_FINDER_COUNT)
        self.assertEqual(sdnav.OUTCOMES, ("none", "success", "collision", "stray"))

    def test_info_carries_the_state_and_reward_terms(self):
        env = sdnav.UavEnv("ENV-I")
        _, info = env.reset(seed=2)
        self.assertEqual(info["position"].shape, (3,))
        self.assertEqual(info["ranges"].shape, (sdnav.RANGE_FINDER_COUNT,))
        # The normalised ranges of the observation are the info's metres over the max range.
        obs, _, _, _, info = env.step([0.5, 0.0, 0.0])
        r0, r1 = sdnav.OBSERVATION_BLOCKS["ranges"]
        np.testing.assert_allclose(obs[r0:r1], info["ranges"] / env.config["range_finder_max_range"], rtol=1e-6)
        self.assertEqual(info["speed"], env.config["max_speed_change"] * 0.5)

    def test_truncation_at_max_steps(self):
        env = sdnav.UavEnv("ENV-I", density=0.0, max_steps=7)
        env.reset(seed=1)
        for step in range(1, 8):
            _, _, terminated, truncated, info = env.step([-1.0, 0.0, 0.0])  # hover in an empty world
            self.assertFalse(terminated)
            self.assertEqual(truncated, step == 7)
        self.assertEqual(info["outcome"], "stray")

    def test_unseeded_reset_continues_a_reproducible_stream(self):
        a, b = sdnav.UavEnv(), sdnav.UavEnv()
        first = [a.reset()[0] for _ in range(3)]
        second = [b.reset()[0] for _ in range(3)]
        np.testing.assert_array_equal(first, second)
        self.assertFalse(np.array_equal(first[0], first[1]))
        # The stream a fresh world starts is the one of seed 0.
        np.testing.assert_array_equal(first[0], sdnav.UavEnv().reset(seed=0)[0])


class Scenes(unittest.TestCase):
    def test_saved_scene_replays_the_episode(self):
        for preset in ("ENV-I", "ENV-IV"):  # ENV-IV: the refreshed obstacle sets are saved too
            with self.subTest(preset=preset), tempfile.TemporaryDirectory() as tmp:
                env = sdnav.UavEnv(preset)
                actions = lambda step, obs: support.scheduled_action(step)  # noqa: E731
                first = env_checker.rollout(env, 21, actions, max_steps=120)
                path = os.path.join(tmp, "scene.json")
                env.save_scene(path)
                replay = sdnav.UavEnv(preset)
                obs, _ = replay.reset(options={"scene": path})
                observations = [obs]
                for step in range(len(first[1])):
                    observations.append(replay.step(support.scheduled_action(step))[0])
                np.testing.assert_array_equal(np.array(observations), first[0])

    def test_bad_scene_file_is_an_exception_with_the_cpp_message(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scene.json")
            with open(path, "w") as f:
                json.dump({"world": {"size_x": 100}}, f)
            with self.assertRaisesRegex(ValueError, r"scene.json '.*scene.json': world lacks \"size_y\""):
                sdnav.UavEnv().reset(options={"scene": path})
            with self.assertRaisesRegex(FileNotFoundError, "No such file or directory: '.*missing.json'"):
                sdnav.UavEnv().reset(options={"scene": os.path.join(tmp, "missing.json")})
        with self.assertRaisesRegex(ValueError, "unknown option"):
            sdnav.UavEnv().reset(options={"scenery": "x"})


class Configs(unittest.TestCase):
    def test_presets_and_overrides(self):
        self.assertEqual(sdnav.UavEnv("ENV-II").config["density"], 0.8)
        env = sdnav.UavEnv("ENV-III", max_steps=50, reward_mode="sparse", density=np.float64(0.5))
        self.assertEqual((env.config["max_steps"], env.config["reward_mode"], env.config["density"]),
                         (50, "sparse", 0.5))
        self.assertEqual(env.config["area_factor"], 8.0)

    def test_a_preset_is_the_world_the_cli_flies_under_its_recipe(self):
        for recipe in (None, "paper", "sdnav-1", "sdnav-2"):
            with self.subTest(recipe=recipe):
                flags = ["--recipe", recipe] if recipe else []
                printed = subprocess.run([support.SDNAV_BINARY, "config", "--algo", "sddpg", "--env", "ENV-III", *flags],
                                         check=True, capture_output=True, text=True).stdout
                self.assertEqual(sdnav.UavEnv("ENV-III", recipe=recipe).config, json.loads(printed)["env"])
                self.assertEqual(sdnav.VectorEnv(2, "ENV-III", recipe=recipe).config, json.loads(printed)["env"])
        # the recipes differ in the reward only, and the default is not the paper's
        self.assertEqual(sdnav.UavEnv(recipe="paper").config["obstacle_penalty_scale"], 50.0)
        self.assertEqual(sdnav.UavEnv().config["obstacle_penalty_scale"], 0.0)

    def test_run_config_file(self):
        config = os.path.join(support.SOURCE_DIR, "data", "configs", "td3.json")
        with open(config) as f:
            expected = json.load(f)["env"]
        self.assertEqual(sdnav.UavEnv(config=config).config, expected)
        self.assertEqual(sdnav.UavEnv(config=config, max_steps=9).config["max_steps"], 9)
        with self.assertRaisesRegex(ValueError, "not both"):
            sdnav.UavEnv("ENV-I", config=config)
        with self.assertRaisesRegex(ValueError, "a recipe or a config file, not both"):
            sdnav.UavEnv(config=config, recipe="paper")

    def test_cpp_errors_keep_their_message(self):
        cases = [
            (dict(preset="ENV-V"), f"unknown environment preset 'ENV-V' \\(known: {', '.join(sdnav.PRESETS)}\\)"),
            (dict(densty=0.5), "unknown config key env.densty"),
            (dict(density=1.5), "config key env.density must be in \\[0, 1\\], got 1.5"),
            (dict(max_steps="many"), "config key env.max_steps must be a whole number, got \"many\""),
        ]
        for kwargs, message in cases:
            with self.subTest(kwargs=kwargs), self.assertRaisesRegex(ValueError, message):
                sdnav.UavEnv(**kwargs)
        with self.assertRaisesRegex(FileNotFoundError, "No such file or directory: '/nonexistent/run.json'"):
            sdnav.UavEnv(config="/nonexistent/run.json")
        with self.assertRaisesRegex(TypeError, "not a number"):
            sdnav.UavEnv(density=object())


# A TEST DOUBLE of Gymnasium, not Gymnasium: the few names of its documented API that sdnav uses
# (Env, register, make, registry, spaces.Box, vector.VectorEnv, vector.AutoresetMode), so that the
# code path taken when Gymnasium is importable runs here, where it is not installed.
FAKE_GYMNASIUM = textwrap.dedent('''
    """A stand-in with the parts of Gymnasium's API that sdnav uses, to test the code path."""
    import importlib
    registry = {}
    class Env:
        def reset(self, *, seed=None, options=None):
            raise AssertionError("sdnav seeds np_random itself; Env.reset is not called")
    def register(id, entry_point, kwargs=None, **rest):
        registry[id] = (entry_point, kwargs or {}, rest)
    def make(id, **kwargs):
        entry_point, defaults, _ = registry[id]
        module, name = entry_point.split(":")
        return getattr(importlib.import_module(module), name)(**{**defaults, **kwargs})
''')
FAKE_VECTOR = textwrap.dedent('''
    """The parts of gymnasium.vector that sdnav uses (1.1 and later: AutoresetMode)."""
    from enum import Enum
    class AutoresetMode(Enum):
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"
    class VectorEnv:
        metadata = {}
''')
FAKE_SPACES = textwrap.dedent('''
    import numpy as np
    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.low, self.high, self.shape, self.dtype = low, high, shape, dtype
''')


class GymnasiumOrNumpy(unittest.TestCase):
    def test_without_gymnasium_only_numpy_is_needed(self):
        from sdnav._gym import gymnasium
        self.assertIsNone(gymnasium, "these tests expect no Gymnasium installed")
        self.assertEqual(sdnav.UavEnv.__mro__[-1], object)
        self.assertFalse(any(c.__module__.startswith("gymnasium") for c in sdnav.UavEnv.__mro__))
        self.assertIs(type(sdnav.UavEnv().observation_space), sdnav.Box)
        self.assertEqual(len(sdnav.env_ids()), len(sdnav.PRESETS))

    def run_with_stand_in(self, vector_text, probe):
        """The stdout of `probe` run where `import gymnasium` finds the test double."""
        with tempfile.TemporaryDirectory() as tmp:
            for package, text in (("", FAKE_GYMNASIUM), ("spaces", FAKE_SPACES), ("vector", vector_text)):
                os.makedirs(os.path.join(tmp, "gymnasium", package), exist_ok=True)
                with open(os.path.join(tmp, "gymnasium", package, "__init__.py"), "w") as f:
                    f.write(text)
            environment = dict(os.environ, PYTHONPATH=tmp + os.pathsep + os.environ.get("PYTHONPATH", ""))
            out = subprocess.run([sys.executable, "-c", textwrap.dedent(probe)], env=environment, capture_output=True,
                                 text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            return out.stdout.splitlines()

    def test_with_gymnasium_1_0_the_vector_env_stays_a_plain_class(self):
        # 1.0 has no AutoresetMode, and its vector wrappers assume next-step autoreset.
        lines = self.run_with_stand_in("class VectorEnv:\n    metadata = {}\n", '''
            import gymnasium, sdnav
            vec = sdnav.VectorEnv(2)
            assert not isinstance(vec, gymnasium.vector.VectorEnv)
            assert vec.metadata["autoreset_mode"] is sdnav.AutoresetMode.SAME_STEP
            assert isinstance(sdnav.UavEnv(), gymnasium.Env)
            print("ok")
        ''')
        self.assertEqual(lines, ["ok"])

    def test_with_gymnasium_the_env_is_a_registered_gymnasium_env(self):
        probe = textwrap.dedent('''
            import gymnasium, sdnav
            print(sorted(gymnasium.registry))
            env = gymnasium.make("sdnav/ENV-II-v0", max_steps=40, render_mode=None)
            assert isinstance(env, gymnasium.Env) and isinstance(env, sdnav.UavEnv)
            assert type(env.observation_space) is gymnasium.spaces.Box
            assert env.config["density"] == 0.8 and env.config["max_steps"] == 40
            obs, info = env.reset(seed=4)
            assert env.np_random_seed == 4 and env.unwrapped is env and env.render() is None
            vec = sdnav.VectorEnv(2)
            assert isinstance(vec, gymnasium.vector.VectorEnv)
            assert vec.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.SAME_STEP
            sdnav.register_envs()        # a second registration is a no-op
            print("ok")
        ''')
        ids = [f"sdnav/{p}-v0" for p in sdnav.PRESETS]
        self.assertEqual(self.run_with_stand_in(FAKE_VECTOR, probe), [str(sorted(ids)), "ok"])


if __name__ == "__main__":
    unittest.main()
