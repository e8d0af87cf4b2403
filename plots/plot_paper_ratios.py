#!/usr/bin/python3
"""The paper's ratios against ours: memory and time of each algorithm as a percentage of
VF-Ray's (the layout of the paper's Tables 2 and 3), per dataset and resolution. Ours come
from the measured runs under results/raw/ (peak heap, image excluded; median render
seconds; single thread); the paper's from its printed Tables 2 and 3 in results/paper/
(read by harness/tables/paper_io.py; percent of VF-Ray).
Solid lines: ours; dashed: the paper's. Output: plots/out/paper-ratios.png/.svg.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "harness" / "tables"))
from paper_io import PAPER_DIR, PAPER_NAME, load_paper  # noqa: E402
from plot_common import COLOURS, DISPLAY, algo_key, fail, load_raw_runs, parse_args, pyplot, save  # noqa: E402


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
    args = parse_args(__doc__, lambda ap: ap.add_argument("--paper", default=str(PAPER_DIR),
                                                          help="folder of the paper's tables (default results/paper/)"))
    runs = load_raw_runs(args.results)
    paper = load_paper(args.paper)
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
            table = (paper.get(measure) or {}).get(PAPER_NAME.get(ds, ds)) or {}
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
            ax.legend(fontsize=6)
    save(fig, args.out, "paper-ratios")


if __name__ == "__main__":
    main()
