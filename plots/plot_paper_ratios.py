#!/usr/bin/python3
"""The paper's ratios against ours: memory and time of each algorithm as a percentage of
VF-Ray's (the layout of the paper's Tables 2 and 3), per dataset and resolution. Ours come
from the measured runs under results/raw/ (peak heap, image excluded; median render
seconds; single thread); the paper's from harness/paper.json, key "paperNumbers":
  {"memory": {DATASET: {"512": {"bunyk": 250.0, ...}, ...}}, "time": {...}}
(percent of VF-Ray; "vfray" itself may be given in MB / seconds and is then ignored here).
Solid lines: ours; dashed: the paper's. Output: plots/out/paper-ratios.png/.svg.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import (COLOURS, DISPLAY, SOURCE_DIR, algo_key, fail, load_json, load_raw_runs,  # noqa: E402
                         legend_outside, parse_args, pyplot, save)


def paper_numbers(path):
    """The "paperNumbers" object of `path`, or, when `path` has none, the whole of
    harness/paper_numbers.json beside it."""
    j = load_json(path, "the paper's experiment, written by the harness")
    p = j.get("paperNumbers") if isinstance(j, dict) else None
    side = Path(path).with_name("paper_numbers.json")
    if p is None and side.is_file():
        p = load_json(side, "the paper's Tables 2 and 3")
        path = side
    if p is None:
        # The printed tables were not available to us: draw our ratios alone, and say so in
        # every panel's title, rather than no figure at all.
        print(f"plot_paper_ratios: no paper numbers ({path} key \"paperNumbers\" or {side}); drawing ours only",
              file=sys.stderr)
        return {}
    if not isinstance(p, dict) or not any(k in p for k in ("memory", "time")):
        fail(f"malformed input: {path}: \"paperNumbers\" has no \"memory\"/\"time\" tables")
    return p


def ours(runs):
    """(measure, dataset) -> algo -> side -> percent of VF-Ray."""
    cells = defaultdict(list)
    for r in runs:
        if (r["threads"] or 1) != 1 or r["options"] or r["simulated"]:
            continue
        cells[(r["dataset"], int(round(r["pixels"] ** 0.5)), r["algorithm"])].append(r)
    out = defaultdict(lambda: defaultdict(dict))
    for (ds, side, algo), rs in cells.items():
        base = cells.get((ds, side, "vfray"))
        if not base or algo == "vfray":
            continue
        for measure, key in (("memory", "heapPeakBytes"), ("time", "renderSeconds")):
            b = statistics.median([x[key] for x in base])
            v = statistics.median([x[key] for x in rs])
            if b:
                out[(measure, ds)][algo][side] = 100.0 * v / b
    return out


def matplotlib_ticker():
    import matplotlib.ticker
    return matplotlib.ticker


def main():
    args = parse_args(__doc__, lambda ap: ap.add_argument("--paper", default=str(SOURCE_DIR / "harness" / "paper.json"),
                                                          help="file with the paper's numbers (default harness/paper.json)"))
    runs = load_raw_runs(args.results)
    paper = paper_numbers(args.paper)
    mine = ours(runs)
    if not mine:
        fail("missing input: no dataset/resolution under results/raw has both VF-Ray and another algorithm")
    plt = pyplot()
    datasets = sorted({ds for (_, ds) in mine})
    fig, axes = plt.subplots(2, len(datasets), figsize=(4.5 * len(datasets), 7), squeeze=False)
    for col, ds in enumerate(datasets):
        for row, measure in enumerate(("memory", "time")):
            ax = axes[row][col]
            for algo, pts in sorted(mine.get((measure, ds), {}).items(), key=lambda kv: algo_key(kv[0])):
                xs = sorted(pts)
                ax.plot(xs, [pts[x] for x in xs], "o-", color=COLOURS.get(algo), label=f"{DISPLAY.get(algo, algo)} (ours)")
            table = (paper.get(measure) or {}).get(ds) or {}
            per_algo = defaultdict(dict)
            for res, vals in table.items():
                for algo, v in (vals or {}).items():
                    if algo != "vfray" and v is not None:
                        per_algo[algo][int(str(res).split("x")[0])] = float(v)
            for algo, pts in sorted(per_algo.items(), key=lambda kv: algo_key(kv[0])):
                xs = sorted(pts)
                ax.plot(xs, [pts[x] for x in xs], "s--", color=COLOURS.get(algo), alpha=0.7,
                        label=f"{DISPLAY.get(algo, algo)} (paper)")
            ax.axhline(100, color="grey", lw=0.6, ls=":")
            ax.set_xscale("log", base=2)
            ax.xaxis.set_major_formatter(matplotlib_ticker().ScalarFormatter())
            ax.set_xlabel("image side (pixels)")
            ax.set_ylabel(f"{measure}, % of VF-Ray")
            ax.set_title(f"{ds}: {measure}" + ("" if table else " (no paper numbers)"))
            ax.grid(True, which="both", alpha=0.3)
            legend_outside(ax)
    save(fig, args.out, "paper-ratios")


if __name__ == "__main__":
    main()
