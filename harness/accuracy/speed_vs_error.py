#!/usr/bin/python3
"""make speed-vs-error: every registered algorithm x precision (float, double: only where the
algorithm takes `--option precision=...`) x integrator (exact, psi1024, psi512, average,
midpoint) on Blunt and SPX at 1024^2 (SMALL=1: 256^2), one thread. Error = RMS and max
absolute difference against the reference with `exact` at the same size; time = median
render seconds of --repeat frames from the harness's `umvr run` (one process, prepare once),
or, on a build without it, from `umvr render --stats` (one process per frame). Writes
results/speed-vs-error.csv; plots/plot_speed_vs_error.py draws it.

renderCpuSeconds (median process CPU time of the frames, `umvr run` only) is kept beside the
wall clock because this machine is shared: the plot uses it when present. --reuse keeps every
configuration whose image and `umvr run` result are already there from a run at the same
size and repeat count (the reference image too), so an interrupted run resumes.
"""

import argparse
import csv
import io
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from accuracy_common import (SOURCE_DIR, AccuracyError, Notes, context_line, diff, discover_datasets, fail,  # noqa: E402
                             has_run_command, measure, registered_algorithms, render, supports_option, umvr_binary,
                             write_atomic)

INTEGRATORS = ["exact", "psi1024", "psi512", "average", "midpoint"]
COLUMNS = ["dataset", "datasetNote", "size", "algorithm", "precision", "integrator", "renderSeconds",
           "renderSecondsMin", "renderCpuSeconds", "repeats", "timeSource", "rmsError", "maxError", "pixelsOver1e-3", "status"]


def precisions(umvr, algo, notes):
    accepted = []
    for p in ("float", "double"):
        ok, why = supports_option(umvr, algo, f"precision={p}")
        if ok:
            accepted.append(p)
    if not accepted:
        notes.add(f"{algo}: no precision option (rejected `--option precision=float`); measured at its default")
        return ["default"]
    return accepted


def reusable(result, image, args, integrator, options):
    """(median, min) wall and median CPU seconds of a finished `umvr run` of this configuration
    at this size and repeat count, or None when it must be measured again."""
    try:
        j = json.loads(Path(result).read_text())
        rs = j["renderSeconds"]
        if not Path(image).is_file() or len(rs["all"]) != args.repeat or j["status"] != "ok":
            return None
        if (j["view"]["imageWidth"], j["view"]["imageHeight"]) != (args.size, args.size):
            return None
        p = j["parameters"]
        if p["integrator"] != integrator or p["options"] != dict(o.split("=", 1) for o in options):
            return None
        return [float(rs["median"]), float(rs["min"])], j.get("renderCpuSeconds", {}).get("median")
    except (OSError, ValueError, KeyError, TypeError):
        return None


