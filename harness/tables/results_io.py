"""Read the raw results of one matrix (results/raw/<config>/) for the table scripts.

Every number in a table comes from a file read here; a malformed or incomplete file stops
the script with its path (nothing is guessed or filled in).
"""
import json
import os
import sys

ALGORITHMS = ["vfray", "bunyk", "meray", "emeray", "zsweep"]
DISPLAY = {"vfray": "VF-Ray", "bunyk": "Bunyk", "meray": "ME-Ray", "emeray": "EME-Ray",
           "zsweep": "ZSweep", "reference": "Reference"}
DATASET_ORDER = ["blunt", "spx", "post", "delta-standin"]


def fail(message):
    sys.stderr.write("tables: " + message + "\n")
    sys.exit(1)


def need(obj, path, where):
    """obj[a][b]... for path 'a.b'; fail naming the file when absent."""
    cur = obj
    for key in path.split("."):
        if not isinstance(cur, dict) or key not in cur:
            fail(f"{where}: missing field '{path}'")
        cur = cur[key]
    return cur


def load(raw_dir):
    if not os.path.isdir(raw_dir):
        fail(f"{raw_dir}: no such results folder (run the matrix first: make reproduce-tables)")
    runs, baselines = [], {}
    for root, _, files in os.walk(raw_dir):
        for name in sorted(files):
            # ".child-" files are a running (or killed) matrix's scratch output, not results.
            if not name.endswith(".json") or name.startswith(".") or ".child-" in name:
                continue
            path = os.path.join(root, name)
            try:
                with open(path) as f:
                    j = json.load(f)
            except (OSError, json.JSONDecodeError) as e:
                fail(f"{path}: unreadable result: {e}")
            status = need(j, "status", path)
            # A cell the matrix was stopped in: not a result, and the next matrix run measures it.
            if status == "interrupted":
                continue
            if os.path.basename(root) == "_baseline":
                baselines[name[:-5]] = j
                continue
            cell = need(j, "cell", path)
            run = {"path": path, "status": status, "json": j,
                   "algorithm": need(cell, "algorithm", path), "dataset": need(cell, "dataset", path),
                   "size": need(cell, "size", path), "options": cell.get("options", []),
                   "cachegrind": need(cell, "counters", path) == "cachegrind"}
            if status == "ok":
                for field in ["prepareSeconds", "renderSeconds.median", "renderSeconds.min", "heap.peakBytes",
                              "imageBytes", "frame.faceCreationHistogram", "counters_available", "context.gitSha",
                              "rss.peakBytes"]:
                    need(j, field, path)
            elif status not in ("failed", "skipped"):
                fail(f"{path}: unknown status '{status}'")
            runs.append(run)
    if not runs:
        fail(f"{raw_dir}: no results")
    return runs, baselines


def pixels(size):
    w, h = size.split("x")
    return int(w) * int(h)


def datasets_of(runs):
    names = sorted({r["dataset"] for r in runs},
                   key=lambda d: (DATASET_ORDER.index(d) if d in DATASET_ORDER else 99, d))
    return names


def sizes_of(runs):
    return sorted({r["size"] for r in runs if not r["cachegrind"]}, key=pixels)


def label(run):
    """A run's column: its algorithm, followed by the options it ran with when it is a variant
    (a matrix's "options" sets, e.g. "zsweep bandPixels=16384")."""
    return " ".join([run["algorithm"]] + list(run["options"]))


def display(column):
    """The printed name of a column of label(): "ZSweep (bandPixels=16384)"."""
    algorithm, *options = column.split(" ")
    name = DISPLAY.get(algorithm, algorithm)
    return f"{name} ({', '.join(options)})" if options else name


def columns(idx, of=None):
    """The algorithm columns of an index(..., variants=True), in ALGORITHMS order, each
    algorithm's variants right after it; with `of`, that algorithm's only."""
    present = {k[0] for k in idx}
    out = []
    for a in ALGORITHMS if of is None else [of]:
        out += [a] if a in present else []
        out += sorted(c for c in present if c.split(" ")[0] == a and c != a)
    return out


def index(runs, variants=False):
    """(algorithm, dataset, size) -> run, for the plain (not cachegrind) runs without options;
    with variants, the runs with options too, under their label()."""
    out = {}
    for r in runs:
        if r["cachegrind"] or (r["options"] and not variants):
            continue
        out[(label(r), r["dataset"], r["size"])] = r
    return out


def mb(nbytes):
    return nbytes / 1e6


def git_shas(runs):
    """The builds the successful runs came from, in first-seen order (a matrix resumed after a
    commit has more than one)."""
    shas = []
    for r in runs:
        if r["status"] == "ok" and r["json"]["context"].get("gitSha") not in shas:
            shas.append(r["json"]["context"].get("gitSha"))
    return shas


def context_line(runs):
    for r in runs:
        if r["status"] == "ok":
            c = r["json"]["context"]
            return (f"git {', '.join(git_shas(runs))}, {c.get('build', 'portable')} build, {c.get('compiler')}, "
                    f"flags `{c.get('flags')}`, "
                    f"CPU {c.get('cpu')} ({c.get('hardwareThreads')} hardware threads), host {c.get('host')}")
    return "no successful run"
