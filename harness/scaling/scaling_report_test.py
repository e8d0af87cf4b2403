#!/usr/bin/python3
"""scaling_report's rerun rule: a raw result counts as done only when it has the frames per run
asked for, so that a report never mixes first-frame and warm-frame runs."""
import json
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from scaling_report import measured  # noqa: E402


class Rerun(unittest.TestCase):
    def test_only_a_result_of_the_same_frame_count_is_done(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / "t1-r1-c1.json"
            self.assertFalse(measured(p, 3))  # not there
            p.write_text(json.dumps({"parameters": {"repeat": 1}, "renderSeconds": {"median": 1.0}}))
            self.assertFalse(measured(p, 3))
            self.assertTrue(measured(p, 1))
            p.write_text('{"parameters": {"repeat": 3}')  # cut short
            self.assertFalse(measured(p, 3))
            p.write_text("[]")
            self.assertFalse(measured(p, 3))


if __name__ == "__main__":
    unittest.main()
