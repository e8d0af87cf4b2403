#!/usr/bin/python3
"""make check-images: render every dataset with every registered algorithm and with the
reference (exact integrator), compare, and write results/image-diffs.md (+ .json), the images
(.exr floats, .png for viewing) and difference heatmaps under results/images/<dataset>/.

The VF-Ray paper says VF-Ray, ME-Ray and EME-Ray give identical images and Bunyk does not;
the verdict lines of the report are computed here from the measured differences.

Where a dataset's mesh folds (interior faces with both cells on one side, as `umvr info
--validate` reports), overlapping cells have no single line integral and each traversal may
legitimately differ: `umvr folds` counts, for every algorithm that differs from the reference
by more than 1e-6, how many of those pixels lie over the folded cells, and the report checks
the identical-image claim with and without them.

The reference is brute force: its time at the requested size is estimated from a 128^2
render first, and a dataset whose estimate exceeds --reference-budget seconds is compared at
the largest smaller size that fits (labelled in the report).
"""

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from accuracy_common import (SOURCE_DIR, AccuracyError, Notes, RenderResult, context_line, diff,  # noqa: E402
                             discover_datasets, fail, fmt, folds, registered_algorithms, render, to_png,
                             umvr_binary, write_atomic)

DISPLAY = {"reference": "Reference", "vfray": "VF-Ray", "bunyk": "Bunyk", "meray": "ME-Ray", "emeray": "EME-Ray",
           "zsweep": "ZSweep"}
IDENTICAL_TOL = 1e-6  # ARCHITECTURE.md §4: VF-Ray, ME-Ray, EME-Ray and the reference agree to 1e-6


