#!/usr/bin/python3
"""make peer-table: the VTK peers (vtk-bunyk, vtk-zsweep) beside our renderers (issue 14).

For each dataset and size: the reference image once (`umvr render --algorithm reference`),
then every renderer through `umvr run` (one process each, one thread, --repeat frames, the
same mesh, view and transfer function; ours with --integrator exact, the peers with VTK's
linear integrator), its peak RSS from wait4, and `umvr diff` against the reference. A peer
that fails is a row with its reason, and VTK's warnings are counted from its stderr.

Output: results/peers.md (the table), results/peers.json (every number of it), raw
`umvr run` results under results/peers/raw/, PNGs under results/images/peers/<dataset>-<size>/
for the peer gallery (plots/plot_peer_gallery.py). Float images stay in build/peer-table/.
"""
import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "accuracy"))
from accuracy_common import (SOURCE_DIR, AccuracyError, Notes, context_line, diff, discover_datasets,  # noqa: E402
                             fail, fmt, measure, render, repo_relative, to_png, umvr_binary,
                             write_atomic)
from make_tables import CONTENDED_ABOVE, frame_excess  # noqa: E402  (one rule for every table)

PEERS = ["vtk-bunyk", "vtk-zsweep"]
PEER_CONTENDED_ABOVE = 0.10
DATASETS = ["blunt", "spx", "post"]  # the default cells, in table order
DISPLAY = {"vfray": "VF-Ray", "bunyk": "Bunyk", "zsweep": "ZSweep", "vtk-bunyk": "VTK Bunyk",
           "vtk-zsweep": "VTK ZSweep", "meray": "ME-Ray", "emeray": "EME-Ray"}


def warnings_in(stderr):
    return sum(1 for line in stderr.splitlines() if "Warning" in line or "ERROR" in line or "(WARN)" in line)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--umvr", help="umvr binary (default: $UMVR, else build/bin/umvr)")
    ap.add_argument("--datasets", nargs="+", default=DATASETS)
    ap.add_argument("--sizes", nargs="+", type=int, default=[512, 1024, 2048])
    ap.add_argument("--algorithms", nargs="*", default=["vfray", "bunyk", "zsweep"],
                    help="our renderers measured in the same run, for comparison")
    ap.add_argument("--peers", nargs="*", default=PEERS, choices=PEERS, help="the VTK peers measured")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=1800, help="seconds allowed for one run")
    ap.add_argument("--reference-threads", type=int, default=2, help="the reference image does not depend on it")
    ap.add_argument("--note", default="", help="a line for the table's header (e.g. the machine's load)")
    ap.add_argument("--work", default=str(SOURCE_DIR / "build" / "peer-table"))
    ap.add_argument("--results", default=str(SOURCE_DIR / "results"))
    ap.add_argument("--force", action="store_true", help="measure again the rows already in results/peers.json")
    ap.add_argument("--table-only", action="store_true",
                    help="rewrite results/peers.md from results/peers.json, measuring nothing")
    args = ap.parse_args()
    if args.table_only:
        path = Path(args.results) / "peers.json"
        try:
            report = json.loads(path.read_text())
            args.repeat = report["repeat"]
            report["rows"] = in_table_order(report["rows"])
            write_atomic(Path(args.results) / "peers.md", markdown(report, args))
        except (OSError, json.JSONDecodeError, KeyError) as e:
            fail(f"{path}: {e}")
        return
    try:
        check_repeat(Path(args.results) / "peers.json", args)
        umvr = umvr_binary(args.umvr)
        notes = Notes()
        datasets = discover_datasets(umvr, notes, args.datasets)
        datasets = [d for d in datasets if d.name in args.datasets]
        if not datasets:
            raise AccuracyError("none of the datasets is built (run `make datasets`)")
        results, work = Path(args.results), Path(args.work)
        context = context_line(umvr)
        revisions = current_revisions(umvr, args.algorithms, work)
        done = {} if args.force else earlier_rows(results / "peers.json", args.repeat, revisions)
        report = {"context": context, "note": args.note, "repeat": args.repeat, "rows": []}
        # The table is rewritten after every cell, so that an interrupted run keeps what it
        # measured, and a rerun takes the rows it finds there instead of measuring them again.
        # Until a cell is reached, the rows an earlier run left for it stay in the file.
        pending = earlier_rows(results / "peers.json", args.repeat, None)
        for ds in datasets:
            for size in sorted(args.sizes):
                # A renderer that timed out at a smaller size, in this run or (unless --force) in
                # one before it, is not tried again.
                seen = report["rows"] + ([] if args.force else list(pending.values()))
                measured = measure_cell(umvr, ds, size, args, work, results, notes, done, seen, context)
                report["rows"] += measured
                for row in measured:
                    pending.pop((row["dataset"], row["size"], row["algorithm"]), None)
                report["notes"] = notes.lines
                written = {**report, "rows": in_table_order(report["rows"] + list(pending.values()))}
                write_atomic(results / "peers.json", json.dumps(written, indent=2) + "\n")
                write_atomic(results / "peers.md", markdown(written, args))
        print(f"peer-table: wrote {results / 'peers.md'} and {results / 'peers.json'}", file=sys.stderr)
    except AccuracyError as e:
        fail(str(e))


