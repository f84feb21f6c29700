"""sdnav.UavEnv against Gymnasium's own checkers (gymnasium.utils.env_checker.check_env, and the
passive checker gymnasium.make wraps every env in) where Gymnasium is importable, and its own
promises everywhere (contract.py): info, scenes, config files, seeding, pickling, C++ errors as
exceptions, registration, and the numpy-only fallback."""
import copy
import json
import os
import pickle
import subprocess
import sys
import tempfile
import textwrap
import unittest
import warnings

import numpy as np

import support
import contract
import sdnav


@support.needs_gymnasium
class GymnasiumChecker(unittest.TestCase):
    def test_every_preset_passes_check_env(self):
        import gymnasium
        from gymnasium.utils.env_checker import check_env
        for preset in sdnav.PRESETS:
            for render_mode in (None, "rgb_array"):
                with self.subTest(preset=preset, render_mode=render_mode), warnings.catch_warnings():
                    warnings.simplefilter("error")  # a warning of the checker (an infinite bound, say) fails
                    # made by gymnasium.make, so that the checker finds the spec and tries the other render modes
                    check_env(gymnasium.make(f"sdnav/{preset}-v0", render_mode=render_mode).unwrapped)

    def test_made_envs_fly_under_the_passive_checker_without_a_warning(self):
        import gymnasium
        for preset in sdnav.PRESETS:
            with self.subTest(preset=preset), warnings.catch_warnings():
                warnings.simplefilter("error")
                env = gymnasium.make(f"sdnav/{preset}-v0", max_steps=80)
                self.assertIn("PassiveEnvChecker", str(env))
                obs, _ = env.reset(seed=3)
                rng = np.random.default_rng(3)
                for _ in range(3):  # episodes, each to its end
                    terminated = truncated = False
                    while not (terminated or truncated):
                        obs, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
                        self.assertTrue(env.observation_space.contains(obs))
                    obs, _ = env.reset()


class SdnavContract(unittest.TestCase):
    def test_every_preset_keeps_sdnav_s_promises(self):
        for preset in sdnav.PRESETS:
            with self.subTest(preset=preset):
                contract.check(lambda: sdnav.UavEnv(preset), seed=11)

    def test_sizes_are_the_cpp_constants(self):
        blocks = sdnav.OBSERVATION_BLOCKS
        self.assertEqual(blocks["internal"][0], 0)
        self.assertEqual(blocks["internal"][1], blocks["ranges"][0])
        self.assertEqual(blocks["ranges"][1], blocks["target"][0])
        self.assertEqual(blocks["target"][1], sdnav.OBSERVATION_SIZE)
        self.assertEqual(blocks["ranges"][1] - blocks["ranges"][0], sdnav.RANGE_FINDER_COUNT)
        self.assertEqual(sdnav.OUTCOMES, ("none", "success", "collision", "stray"))
        self.assertEqual(sdnav.VECTOR_ENV_MAX_WORLDS, 65536)

    def test_goal_distance_bound_is_finite_and_follows_the_stray_distance(self):
        goal = sdnav.OBSERVATION_BLOCKS["target"][0]
        for preset in sdnav.PRESETS:
            env = sdnav.UavEnv(preset)
            c = env.config
            self.assertTrue(np.all(np.isfinite(env.observation_space.high)), preset)
            self.assertEqual(env.observation_space.high[goal],
                             np.float32((c["stray_distance"] + c["max_speed"]) / c["target_distance_scale"]))
        near = sdnav.UavEnv(stray_distance=400.0)
        self.assertEqual(near.observation_space.high[goal], np.float32(450.0 / near.config["target_distance_scale"]))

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