def choose_size(umvr, ds, size, threads, budget, work, notes):
    """Render a 128^2 reference probe and pick the size whose estimated time fits the budget."""
    probe = 128
    if size <= probe:
        return size, None
    r = render(umvr, "reference", ds.args, probe, work / "reference-probe.exr", work / "reference-probe.json",
               threads=threads, timeout=budget)
    (work / "reference-probe.exr").unlink(missing_ok=True)
    (work / "reference-probe.json").unlink(missing_ok=True)
    if not r.ok:
        return None, r
    # Render time grows with the pixel count; loading the mesh does not.
    seconds = r.stats.get("renderSeconds", r.seconds)
    for s in sorted({size, 1024, 768, 512, 384, 256, 128}, reverse=True):
        if s > size:
            continue
        estimate = seconds * (s / probe) ** 2
        if estimate <= budget or s == probe:
            if s != size:
                notes.add(f"dataset {ds.name}: reference estimated at {seconds * (size / probe) ** 2:.0f} s for "
                          f"{size}^2 with {threads} threads (over the {budget:.0f} s budget); compared at {s}^2 instead")
            return s, None
    return probe, None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--umvr", help="umvr binary (default: $UMVR, else build/bin/umvr)")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--threads", type=int, default=2, help="render threads (images do not depend on it)")
    ap.add_argument("--datasets", nargs="*", help="dataset names (default: all available)")
    ap.add_argument("--algorithms", nargs="*", help="algorithm keys (default: all registered)")
    ap.add_argument("--reference-budget", type=float, default=900, help="seconds allowed for one reference render")
    ap.add_argument("--timeout", type=float, default=900, help="seconds allowed for one algorithm render")
    ap.add_argument("--results", default=str(SOURCE_DIR / "results"))
    ap.add_argument("--reuse", action="store_true",
                    help="keep images already rendered at the same size (their --stats JSON says so)")
    args = ap.parse_args()

    try:
        umvr = umvr_binary(args.umvr)
        notes = Notes()
        algos = [a for a in registered_algorithms(umvr) if a != "reference"]
        if args.algorithms:
            for a in args.algorithms:
                if a not in algos:
                    notes.add(f"algorithm {a}: not registered in this build; skipped")
            algos = [a for a in algos if a in args.algorithms]
        for a in ("vfray", "bunyk", "meray", "emeray", "zsweep"):
            if a not in algos and not args.algorithms:
                notes.add(f"algorithm {a}: not registered in this build (folder absent); skipped")
        datasets = discover_datasets(umvr, notes, args.datasets)
        if not datasets:
            raise AccuracyError("no dataset to render (missing: run `make datasets`)")
        results = Path(args.results)
        images = results / "images"
        report = {"context": context_line(umvr), "requestedSize": args.size, "threads": args.threads,
                  "integrator": "exact", "datasets": []}

        for ds in datasets:
            work = images / ds.name
            work.mkdir(parents=True, exist_ok=True)
            print(f"check-images: {ds.name}", file=sys.stderr)
            kept = cached(args, work / "reference.exr", work / "reference.json", args.size)
            size, err = (args.size, None) if kept else choose_size(umvr, ds, args.size, args.threads,
                                                                   args.reference_budget, work, notes)
            if err:
                notes.add(f"dataset {ds.name}: reference failed ({err.status}); dataset skipped")
                continue
            entry = {"name": ds.name, "note": ds.note, "size": size, "renders": {}, "vsReference": {}, "pairwise": {}}
            ref = cached(args, work / "reference.exr", work / "reference.json", size) or render(
                umvr, "reference", ds.args, size, work / "reference.exr", work / "reference.json",
                threads=args.threads, timeout=args.reference_budget * 2)
            if not ref.ok:
                notes.add(f"dataset {ds.name}: reference failed ({ref.status}); dataset skipped")
                continue
            to_png(work / "reference.exr", work / "reference.png")
            entry["renders"]["reference"] = summary(ref)
            done = ["reference"]
            for a in algos:
                r = cached(args, work / f"{a}.exr", work / f"{a}.json", size) or render(
                    umvr, a, ds.args, size, work / f"{a}.exr", work / f"{a}.json", threads=args.threads,
                    timeout=args.timeout)
                entry["renders"][a] = summary(r)
                if not r.ok:
                    notes.add(f"{a} on {ds.name}: {r.status}")
                    continue
                if not (work / f"{a}.png").is_file() or not args.reuse:
                    to_png(work / f"{a}.exr", work / f"{a}.png")
                entry["vsReference"][a] = pick(diff(umvr, work / f"{a}.exr", work / "reference.exr",
                                                    heatmap=work / f"{a}-vs-reference.png"))
                done.append(a)
                if entry["vsReference"][a]["over1e-6"] > 0:
                    entry.setdefault("folds", {})[a] = folds(umvr, ds.args, size, work / f"{a}.exr",
                                                             work / "reference.exr", IDENTICAL_TOL)
            for i, a in enumerate(done):
                for b in done[i + 1:]:
                    d = pick(diff(umvr, work / f"{a}.exr", work / f"{b}.exr"))
                    entry["pairwise"][f"{a}|{b}"] = d
            report["datasets"].append(entry)
            # Write after every dataset, so an interrupted run still leaves a consistent report.
            pending = [d.name for d in datasets[datasets.index(ds) + 1:]]
            write_report(results, report, notes, algos, pending)

        write_report(results, report, notes, algos, [])
        print(f"check-images: wrote {results / 'image-diffs.md'}", file=sys.stderr)
        for v in report["verdicts"]:
            print(v, file=sys.stderr)
    except AccuracyError as e:
        fail(str(e))


def write_report(results, report, notes, algos, pending):
    report["notes"] = notes.lines + ([f"run in progress or interrupted: not yet compared: {', '.join(pending)}"]
                                     if pending else [])
    report["verdicts"] = verdicts(report["datasets"])
    write_atomic(results / "image-diffs.json", json.dumps(report, indent=2) + "\n")
    write_atomic(results / "image-diffs.md", markdown(report, algos))


def cached(args, path, stats_path, size):
    """A RenderResult for an image kept from an earlier run (--reuse), or None."""
    if not args.reuse or not Path(path).is_file() or not Path(stats_path).is_file():
        return None
    try:
        stats = json.loads(Path(stats_path).read_text())
    except json.JSONDecodeError:
        return None
    if stats.get("size") != [size, size] or stats.get("integrator") != "exact":
        return None
    return RenderResult(True, "ok", stats.get("renderSeconds", 0.0), stats, "")


def summary(r):
    frame = r.stats.get("frame", {}) if r.stats else {}
    return {"status": r.status, "renderSeconds": r.stats.get("renderSeconds") if r.stats else None,
            "wallSeconds": r.seconds, "unresolvedPixels": frame.get("unresolvedPixels"),
            "nanPixels": frame.get("nanPixels"), "degenerateEvents": frame.get("degenerateEvents")}