def check_repeat(path, args):
    """The table has one repeat count: refuse, before measuring anything, a run with another
    one that would drop rows it does not measure again (they would vanish from the table)."""
    try:
        old = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return
    if old.get("repeat", args.repeat) == args.repeat:
        return
    kept = [r for r in old.get("rows", []) if r["dataset"] not in args.datasets or r["size"] not in args.sizes]
    if kept:
        raise AccuracyError(f"{path}: its {len(old['rows'])} rows were measured with --repeat {old['repeat']}, and "
                            f"{len(kept)} of them are outside this run's --datasets/--sizes; --repeat "
                            f"{args.repeat} would drop them. Pass --repeat {old['repeat']}, or measure every row "
                            "again (all datasets and sizes) with the new count.")


def in_table_order(rows):
    """Rows by dataset (the default datasets in their order, then others as they first appear),
    size, then ours before the peers: the same table whichever run measured a row last."""
    datasets = list(dict.fromkeys(DATASETS + [r["dataset"] for r in rows]))
    return sorted(rows, key=lambda r: (datasets.index(r["dataset"]), r["size"], bool(r.get("peer"))))


def current_revisions(umvr, algorithms, work):
    """Each of our algorithms' revision (algorithms/common/registry.h), as this umvr records it:
    a row that an earlier revision measured is measured again."""
    revisions = {}
    work.mkdir(parents=True, exist_ok=True)
    for algo in algorithms:
        out = work / f"revision-{algo}.json"
        r = subprocess.run([str(umvr), "run", "--algorithm", algo, "--mesh", "builtin:cube-2-tet5", "--size", "8x8",
                            "--repeat", "1", "--counters", "none", "--out", str(out)], capture_output=True, text=True)
        if r.returncode != 0:
            raise AccuracyError(f"umvr run --algorithm {algo} failed: {r.stderr.strip()[-300:]}")
        revisions[algo] = json.loads(out.read_text()).get("algorithmRevision", 1)
    return revisions


def earlier_rows(path, repeat, revisions):
    """The rows of an earlier run with the same repeat count, by (dataset, size, algorithm):
    those that ended (ok and not slowed by another process on their CPU, or not run for a reason
    that a rerun would meet again), and of ours only those of the algorithm's current revision.
    revisions None: every row of the earlier run."""
    try:
        old = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return {}
    if old.get("repeat") != repeat:
        return {}
    if revisions is None:  # every row, as it is
        return {(r["dataset"], r["size"], r["algorithm"]): r for r in old.get("rows", [])}
    return {(r["dataset"], r["size"], r["algorithm"]): r for r in old.get("rows", [])
            if r.get("peer") or r.get("algorithmRevision", 1) == revisions.get(r["algorithm"], 1)
            if (r.get("status") == "ok" and not shared_cpu(r)) or
            str(r.get("status", "")).startswith(("hang", "skipped"))}


