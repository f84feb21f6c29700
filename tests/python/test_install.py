"""`cmake --install` puts an importable sdnav package under the prefix."""
import os
import subprocess
import sys
import tempfile
import unittest


class Install(unittest.TestCase):
    def test_installed_package_imports_and_steps(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run([os.environ["SDNAV_CMAKE"], "--install", os.environ["SDNAV_BUILD_DIR"], "--prefix", prefix,
                            "--component", "python"], check=True, capture_output=True)
            site = os.path.join(prefix, os.environ["SDNAV_PYTHON_INSTALL_DIR"])
            probe = ("import sdnav; env = sdnav.UavEnv(); env.reset(seed=1); env.step([0.0, 0.0, 0.0]); "
                     "print(sdnav.__file__)")
            out = subprocess.run([sys.executable, "-c", probe], cwd=prefix, capture_output=True, text=True,
                                 env=dict(os.environ, PYTHONPATH=site))
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertEqual(out.stdout.strip(), os.path.join(site, "sdnav", "__init__.py"))


if __name__ == "__main__":
    unittest.main()
