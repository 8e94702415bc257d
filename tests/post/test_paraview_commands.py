"""The headless ParaView command lines of post/softbond/paraview/README.md, run as written
(placeholders replaced) on a small synthetic run: each must exit 0 and write a
non-empty PNG of the documented size class.  Without `-s "-screen 0 ... -noreset"`
xvfb-run's default screen makes pvbatch abort with "bad X server connection"."""

import os
import re
import shutil
import subprocess
import tempfile
import unittest

from test_render_cracks import REPO, make_run_dir, read_png

README = os.path.join(REPO, "post", "softbond", "paraview", "README.md")


def documented_commands():
    """Every command of the README that starts an X server with xvfb-run."""
    with open(README) as f:
        text = f.read()
    found = re.findall(r"`([^`\n]*xvfb-run -a -s [^`\n]*)`", text)
    found += [line.strip() for line in text.splitlines()
              if line.startswith("    ") and "xvfb-run -a -s" in line]
    return found


class DocumentedParaViewCommands(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="paraview-commands-")
        cls.run_dir = make_run_dir(os.path.join(cls.tmp, "run"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_documented_xvfb_command_gives_the_screen_options(self):
        commands = documented_commands()
        self.assertGreaterEqual(len(commands), 3, commands)
        with open(README) as f:
            bare = re.findall(r"xvfb-run -a pv\w+", f.read())
        self.assertEqual(bare, [], "xvfb-run without -s before pvbatch/pvpython")

    def run_documented(self, command, out_png):
        for placeholder, value in ((r"\bRUN_DIR\b", self.run_dir), (r"\bOUT\.png\b", out_png),
                                   (r"\bRUN\b", self.run_dir), (r"\bout\.png\b", out_png)):
            command = re.sub(placeholder, value, command)
        if "cracks_view.py" in command and "CRACKS_SCREENSHOT" not in command:
            command = "CRACKS_SCREENSHOT=%s %s" % (out_png, command)
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # as a user types it
        proc = subprocess.run(command, shell=True, cwd=REPO, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True,
                              errors="replace", timeout=300)
        self.assertEqual(proc.returncode, 0, command + "\n" + proc.stdout)
        self.assertGreater(os.path.getsize(out_png), 0, command)
        width, height, _ = read_png(out_png)
        self.assertGreaterEqual(min(width, height), 100, command)  # a picture, not a stub

    def test_documented_commands_render_a_png_headless(self):
        for i, command in enumerate(documented_commands()):
            with self.subTest(command=command):
                self.run_documented(command, os.path.join(self.tmp, "doc-%d.png" % i))


if __name__ == "__main__":
    unittest.main()
