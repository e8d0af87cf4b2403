#!/usr/bin/python3
"""accuracy_common: results name paths inside the source tree relative to it (ctest
accuracy_common_test; the umvr binary from $UMVR, else build/bin/umvr)."""
import json
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from accuracy_common import SOURCE_DIR, render, repo_relative, umvr_binary  # noqa: E402


class RepoRelative(unittest.TestCase):
    def test_nested_values(self):
        root = "/machine/checkout"
        got = repo_relative({"mesh": root + "/datasets/data/blunt.vtk", "args": ["--tf", root + "/datasets/tf/b.tf"],
                             "other": "/elsewhere/x.vtk", "n": 3}, root)
        self.assertEqual(got, {"mesh": "datasets/data/blunt.vtk", "args": ["--tf", "datasets/tf/b.tf"],
                               "other": "/elsewhere/x.vtk", "n": 3})

    def test_root_with_trailing_slash(self):
        self.assertEqual(repo_relative("/a/b/c.vtk", "/a/b/"), "c.vtk")


class RenderStats(unittest.TestCase):
    def test_stats_name_the_mesh_relative_to_the_source_tree(self):
        mesh = SOURCE_DIR / "tests" / "data" / "unstructured" / "hollow-sphere.off"
        with tempfile.TemporaryDirectory() as tmp:
            stats_path = Path(tmp) / "stats.json"
            r = render(umvr_binary(), "vfray", ["--mesh", str(mesh)], 8, Path(tmp) / "x.exr", stats_path=stats_path)
            self.assertTrue(r.ok, r.status + " " + r.stderr)
            written = json.loads(stats_path.read_text())
            self.assertEqual(written["mesh"], "tests/data/unstructured/hollow-sphere.off")
            self.assertEqual(r.stats["mesh"], written["mesh"])
            self.assertNotIn(str(SOURCE_DIR), stats_path.read_text())


if __name__ == "__main__":
    unittest.main()
