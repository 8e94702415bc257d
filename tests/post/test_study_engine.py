"""post/softbond/engine.py Study.run: a test that fails before its run directory exists (the
executable not runnable, e.g. replaced by a rebuild while a study runs) is recorded as failed
and the study goes on."""

import io
import json
import os
import stat
import tempfile
import unittest

from softbond import engine as sb


class FailureBeforeTheRunDirectory(unittest.TestCase):
    def test_is_recorded_as_failed_and_the_study_finishes(self):
        with tempfile.TemporaryDirectory() as tmp:
            exe = os.path.join(tmp, "liggghts")
            with open(exe, "w") as f:
                f.write("#!/bin/sh\nexit 1\n")
            os.chmod(exe, stat.S_IRWXU)
            log = io.StringIO()
            study = sb.Study("test", os.path.join(tmp, "study"), jobs=1, exe=exe,
                             cache_dir=os.path.join(tmp, "samples"), stream=log)
            os.chmod(exe, stat.S_IRUSR)  # no longer executable once the study is set up
            job = sb.Job("ucs", sb.Sample("tiny", 1), label="ucs tiny")
            results = study.run([job])
            failed = os.path.join(study.dir, "runs", job.key, "failed.json")
            self.assertTrue(os.path.isfile(failed), log.getvalue())
            self.assertIn("error", json.load(open(failed)))
            self.assertIn("error", results[job.key])
            self.assertIn("1 of 1 tests failed", log.getvalue())


if __name__ == "__main__":
    unittest.main()
