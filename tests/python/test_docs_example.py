"""docs/python.md's example runs as printed and reports both policies."""
import os
import subprocess
import sys
import unittest

import support


class DocsExample(unittest.TestCase):
    def test_example_runs(self):
        with open(os.path.join(support.SOURCE_DIR, "docs", "python.md")) as f:
            text = f.read()
        section = text[text.index("## Example"):]
        code = section[section.index("```python\n") + len("```python\n"):]
        code = code[:code.index("```")]
        self.assertLessEqual(len(code.splitlines()), 25, "the example should stay short")
        out = subprocess.run([sys.executable, "-c", code], cwd=support.SOURCE_DIR, capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = out.stdout.splitlines()
        self.assertEqual([line.split(":")[0] for line in lines], ["apf", "sddpg"])
        for line in lines:
            self.assertRegex(line, r"^\w+: \d+\.\d% success in 128 missions$")
        # The rates the doc quotes are the ones the example prints.
        for line in lines:
            self.assertIn(f"`{line}`", text)


if __name__ == "__main__":
    unittest.main()
