#!/usr/bin/python3
"""plot_common.load_committed_tables: the figures' source when results/raw is not there
(ctest plot_common_test)."""
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import plot_common  # noqa: E402

HEADER = "| Dataset | Image | VF-Ray ({unit}) | Bunyk (% of VF-Ray) | ZSweep (% of VF-Ray) |\n|---|---|---|---|---|\n"


def write_tables(folder, heap_rows, rss_rows="| blunt | 512x512 | 2.0 | 150% | 300% |\n",
                 time_rows="| blunt | 512x512 | 0.5 | 120% | 250% |\n| blunt | 1024x1024 | 2.0 | 110% | 400% |\n"):
    (folder / "table2.md").write_text("# Table 2\n\n## Peak heap\n\n" + HEADER.format(unit="MB") + heap_rows +
                                      "\n## Peak RSS above the load-only baseline\n\n" + HEADER.format(unit="MB") +
                                      rss_rows)
    (folder / "table3.md").write_text("# Table 3\n\n## Render, wall clock (median)\n\n" + HEADER.format(unit="s") +
                                      time_rows + "\n## Render, process CPU time (median)\n\n" +
                                      HEADER.format(unit="s") + "| blunt | 512x512 | 9 | 9% | 9% |\n")


class CommittedTables(unittest.TestCase):
    def test_reads_the_sections_and_skips_what_is_no_number(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_tables(Path(tmp), "| blunt | 512x512 | 11.02 (paper: 14) | 288% (paper: 528%) | failed |\n"
                                    "| blunt | 4096x4096 | not run (paper: 75) | not run | not run |\n")
            t = plot_common.load_committed_tables(tmp)
        self.assertEqual(t["heap"], {("blunt", 512): {"vfray": 11.02, "bunyk": 288.0}})
        self.assertEqual(t["rss"][("blunt", 512)], {"vfray": 2.0, "bunyk": 150.0, "zsweep": 300.0})
        # The wall-clock section, not the CPU-time one after it.
        self.assertEqual(t["time"][("blunt", 1024)], {"vfray": 2.0, "bunyk": 110.0, "zsweep": 400.0})

    def test_a_malformed_row_names_the_file_and_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_tables(Path(tmp), "| blunt | big | 1 | 2% | 3% |\n")
            p = subprocess.run([sys.executable, "-c", f"import sys; sys.path.insert(0, {str(HERE)!r}); import plot_common; "
                                f"plot_common.load_committed_tables({tmp!r})"], capture_output=True, text=True)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("table2.md:7: malformed row", p.stderr)

    def test_the_figures_draw_from_the_tables(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_tables(Path(tmp), "| blunt | 512x512 | 10 | 200% | 300% |\n| blunt | 1024x1024 | 20 | 150% | 500% |\n",
                         rss_rows="")
            for script, figure in (("plot_paper_ratios.py", "paper-ratios.png"), ("plot_resolution.py", "resolution-blunt.png")):
                p = subprocess.run([sys.executable, str(HERE / script), "--results", tmp, "--out", str(Path(tmp) / "out")],
                                   capture_output=True, text=True)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertIn("committed tables", p.stderr)
                self.assertTrue((Path(tmp) / "out" / figure).is_file(), figure)


if __name__ == "__main__":
    unittest.main()