def shared_cpu(row):
    """A frame that took over 2% (plus 5 ms) longer on the wall clock than on the CPU: another
    process shared its CPU (make_tables.py's rule). A peer's frame also waits for Xvfb, another
    process, for its texture draw: for the peers the rule is 10% (on the quiet CPU of the 2-core
    VM, VTK's Bunyk took 1.01× and its ZSweep 1.05× their CPU time at Blunt 512²)."""
    if "renderSeconds" not in row or not row.get("renderCpuSeconds"):
        return False
    limit = PEER_CONTENDED_ABOVE if row.get("peer") else CONTENDED_ABOVE
    return frame_excess(row["renderSeconds"], row["renderCpuSeconds"]) > limit


def too_slow_before(rows, dataset, size, algo):
    """Why this renderer is not tried at this size: the status a skipped row gets when a
    smaller image of the same dataset did not finish in the time that run allowed, or None."""
    mine = [r for r in rows if (r["dataset"], r["algorithm"]) == (dataset, algo) and r["size"] < size]
    for r in sorted(mine, key=lambda r: r["size"]):
        hang = re.fullmatch(r"hang \(> (.+) s\)", str(r["status"]))
        if hang:
            return f"skipped: did not end in {hang.group(1)} s at {r['size']}²"
        if str(r["status"]).startswith("skipped: did not end"):
            return r["status"]  # the same reason, from the size it was first seen at
    return None


def measure_cell(umvr, ds, size, args, work, results, notes, done, earlier, context):
    cell = f"{ds.name}-{size}"
    algos = args.algorithms + args.peers
    rows, todo = [], []
    for algo in algos:
        slow = too_slow_before(earlier, ds.name, size, algo)
        if (ds.name, size, algo) in done:
            rows.append(done[(ds.name, size, algo)])
        elif slow is not None:
            rows.append({"dataset": ds.name, "size": size, "algorithm": algo, "peer": algo in PEERS,
                         "status": slow, "vtkWarnings": None, "measuredWith": context})
        else:
            rows.append(None)
            todo.append(algo)
    if not todo:
        print(f"peer-table: {cell}: done in an earlier run", file=sys.stderr)
        return rows
    cell_work, images = work / cell, results / "images" / "peers" / cell
    images.mkdir(parents=True, exist_ok=True)
    ref_img = cell_work / "reference.exr"
    ref = render(umvr, "reference", ds.args, size, ref_img, cell_work / "reference.json",
                 threads=args.reference_threads, timeout=args.timeout)
    if not ref.ok:
        notes.add(f"{cell}: reference failed ({ref.status}); errors not computed")
    elif to_png(ref_img, images / "reference.png") is False:
        notes.add("oiiotool missing (openimageio-tools): no PNGs for the gallery")
    for algo in todo:
        img = cell_work / f"{algo}.exr"
        raw = results / "peers" / "raw" / cell / f"{algo}.json"
        raw.parent.mkdir(parents=True, exist_ok=True)
        r, med, _ = measure(umvr, algo, ds.name, ds.args, size, img, raw, "exact", (), args.repeat, args.timeout)
        row = {"dataset": ds.name, "size": size, "algorithm": algo, "peer": algo in PEERS, "status": r.status,
               "vtkWarnings": warnings_in(r.stderr) if algo in PEERS else None, "measuredWith": context}
        if r.ok:
            j = r.stats
            if not row["peer"]:
                row["algorithmRevision"] = j.get("algorithmRevision", 1)
            row.update({"renderSeconds": med, "renderCpuSeconds": j["renderCpuSeconds"]["median"],
                        "prepareSeconds": j["prepareSeconds"], "peakRssBytes": j["rss"]["peakBytes"],
                        "selfPeakRssBytes": j.get("selfPeakRssBytes"), "integrator": j["integrator"]})
            write_atomic(raw, json.dumps(repo_relative(j), indent=2) + "\n")
            to_png(img, images / f"{algo}.png")
            if ref.ok:
                d = diff(umvr, img, ref_img, heatmap=images / f"{algo}-vs-reference.png")
                row.update({"maxAbs": d["maxAbs"], "rms": d["rms"], "over1e-3": d["overBy"][1e-3],
                            "pixels": d["pixels"]})
        else:
            row["stderrTail"] = r.stderr.splitlines()[-5:]
            notes.add(f"{cell} {algo}: {r.status}")
        print(f"peer-table: {cell} {algo}: {r.status}" + (f", render {med:.3f} s" if r.ok else ""), file=sys.stderr)
        rows[algos.index(algo)] = row
    return rows