def pick(d):
    return {"maxAbs": d["maxAbs"], "rms": d["rms"], "meanAbs": d["meanAbs"], "psnrDb": d["psnrDb"],
            "over1e-3": d["overBy"][1e-3], "over1e-6": d["overBy"][1e-6], "pixels": d["pixels"],
            "nanPixels": d["nanPixelsA"]}


def pair(entry, a, b):
    return entry["pairwise"].get(f"{a}|{b}") or entry["pairwise"].get(f"{b}|{a}")


def verdicts(datasets):
    """The paper's image claims, decided from the numbers."""
    out = []
    trio = ["vfray", "meray", "emeray"]
    present = [a for a in trio if any(a in e["vsReference"] for e in datasets)]
    absent = [a for a in trio if a not in present]
    pairs = [(e["name"], a, b, pair(e, a, b)) for e in datasets for i, a in enumerate(present)
             for b in present[i + 1:] if pair(e, a, b)]
    refs = [(e["name"], a, e["vsReference"][a]) for e in datasets for a in present if a in e["vsReference"]]
    scope = f" — only {', '.join(present)} measured ({', '.join(absent)} not registered or failed)" if absent else ""
    if len(present) < 2:
        out.append("Verdict (VF-Ray = ME-Ray = EME-Ray): NOT CHECKED — fewer than two of them rendered"
                   f" ({', '.join(absent)} missing).")
    else:
        worst = max(pairs, key=lambda p: p[3]["maxAbs"])
        bitwise = all(p[3]["maxAbs"] == 0 for p in pairs)
        holds = worst[3]["maxAbs"] <= IDENTICAL_TOL
        word = ("HOLDS" if not absent else "HOLDS FOR THOSE MEASURED") if holds else "DOES NOT HOLD"
        out.append(f"Verdict (VF-Ray = ME-Ray = EME-Ray){scope}: {word} — largest pairwise max abs difference "
                   f"{fmt(worst[3]['maxAbs'])} ({worst[1]} vs {worst[2]} on {worst[0]}) over {len(pairs)} pairs, "
                   f"tolerance {IDENTICAL_TOL:g}; {'bitwise identical' if bitwise else 'not bitwise identical'}.")
    if refs:
        worst = max(refs, key=lambda r: r[2]["maxAbs"])
        out.append(f"Check (the same against the reference, ARCHITECTURE.md §4): "
                   f"{'HOLDS' if worst[2]['maxAbs'] <= IDENTICAL_TOL else 'DOES NOT HOLD'} — largest max abs difference "
                   f"{fmt(worst[2]['maxAbs'])} ({worst[1]} on {worst[0]}), tolerance {IDENTICAL_TOL:g}.")
        by_name = {e["name"]: e for e in datasets}
        off = [(n, a, d["over1e-6"], by_name[n].get("folds", {}).get(a)) for n, a, d in refs if d["over1e-6"] > 0]
        if off:
            # Pixels over folded cells excluded: what remains is the renderers' own disagreement.
            left = [(n, a, px - (f["underFolds"] if f else 0), px) for n, a, px, f in off]
            bad = [x for x in left if x[2] > 0]
            folded = sorted({n for n, a, px, f in off if f and f["foldedFaces"] > 0})
            out.append(f"Check without the pixels over folded cells (`umvr folds`; folded meshes: "
                       f"{', '.join(folded) or 'none'}): {'HOLDS' if not bad else 'DOES NOT HOLD'} — "
                       + ("; ".join(f"{a} on {n}: {px - rest} of {px} pixels > {IDENTICAL_TOL:g} lie over folded cells"
                                    for n, a, rest, px in left) if not bad else
                          "; ".join(f"{a} on {n}: {rest} of {px} pixels > {IDENTICAL_TOL:g} are not over folded cells"
                                    for n, a, rest, px in bad)) + ".")
    bunyk = [(e["name"], b, pair(e, "bunyk", b)) for e in datasets for b in present if pair(e, "bunyk", b)]
    if not bunyk:
        out.append("Verdict (Bunyk differs from them): NOT CHECKED — Bunyk or the ray casters it is compared with "
                   "not rendered.")
    else:
        worst = max(bunyk, key=lambda p: p[2]["maxAbs"])
        differs = worst[2]["maxAbs"] > IDENTICAL_TOL
        px = max(p[2]["over1e-3"] for p in bunyk)
        ds = sorted({p[0] for p in bunyk if p[2]["maxAbs"] > IDENTICAL_TOL})
        out.append(f"Verdict (Bunyk differs from them): {'HOLDS' if differs else 'DOES NOT HOLD'} — largest max abs "
                   f"difference {fmt(worst[2]['maxAbs'])} (vs {worst[1]} on {worst[0]}); different (> {IDENTICAL_TOL:g}) "
                   f"on {len(ds)} of {len({p[0] for p in bunyk})} datasets; at most {px} pixels > 1e-3 on one dataset.")
    return out


