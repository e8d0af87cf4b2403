#!/usr/bin/python3
"""perf_report's rounds: every algorithm once per round before the next round, and ratios taken
within rounds, so that a host that slows down between rounds moves no ratio."""
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from perf_report import KEEP_MARKER, README_BEGIN, README_END, schedule, summarize, write_readmes  # noqa: E402


class Rounds(unittest.TestCase):
    def test_each_round_runs_every_algorithm_before_the_next(self):
        order = schedule(["blunt", "spx"], ["vfray", "bunyk", "zsweep"], 2)
        self.assertEqual(len(order), 12)
        self.assertEqual(order[:6], [("blunt", 0, "vfray"), ("blunt", 0, "bunyk"), ("blunt", 0, "zsweep"),
                                     ("blunt", 1, "vfray"), ("blunt", 1, "bunyk"), ("blunt", 1, "zsweep")])
        self.assertTrue(all(d == "spx" for d, _, _ in order[6:]))

    def test_ratios_are_taken_within_rounds(self):
        # The host runs 2x slower in round 2: bunyk is 1.5x vfray in every round.
        s = summarize({"vfray": [1.0, 2.0, 1.1], "bunyk": [1.5, 3.0, 1.65]}, "vfray")
        self.assertAlmostEqual(s["bunyk"][1], 1.5)
        self.assertAlmostEqual(s["vfray"][1], 1.0)
        self.assertAlmostEqual(s["bunyk"][0], 1.65)  # median seconds over the rounds
        # Ratio of the medians would say 1.65 / 1.1 = 1.5 here too, but not when the slow round
        # falls on one algorithm's median: the rounds' ratios do not depend on it.
        s = summarize({"vfray": [1.0, 1.0, 3.0], "bunyk": [2.0, 6.0, 6.0]}, "vfray")
        self.assertAlmostEqual(s["bunyk"][1], 2.0)

    def test_a_round_without_the_baseline_gives_no_ratio(self):
        s = summarize({"vfray": [None, 1.0], "bunyk": [1.0, None]}, "vfray")
        self.assertIsNone(s["bunyk"][1])
        self.assertEqual(s["bunyk"][0], 1.0)


class Readmes(unittest.TestCase):
    def test_each_readme_gets_its_own_rows_between_the_markers(self):
        with tempfile.TemporaryDirectory() as tmp:
            perf = Path(tmp) / "perf.md"
            perf.write_text("# x\n\nMade by `make perf` at git abc, portable build.\n\n| algorithm | dataset | s |\n"
                            "|---|---|---:|\n| VF-Ray | blunt | 1 |\n| Bunyk | blunt | 2 |\n| VF-Ray | spx | 3 |\n\n"
                            f"{KEEP_MARKER}\n| Bunyk | note | 9 |\n")
            for algo in ("vfray", "bunyk", "zsweep"):
                (Path(tmp) / algo).mkdir()
            (Path(tmp) / "vfray" / "README.md").write_text(f"head\n{README_BEGIN}\nold\n{README_END}\ntail\n")
            (Path(tmp) / "bunyk" / "README.md").write_text("no markers here\n")
            (Path(tmp) / "zsweep" / "README.md").write_text(f"{README_BEGIN}\n{README_END}\n")
            write_readmes(str(perf), tmp)
            vf = (Path(tmp) / "vfray" / "README.md").read_text()
            self.assertTrue(vf.startswith("head\n") and vf.endswith(f"{README_END}\ntail\n"))
            self.assertIn("| VF-Ray | blunt | 1 |\n| VF-Ray | spx | 3 |", vf)
            self.assertNotIn("Bunyk", vf)
            self.assertNotIn("old", vf)
            self.assertIn("at git abc", vf)
            self.assertEqual((Path(tmp) / "bunyk" / "README.md").read_text(), "no markers here\n")
            # No rows for ZSweep in the table: its block is left as it was.
            self.assertEqual((Path(tmp) / "zsweep" / "README.md").read_text(), f"{README_BEGIN}\n{README_END}\n")


if __name__ == "__main__":
    unittest.main()