def mib(b):
    return "—" if b is None else f"{b / 2**20:.0f}"


def markdown(report, args):
    out = ["# The VTK peers beside our renderers", "",
           "Generated by `make peer-table` (harness/tables/peer_table.py); every number is in",
           "results/peers.json, raw `umvr run` results under results/peers/raw/. Do not edit by hand.", "",
           "- Build and machine: " + "; ".join(sorted({r.get("measuredWith", report["context"])
                                                      for r in report["rows"]})),
           f"- One thread, {report['repeat']} frames per run (median), the default view and transfer function of "
           "each dataset; ours with `--integrator exact`, the peers with VTK's "
           "vtkUnstructuredGridLinearRayIntegrator (peers/vtk/README.md lists how they differ).",
           "- Render: wall seconds of one frame (median); CPU: the process's CPU seconds for it. The peers' "
           "frame is one vtkRenderWindow::Render (their traversal, compositing and texture draw); their "
           "first frame, which includes VTK's set-up, is the Prepare column.",
           "- Peak RSS: wait4 of the `umvr run` process tree (for the peers it includes xvfb-run's Xvfb when "
           "that is larger; 'own' is the peer process alone, getrusage at exit).",
           "- Error: largest channel difference and RMS against the brute-force reference image.", ""]
    if report.get("note"):
        out += [f"**{report['note']}**", ""]
    out += ["| Dataset | Size | Renderer | Status | Render s | CPU s | Prepare s | Peak RSS MiB (own) | "
            "Max error | RMS error | Pixels > 1e-3 | VTK warnings |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in report["rows"]:
        ok = r["status"] == "ok"
        rss = f"{mib(r.get('peakRssBytes'))} ({mib(r.get('selfPeakRssBytes'))})" if ok else "—"
        out.append("| " + " | ".join([
            r["dataset"], f"{r['size']}²", DISPLAY.get(r["algorithm"], r["algorithm"]), r["status"],
            (fmt(r.get("renderSeconds")) + ("‡" if shared_cpu(r) else "")) if ok else "—",
            fmt(r.get("renderCpuSeconds")) if ok else "—",
            fmt(r.get("prepareSeconds")) if ok else "—", rss,
            fmt(r.get("maxAbs")) if "maxAbs" in r else "—", fmt(r.get("rms")) if "rms" in r else "—",
            str(r.get("over1e-3", "—")), "—" if r["vtkWarnings"] is None else str(r["vtkWarnings"])]) + " |")
    if any(r["status"] == "ok" and shared_cpu(r) for r in report["rows"]):
        out += ["", f"‡: another process shared the run's CPU (its frame took over {CONTENDED_ABOVE:.0%} longer on the "
                f"wall clock than on the CPU, {PEER_CONTENDED_ABOVE:.0%} for the peers, whose frames also wait for "
                "Xvfb): its wall time is inflated and `make peer-table` measures it again."]
    if report.get("notes"):
        out += ["", "Notes:"] + [f"- {n}" for n in report["notes"]]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    main()
