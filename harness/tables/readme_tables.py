#!/usr/bin/python3
"""Rewrite the last section of each algorithm's README ("## Measured in the matrix") from the
raw results of one matrix (results/raw/<config>/): per dataset and image size, the median render
wall clock and CPU time, CPU nanoseconds per cell step (per composited segment for ZSweep,
whose work unit is the segment), and the peak heap. `make reproduce-tables` runs it after the
tables, so the numbers in the READMEs are the ones in results/table2.md and table3.md.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_io import ALGORITHMS, columns, datasets_of, fail, git_shas, index, load, mb, sizes_of  # noqa: E402

HEADING = "## Measured in the matrix"
OLD_HEADINGS = ("## Measured in the quick matrix",)


def section(algo, runs, raw_dir, config_note):
    idx = index(runs, variants=True)
    # The algorithm's own runs, then each variant's (a matrix's option sets) in a column of its own.
    mine = columns(idx, of=algo)
    options = mine != [algo]
    unit = "segment" if algo == "zsweep" else "cell step"
    rows = []
    for ds in datasets_of(runs):
        for size in sizes_of(runs):
            for column in mine:
                r = idx.get((column, ds, size))
                if not r or r["status"] != "ok":
                    continue
                j = r["json"]
                cpu = j["renderCpuSeconds"]["median"]
                steps = j["frame"]["segments" if algo == "zsweep" else "cellSteps"]
                ns = f"{1e9 * cpu / steps:.0f}" if steps else "–"
                side = size.split("x")[0]
                named = f" {' '.join(r['options']) or 'default'} |" if options else ""
                rows.append(f"| {ds} | {side}² |{named} {j['renderSeconds']['median']:.3f} | {cpu:.3f} | {ns} | "
                            f"{mb(j['heap']['peakBytes']):.1f} |")
    if not rows:
        return None
    head = "| dataset | image |" + (" options |" if options else "")
    return [HEADING, "",
            f"Written by `harness/tables/readme_tables.py` from `{raw_dir}` (git {', '.join(git_shas(runs))}, "
            f"{config_note}); see `results/table2.md` / `results/table3.md` for the comparison with the other "
            "algorithms. Where this README quotes other timings above, these supersede them.", "",
            f"{head} render wall s | render CPU s | ns per {unit} (CPU) | peak heap MB |",
            "|---|---|" + ("---|" if options else "") + "---|---|---|---|"] + rows


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--raw", required=True, help="results/raw/<config>")
    ap.add_argument("--algorithms-dir", default=os.path.join(os.path.dirname(__file__), "..", "..", "algorithms"))
    args = ap.parse_args()
    runs, _ = load(args.raw)
    ok = [r for r in runs if r["status"] == "ok"]
    if not ok:
        fail(f"{args.raw}: no successful run")
    p = ok[0]["json"]["parameters"]
    note = (f"{p.get('threads', 1)} thread, {p.get('integrator')}, default views, median of {p.get('repeat')} "
            "renders")
    for algo in ALGORITHMS:
        readme = os.path.join(args.algorithms_dir, algo, "README.md")
        if not os.path.isfile(readme):
            continue
        lines = section(algo, runs, args.raw, note)
        if lines is None:
            continue
        with open(readme) as f:
            text = f.read()
        cut = len(text)
        for h in (HEADING,) + OLD_HEADINGS:
            at = text.find("\n" + h + "\n")
            if at >= 0:
                cut = min(cut, at + 1)
        body = text[:cut].rstrip("\n") + "\n\n" + "\n".join(lines) + "\n"
        tmp = readme + ".tmp"
        with open(tmp, "w") as f:
            f.write(body)
        os.replace(tmp, readme)
        print("wrote", readme)


if __name__ == "__main__":
    main()