class Seeding(unittest.TestCase):
    """Gymnasium's rule: an unseeded env draws fresh entropy, a seeded one is exactly reproducible."""

    def test_unseeded_envs_fly_different_worlds(self):
        firsts = [sdnav.UavEnv().reset()[0] for _ in range(4)]
        for i in range(4):
            for j in range(i):
                self.assertFalse(np.array_equal(firsts[i], firsts[j]), "two unseeded envs drew the same task")

    def test_a_seed_repeats_its_stream(self):
        a, b = sdnav.UavEnv(), sdnav.UavEnv()
        first = [a.reset(seed=8)[0]] + [a.reset()[0] for _ in range(3)]
        second = [b.reset(seed=8)[0]] + [b.reset()[0] for _ in range(3)]
        np.testing.assert_array_equal(first, second)
        self.assertFalse(np.array_equal(first[0], first[1]))  # reset() continues the stream
        self.assertEqual(a.np_random_seed, 8)

    @support.needs_gymnasium
    def test_made_envs_seed_as_gymnasium_does(self):
        import gymnasium
        made = [gymnasium.make("sdnav/ENV-I-v0") for _ in range(3)]
        unseeded = [env.reset()[0] for env in made]
        self.assertFalse(np.array_equal(unseeded[0], unseeded[1]) or np.array_equal(unseeded[1], unseeded[2]))
        np.testing.assert_array_equal(made[0].reset(seed=4)[0], made[1].reset(seed=4)[0])


class Pickling(unittest.TestCase):
    def test_a_copy_is_the_same_world_and_streams_awaiting_a_reset(self):
        def flown():
            env = sdnav.UavEnv("ENV-IV", render_mode="rgb_array", max_steps=90)
            env.reset(seed=12)
            env.step([0.5, 0.1, 0.0])
            return env
        env, untouched = flown(), flown()
        for make_copy in (lambda e: pickle.loads(pickle.dumps(e)), copy.deepcopy, copy.copy):
            with self.subTest(copy=make_copy):
                twin = make_copy(env)
                self.assertIsNot(twin._world, env._world)
                self.assertEqual((twin.config, twin.render_mode), (env.config, env.render_mode))
                self.assertEqual(twin.observation_space, env.observation_space)
                with self.assertRaisesRegex(RuntimeError, "call reset first"):
                    twin.step([0.0, 0.0, 0.0])  # the episode in flight is not carried
                self.assertEqual(twin.np_random.random(), flown().np_random.random())
                # The copy's next task is the one the original's stream draws next.
                np.testing.assert_array_equal(twin.reset()[0], flown().reset()[0])
                twin.step([1.0, 0.0, 0.0])
        # The copies flew worlds of their own: the original's episode goes on untouched.
        np.testing.assert_array_equal(env.step([0.2, 0.0, 0.0])[0], untouched.step([0.2, 0.0, 0.0])[0])

    def test_an_unseeded_copy_draws_fresh_entropy_too(self):
        a = pickle.loads(pickle.dumps(sdnav.UavEnv()))
        b = pickle.loads(pickle.dumps(sdnav.UavEnv()))
        self.assertFalse(np.array_equal(a.reset()[0], b.reset()[0]))

    @support.needs_gymnasium
    def test_made_and_wrapped_envs_pickle(self):
        import gymnasium
        env = gymnasium.wrappers.RecordEpisodeStatistics(gymnasium.make("sdnav/ENV-II-v0", max_steps=40))
        env.reset(seed=6)
        twin = pickle.loads(pickle.dumps(env))
        np.testing.assert_array_equal(twin.reset(seed=6)[0], env.reset(seed=6)[0])
        self.assertEqual(twin.unwrapped.config["max_steps"], 40)


class Scenes(unittest.TestCase):
    def test_saved_scene_replays_the_episode(self):
        for preset in ("ENV-I", "ENV-IV"):  # ENV-IV: the refreshed obstacle sets are saved too
            with self.subTest(preset=preset), tempfile.TemporaryDirectory() as tmp:
                env = sdnav.UavEnv(preset)
                actions = lambda step, obs: support.scheduled_action(step)  # noqa: E731
                first = contract.rollout(env, 21, actions, max_steps=120)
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
        # `sdnav config --env` prints the world a run trains in: the preset's, except that sdnav-3 and the recipes
        # on (sdnav-6 the default) train the paper's family at ENV-II's density 0.8 at least.
        for recipe in (None, "paper", "sdnav-1", "sdnav-2", "sdnav-3", "sdnav-4", "sdnav-5", "sdnav-6"):
            with self.subTest(recipe=recipe):
                flags = ["--recipe", recipe] if recipe else []
                printed = subprocess.run([support.SDNAV_BINARY, "config", "--algo", "sddpg", "--env", "ENV-III", *flags],
                                         check=True, capture_output=True, text=True).stdout
                training = json.loads(printed)["env"]
                self.assertEqual(training["density"], 0.6 if recipe in ("paper", "sdnav-1", "sdnav-2") else 0.8)
                training["density"] = 0.6  # ENV-III's, the world the preset flies
                self.assertEqual(sdnav.UavEnv("ENV-III", recipe=recipe).config, training)
                self.assertEqual(sdnav.VectorEnv(2, "ENV-III", recipe=recipe).config, training)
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