def markdown(report, algos):
    L = ["# Image differences between the algorithms and the reference", "",
         "Made by `make check-images` (`harness/accuracy/check_images.py`); do not edit by hand.", "",
         f"- Run: {report['context']}",
         f"- Integrator `exact`, default algorithm options (each algorithm's own default precision), "
         f"requested size {report['requestedSize']}², {report['threads']} render threads.",
         "- Differences: per channel of premultiplied RGBA floats; \"px > t\" counts pixels whose largest channel "
         "difference exceeds t. RMS over all channels. Heatmaps: log scale, black = exactly equal, dark blue = 1e-8, "
         "pale yellow = 1, magenta = NaN.",
         "- \"render s\" is the render time of this one image with the threads above, on whatever else the machine "
         "was running: a sanity figure, not a benchmark (timings: `make reproduce-tables`, `make speed-vs-error`).",
         f"- Images: `results/images/<dataset>/<algorithm>.exr` (float) and `.png`; heatmaps "
         f"`<algorithm>-vs-reference.png`.", "", "## Verdicts", ""]
    L += [f"- {v}" for v in report["verdicts"]]
    for e in report["datasets"]:
        ref = e["renders"]["reference"]
        label = f" — {e['note']}" if e["note"] else ""
        size_note = "" if e["size"] == report["requestedSize"] else f" (reduced from {report['requestedSize']}², see notes)"
        L += ["", f"## {e['name']} at {e['size']}²{size_note}{label}", "",
              f"Reference render {fmt(ref['renderSeconds'])} s with {report['threads']} threads.", "",
              "| algorithm | max abs | RMS | px > 1e-3 | px > 1e-6 | unresolved | NaN px | render s | status |",
              "|---|---|---|---|---|---|---|---|---|"]
        for a in algos:
            r = e["renders"].get(a)
            if r is None:
                continue
            d = e["vsReference"].get(a)
            if d:
                L.append(f"| {DISPLAY.get(a, a)} | {fmt(d['maxAbs'])} | {fmt(d['rms'])} | {d['over1e-3']} | "
                         f"{d['over1e-6']} | {fmt(r['unresolvedPixels'])} | {fmt(r['nanPixels'])} | "
                         f"{fmt(r['renderSeconds'])} | {r['status']} |")
            else:
                L.append(f"| {DISPLAY.get(a, a)} | – | – | – | – | – | – | – | {r['status']} |")
        f = e.get("folds", {})
        if f:
            any_f = next(iter(f.values()))
            if any_f["foldedFaces"] == 0:
                L += ["", "`umvr folds`: the mesh has no folded faces; the differences above are the algorithms' own."]
            else:
                L += ["", f"`umvr folds`: the mesh has {any_f['foldedFaces']} folded faces ({any_f['foldedFaceCells']} "
                      f"cells on them), over which {any_f['footprintPixels']} pixels of this view lie. Pixels > 1e-6 "
                      "against the reference that lie over them: " +
                      ", ".join(f"{DISPLAY.get(a, a)} {v['underFolds']} of {v['pixels']}" for a, v in f.items()) + "."]
        names = ["reference"] + [a for a in algos if a in e["vsReference"]]
        if len(names) > 2:
            L += ["", "Pairwise max abs difference (upper) and pixels > 1e-6 (lower):", "",
                  "| | " + " | ".join(DISPLAY.get(n, n) for n in names) + " |",
                  "|---" * (len(names) + 1) + "|"]
            for i, a in enumerate(names):
                row = []
                for j, b in enumerate(names):
                    if i == j:
                        row.append("·")
                    else:
                        d = pair(e, a, b)
                        row.append(fmt(d["maxAbs"]) if i < j else str(d["over1e-6"]))
                L.append(f"| {DISPLAY.get(a, a)} | " + " | ".join(row) + " |")
    L += ["", "## Notes", ""]
    L += [f"- {n}" for n in report["notes"]] or ["- none"]
    return "\n".join(L) + "\n"


if __name__ == "__main__":
    main()
