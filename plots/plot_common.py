"""Shared pieces of the figure scripts: argument parsing, loud failures, reading the result
files (results/raw/**.json written by `umvr matrix`/`umvr run`, results/*.csv|json written by
the accuracy scripts) and saving each figure as PNG and SVG under plots/out/.

The scripts read results files only, never program output, and stop with a non-zero exit and
a message naming the missing or malformed input instead of drawing an empty figure.
"""

import argparse
import json
import os
import re
import sys
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parents[1]
DISPLAY = {"reference": "Reference", "vfray": "VF-Ray", "bunyk": "Bunyk", "meray": "ME-Ray", "emeray": "EME-Ray",
           "zsweep": "ZSweep"}
ORDER = ["vfray", "bunyk", "meray", "emeray", "zsweep", "reference"]
COLOURS = {"vfray": "#d62728", "bunyk": "#1f77b4", "meray": "#2ca02c", "emeray": "#9467bd", "zsweep": "#ff7f0e",
           "reference": "#555555"}


def fail(message):
    print(f"{Path(sys.argv[0]).name}: error: {message}", file=sys.stderr)
    sys.exit(1)


def parse_args(description, extra=None):
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    if extra:
        extra(ap)
    ap.add_argument("--results", default=str(SOURCE_DIR / "results"), help="results folder (default: results/)")
    ap.add_argument("--out", default=str(SOURCE_DIR / "plots" / "out"), help="figure folder (default: plots/out/)")
    return ap.parse_args()


def pyplot():
    os.environ.setdefault("MPLBACKEND", "Agg")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"matplotlib missing ({e}); run `make deps` (python3-matplotlib)")
    # Readable when a figure is shown at its saved size: nothing below 8 pt.
    plt.rcParams.update({"figure.dpi": 110, "savefig.bbox": "tight", "svg.hashsalt": "umvr",
                         "svg.fonttype": "none", "font.size": 10, "axes.titlesize": 10, "axes.labelsize": 10,
                         "xtick.labelsize": 9, "ytick.labelsize": 9, "legend.fontsize": 8,
                         "figure.constrained_layout.use": True})
    return plt