def run_probe(probe, pythonpath):
    """(exit status, stdout lines, stderr) of `probe` in a fresh interpreter with that PYTHONPATH."""
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(probe)], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=pythonpath))
    return out.returncode, out.stdout.splitlines(), out.stderr


class GymnasiumOrNumpy(unittest.TestCase):
    def test_without_gymnasium_only_numpy_is_needed(self):
        status, lines, stderr = run_probe('''
            import sys
            sys.modules["gymnasium"] = None  # as where it is not installed: import gymnasium fails
            import numpy as np, sdnav
            from sdnav._gym import gymnasium
            assert gymnasium is None
            env = sdnav.UavEnv()
            assert sdnav.UavEnv.__mro__[-1] is object and type(env.observation_space) is sdnav.Box
            assert not any(c.__module__.startswith("gymnasium") for c in sdnav.UavEnv.__mro__)
            assert len(sdnav.env_ids()) == len(sdnav.PRESETS)
            vec = sdnav.VectorEnv(2)
            assert vec.metadata["autoreset_mode"] is sdnav.AutoresetMode.NEXT_STEP
            assert [m.value for m in sdnav.AutoresetMode] == ["NextStep", "SameStep", "Disabled"]
            obs, _ = vec.reset(seed=1)
            assert vec.observation_space.contains(obs) and env.observation_space.contains(env.reset(seed=1)[0])
            print("ok")
        ''', os.environ.get("PYTHONPATH", ""))
        self.assertEqual((status, lines), (0, ["ok"]), stderr)

    @support.needs_gymnasium
    def test_with_gymnasium_1_0_the_vector_env_stays_a_plain_class(self):
        # 1.0 has no AutoresetMode, and its vector wrappers know no autoreset mode but next-step.
        status, lines, stderr = run_probe('''
            import gymnasium.vector
            del gymnasium.vector.AutoresetMode  # what Gymnasium 1.0 lacks
            import sdnav
            vec = sdnav.VectorEnv(2)
            assert not isinstance(vec, gymnasium.vector.VectorEnv)
            assert vec.metadata["autoreset_mode"] is sdnav.AutoresetMode.NEXT_STEP
            assert isinstance(sdnav.UavEnv(), gymnasium.Env)
            print("ok")
        ''', os.environ.get("PYTHONPATH", ""))
        self.assertEqual((status, lines), (0, ["ok"]), stderr)


@support.needs_gymnasium
class Registration(unittest.TestCase):
    def test_every_preset_is_registered_with_both_entry_points(self):
        import gymnasium
        self.assertEqual(sdnav.env_ids(), [f"sdnav/{p}-v0" for p in sdnav.PRESETS])
        for env_id, preset in zip(sdnav.env_ids(), sdnav.PRESETS):
            spec = gymnasium.spec(env_id)
            self.assertEqual((spec.entry_point, spec.vector_entry_point, spec.kwargs),
                             ("sdnav.env:UavEnv", "sdnav.vector:VectorEnv", {"preset": preset}))
        sdnav.register_envs()  # a second registration is a no-op
        self.assertEqual(sorted(i for i in gymnasium.registry if i.startswith("sdnav/")), sorted(sdnav.env_ids()))

    def test_make_builds_the_preset_with_its_overrides(self):
        import gymnasium
        env = gymnasium.make("sdnav/ENV-II-v0", max_steps=40, render_mode="rgb_array")
        self.assertIsInstance(env.unwrapped, sdnav.UavEnv)
        self.assertIs(type(env.observation_space), gymnasium.spaces.Box)
        self.assertEqual((env.unwrapped.config["density"], env.unwrapped.config["max_steps"]), (0.8, 40))
        env.reset(seed=4)
        self.assertEqual((env.unwrapped.np_random_seed, env.render().shape), (4, (sdnav.RENDER_HEIGHT,
                                                                                 sdnav.RENDER_WIDTH, 3)))
        self.assertEqual(env.spec.id, "sdnav/ENV-II-v0")


if __name__ == "__main__":
    unittest.main()