def pick_datasets(all_ds, wanted, notes):
    chosen = []
    for w in wanted:
        exact = [d for d in all_ds if d.name == w]
        loose = [d for d in all_ds if w in d.name and "hex" not in d.name]
        if exact or loose:
            chosen.append((exact or loose)[0])
        else:
            notes.add(f"dataset {w}: not available (run `make datasets`); skipped")
    if not chosen:
        default = [d for d in all_ds if d.name == "default"]
        notes.add("neither requested dataset is available: the built-in default scene is measured instead")
        chosen = default
    return chosen


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--umvr")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--repeat", type=int, default=3, help="renders per configuration (median kept)")
    ap.add_argument("--datasets", nargs="*", default=["blunt", "spx"])
    ap.add_argument("--algorithms", nargs="*")
    ap.add_argument("--integrators", nargs="*", default=INTEGRATORS)
    ap.add_argument("--reference-threads", type=int, default=2, help="threads for the reference (image only)")
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--reuse", action="store_true", help="keep configurations already measured (same size, repeats)")
    ap.add_argument("--results", default=str(SOURCE_DIR / "results"))
    ap.add_argument("--csv", help="output CSV (default: RESULTS/speed-vs-error.csv)")
    args = ap.parse_args()
    try:
        umvr = umvr_binary(args.umvr)
        notes = Notes()
        # The reference is the truth; it is also compared with itself when named explicitly (a check
        # of the pipeline on a build without other algorithms).
        algos = [a for a in registered_algorithms(umvr) if a != "reference" or (args.algorithms and a in args.algorithms)]
        if args.algorithms:
            algos = [a for a in algos if a in args.algorithms]
        if not algos:
            raise AccuracyError("no algorithm registered besides the reference (missing: algorithms/<name>/)")
        datasets = pick_datasets(discover_datasets(umvr, notes), args.datasets, notes)
        use_run = has_run_command(umvr)
        if not use_run:
            notes.add("`umvr run` not in this build: times from `umvr render --stats` (one process per frame)")
        results = Path(args.results)
        work = results / "speed-vs-error"
        rows = []
        for ds in datasets:
            dsdir = work / f"{ds.name}-{args.size}"
            truth = dsdir / "reference-exact.exr"
            truth_stats = dsdir / "reference-exact.json"
            if args.reuse and truth.is_file() and truth_stats.is_file():
                print(f"speed-vs-error: {ds.name}: reference at {args.size}^2 reused", file=sys.stderr)
            else:
                print(f"speed-vs-error: {ds.name}: reference at {args.size}^2", file=sys.stderr)
                ref = render(umvr, "reference", ds.args, args.size, truth, truth_stats,
                             threads=args.reference_threads, timeout=args.timeout * 4)
                if not ref.ok:
                    notes.add(f"{ds.name}: reference failed ({ref.status}); dataset skipped")
                    continue
            ref_seconds = json.loads(truth_stats.read_text())["renderSeconds"]
            notes.add(f"{ds.name}: reference (exact) at {args.size}^2 rendered in {ref_seconds:.1f} s wall with "
                      f"{args.reference_threads} threads")
            for algo in algos:
                for prec in precisions(umvr, algo, notes):
                    options = [] if prec == "default" else [f"precision={prec}"]
                    for integ in args.integrators:
                        tag = f"{algo}-{prec}-{integ}"
                        out = dsdir / f"{tag}.exr"
                        times, cpu, status = [], None, "ok"
                        done = reusable(dsdir / f"{tag}.json", out, args, integ, options) if args.reuse and use_run else None
                        if done:
                            times, cpu = done
                            source = f"umvr run renderSeconds (median of {args.repeat} frames)"
                        elif use_run:
                            r, median, fastest = measure(umvr, algo, ds.name, ds.args, args.size, out,
                                                         dsdir / f"{tag}.json", integ, options, args.repeat,
                                                         args.timeout)
                            status = r.status
                            times = [median, fastest] if r.ok else []
                            cpu = r.stats.get("renderCpuSeconds", {}).get("median") if r.ok else None
                            source = f"umvr run renderSeconds (median of {args.repeat} frames)"
                        else:
                            for rep in range(args.repeat):
                                r = render(umvr, algo, ds.args, args.size, out, dsdir / f"{tag}.json",
                                           integrator=integ, options=options, threads=1, timeout=args.timeout)
                                if not r.ok:
                                    status = r.status
                                    break
                                times.append(r.stats["renderSeconds"])
                            source = f"umvr render --stats renderSeconds (median of {args.repeat} processes)"
                        row = {"dataset": ds.name, "datasetNote": ds.note, "size": args.size, "algorithm": algo,
                               "precision": prec, "integrator": integ, "repeats": args.repeat,
                               "renderCpuSeconds": "" if cpu is None else cpu,
                               "timeSource": source, "status": status}
                        if status == "ok":
                            d = diff(umvr, out, truth, thresholds=(1e-3,))
                            row.update(renderSeconds=times[0] if use_run or done else statistics.median(times),
                                       renderSecondsMin=min(times),
                                       rmsError=d["rms"], maxError=d["maxAbs"], **{"pixelsOver1e-3": d["overBy"][1e-3]})
                            print(f"  {tag}{' (reused)' if done else ''}: {row['renderSeconds']:.3f} s, rms {d['rms']:.3g}, max {d['maxAbs']:.3g}",
                                  file=sys.stderr)
                        else:
                            notes.add(f"{tag} on {ds.name}: {status}")
                        rows.append(row)
        if not rows:
            raise AccuracyError("nothing was measured (see the notes above)")
        buf = io.StringIO()
        buf.write(f"# speed vs error; {context_line(umvr)}; one render thread; error against reference+exact\n")
        for n in notes.lines:
            buf.write(f"# note: {n}\n")
        w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
        out_csv = Path(args.csv) if args.csv else results / "speed-vs-error.csv"
        write_atomic(out_csv, buf.getvalue())
        print(f"speed-vs-error: wrote {out_csv} ({len(rows)} configurations)", file=sys.stderr)
    except AccuracyError as e:
        fail(str(e))


if __name__ == "__main__":
    main()
