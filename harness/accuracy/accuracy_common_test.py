#!/usr/bin/python3
"""accuracy_common: results name paths inside the source tree relative to it (ctest
accuracy_common_test; the umvr binary from $UMVR, else build/bin/umvr)."""
import json
import os
import sys
import tempfile
import time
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


def gone(pid):
    """Whether process pid has ended (a zombie that nobody reaped has ended too)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except FileNotFoundError:
        return True


class ProcessGroup(unittest.TestCase):
    """A run that leaves a child behind (a peer under xvfb-run does) must not leave it running:
    neither when it times out nor when it ends."""

    def run_leaving_a_child(self, then, timeout):
        with tempfile.TemporaryDirectory() as tmp:
            fake, pid_file = Path(tmp) / "umvr", Path(tmp) / "child.pid"
            fake.write_text(f"#!/bin/sh\nsleep 300 &\necho $! > {pid_file}\n{then}\n")
            fake.chmod(0o755)
            r = render(str(fake), "vfray", [], 8, Path(tmp) / "x.exr", timeout=timeout)
            pid = int(pid_file.read_text())
        deadline = time.monotonic() + 10
        while not gone(pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(gone(pid), f"the run's child {pid} is still running")
        return r

    def test_timeout_kills_the_whole_group(self):
        r = self.run_leaving_a_child("sleep 300", timeout=1)
        self.assertEqual(r.status, "hang (> 1 s)")

    def test_a_finished_run_leaves_nothing_behind(self):
        r = self.run_leaving_a_child("exit 0", timeout=60)
        self.assertTrue(r.ok, r.status)


if __name__ == "__main__":
    unittest.main()