def legend_outside(ax):
    """A legend to the right of the axes, so that it never covers data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)


def save(fig, out_dir, name):
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for ext in ("png", "svg"):
        p = out / f"{name}.{ext}"
        tmp = out / f".tmp-{os.getpid()}-{name}.{ext}"
        fig.savefig(tmp, format=ext, metadata={"Date": None} if ext == "svg" else None)
        tmp.replace(p)
        paths.append(p)
    print(f"wrote {paths[0]} and .svg", file=sys.stderr)


def algo_key(a):
    return (ORDER.index(a) if a in ORDER else len(ORDER), a)


def load_json(path, what):
    p = Path(path)
    if not p.is_file():
        fail(f"missing input {p} ({what})")
    try:
        return json.loads(p.read_text())
    except json.JSONDecodeError as e:
        fail(f"malformed input {p}: {e}")


def pixels_of(size):
    """'1024x1024' or [w, h] -> pixel count."""
    if isinstance(size, (list, tuple)) and len(size) == 2:
        return int(size[0]) * int(size[1])
    if isinstance(size, str) and "x" in size:
        w, h = size.split("x", 1)
        return int(w) * int(h)
    raise ValueError(f"size {size!r}")


def load_raw_runs(results):
    """Every successful measured run under RESULTS/raw (umvr run / umvr matrix result files),
    flattened to the fields the figures use. Baselines (load-only runs) are returned apart."""
    raw = Path(results) / "raw"
    # Skip the harness's scratch files of runs still in progress (".child-", ".inner.", ".tmp-").
    files = sorted(f for f in raw.rglob("*.json") if not any(t in f.name for t in (".child-", ".inner.", ".tmp-"))
                   and not f.name.startswith(".")) if raw.is_dir() else []
    if not files:
        fail(f"missing input: no result files under {raw} (run `make reproduce-tables` or `umvr matrix CONFIG`)")
    runs, baselines, bad = [], {}, []
    for f in files:
        try:
            j = json.loads(f.read_text())
        except (OSError, json.JSONDecodeError) as e:
            bad.append(f"{f}: {e}")
            continue
        if not isinstance(j, dict) or j.get("status") != "ok":
            continue
        par = j.get("parameters", {})
        cell = j.get("cell", {})
        dataset = par.get("dataset") or cell.get("dataset") or par.get("mesh", "?")
        if par.get("loadOnly") or cell.get("loadOnly"):
            rss = (j.get("rss") or {}).get("peakBytes")
            if rss:
                baselines[(cell.get("config"), dataset)] = rss
            continue
        try:
            rs = j["renderSeconds"]
            run = {
                "file": str(f),
                "config": cell.get("config"),
                "algorithm": j.get("algorithm") or par["algorithm"],
                "dataset": dataset,
                "pixels": pixels_of(par.get("size") or [j["view"]["imageWidth"], j["view"]["imageHeight"]]),
                "options": ",".join(f"{k}={v}" for k, v in sorted((par.get("options") or {}).items())),
                "integrator": j.get("integrator") or par.get("integrator"),
                "threads": j.get("threads") or par.get("threads"),
                "renderSeconds": rs["median"] if isinstance(rs, dict) else float(rs),
                "heapPeakBytes": (j.get("heap") or {}).get("peakBytes"),
                "imageBytes": j.get("imageBytes"),
                "rssPeakBytes": (j.get("rss") or {}).get("peakBytes"),
                "counters": j.get("counters") if (j.get("counters") or {}).get("available") else None,
                "simulatedCache": j.get("simulatedCache"),
                # Under valgrind: times and RSS are the simulator's, not the algorithm's.
                "simulated": bool(j.get("simulatedCache")) or par.get("counters") == "cachegrind",
            }
        except (KeyError, TypeError, ValueError) as e:
            bad.append(f"{f}: missing field {e}")
            continue
        runs.append(run)
    if bad:
        fail("malformed result files:\n  " + "\n  ".join(bad[:10]) + (f"\n  ... {len(bad) - 10} more" if len(bad) > 10 else ""))
    for r in runs:
        b = baselines.get((r["config"], r["dataset"]))
        r["rssAboveBaselineBytes"] = r["rssPeakBytes"] - b if (b and r["rssPeakBytes"]) else None
    if not runs:
        fail(f"missing input: no successful measured run under {raw}")
    return runs


def has_raw_runs(results):
    raw = Path(results) / "raw"
    return raw.is_dir() and any(f.suffix == ".json" for f in raw.rglob("*.json"))


# The sections of the committed tables the figures read when results/raw is not there.
TABLE_SECTIONS = {"heap": ("table2.md", "Peak heap"), "rss": ("table2.md", "Peak RSS above the load-only baseline"),
                  "time": ("table3.md", "Render, wall clock (median)")}


def load_committed_tables(results):
    """The measured ratios as the committed results/table2.md and table3.md print them
    (harness/tables/make_tables.py wrote them from results/raw, which git does not keep):
    {"heap"|"rss"|"time": {(dataset, side): {"vfray": MB or seconds, other: percent of VF-Ray}}}.
    A cell that is not a number ("not run", "failed", "—") is left out; "(paper: ...)" is ignored."""
    by_display = {v: k for k, v in DISPLAY.items()}
    out = {}
    for key, (name, section) in TABLE_SECTIONS.items():
        path = Path(results) / name
        if not path.is_file():
            fail(f"missing input {path} (no results/raw either; run `make reproduce-tables`)")
        lines = path.read_text().splitlines()
        try:
            start = lines.index(f"## {section}")
        except ValueError:
            fail(f"{path}: no section '## {section}'")
        cols, rows = None, {}
        for n, line in enumerate(lines[start + 1:], start=start + 2):
            if line.startswith("## "):
                break
            if not line.startswith("|") or line.startswith("|---"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cols is None:
                cols = [by_display.get(re.sub(r" \(.*\)$", "", c)) for c in cells]
                if cells[:2] != ["Dataset", "Image"] or "vfray" not in cols:
                    fail(f"{path}:{n}: expected a header '| Dataset | Image | VF-Ray (...) | ...'")
                continue
            m = re.fullmatch(r"(\d+)x(\d+)", cells[1])
            if not m or len(cells) != len(cols):
                fail(f"{path}:{n}: malformed row")
            row = {}
            for algo, cell in zip(cols[2:], cells[2:]):
                v = re.match(r"([0-9]+(?:\.[0-9]*)?)(%?)(?: \(paper: [^)]*\))?$", cell)
                if algo and v:
                    row[algo] = float(v.group(1))
            if row.get("vfray"):
                rows[(cells[0], int(m.group(1)))] = row
        # RSS needs the load-only baselines, which a run may not have; heap and time it always has.
        if not rows and key != "rss":
            fail(f"{path}: section '## {section}' has no measured row")
        out[key] = rows
    return out
