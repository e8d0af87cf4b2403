"""The paper's published numbers, as transcribed in results/paper/ (Ribeiro et al., SIBGRAPI
2007, Tables 2 and 3 and its cache sentence), for the tables, CLAIMS.md and the plots.

A missing or malformed file stops the script with its path and line: a paper column is never
filled with a guess.
"""
import csv
import sys
from pathlib import Path

PAPER_DIR = Path(__file__).resolve().parents[2] / "results" / "paper"
# The paper's machine, for the verdicts that compare magnitudes.
PAPER_MACHINE = "a 2007 Intel Pentium 4 at 3.6 GHz with 1 MB of L2 cache and 2 GB of RAM, one thread"
# Our dataset names that the paper calls otherwise (the Delta Wing is a stand-in here).
PAPER_NAME = {"delta-standin": "delta"}
TABLES = {"memory": ("table2_memory.csv", "vfray_mb"), "time": ("table3_time.csv", "vfray_s")}


def _fail(message):
    sys.stderr.write("paper: " + message + "\n")
    sys.exit(1)


def _read(path, vfray_field):
    out = {}
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        _fail(f"{path}: {e}")
    for line, row in enumerate(rows, start=2):
        try:
            cell = {"vfray": float(row[vfray_field])}
            for key, value in row.items():
                if key.endswith("_pct"):
                    cell[key[:-4]] = float(value)
            out.setdefault(row["dataset"], {})[row["image"]] = cell
        except (KeyError, TypeError, ValueError) as e:
            _fail(f"{path}:{line}: malformed row ({e})")
    if not out:
        _fail(f"{path}: no rows")
    return out


def load_paper(paper_dir=PAPER_DIR):
    """{"memory"|"time": {dataset: {"512x512": {"vfray": MB or s, other: % of VF-Ray}}},
    "cache": {algorithm: the paper's sentence}}."""
    paper_dir = Path(paper_dir)
    out = {measure: _read(paper_dir / name, field) for measure, (name, field) in TABLES.items()}
    cache = paper_dir / "cache.csv"
    out["cache"] = {}
    try:
        with open(cache, newline="") as f:
            for line, row in enumerate(csv.DictReader(f), start=2):
                if not row.get("algorithm") or not row.get("statement"):
                    _fail(f"{cache}:{line}: needs algorithm and statement")
                out["cache"][row["algorithm"]] = row["statement"]
    except OSError as e:
        _fail(f"{cache}: {e}")
    return out


def paper_ratio(paper, measure, dataset, size, algorithm):
    """The paper's other / VF-Ray ratio (not a percentage) for one cell, or None."""
    cell = paper.get(measure, {}).get(PAPER_NAME.get(dataset, dataset), {}).get(size)
    if not cell or algorithm not in cell:
        return None
    return cell[algorithm] / 100.0
