#!/usr/bin/python3
"""The paper's ratios against ours: memory and time of each algorithm as a percentage of
VF-Ray's (the layout of the paper's Tables 2 and 3), per dataset and resolution. Ours come
from the measured runs under results/raw/ (peak heap, image excluded; median render
seconds; single thread); the paper's from its printed Tables 2 and 3 in results/paper/
(read by harness/tables/paper_io.py; percent of VF-Ray).
Without results/raw (git keeps only the tables), ours are the committed results/table2.md
("Peak heap") and results/table3.md ("Render, wall clock (median)"), the same ratios rounded
to 1 %. Solid lines: ours; dashed: the paper's (its 4096² and 8192² rows too). One legend
for the figure, outside the axes. Output: plots/out/paper-ratios.png/.svg.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "harness" / "tables"))
from paper_io import PAPER_DIR, PAPER_NAME, load_paper  # noqa: E402
from plot_common import (COLOURS, DISPLAY, algo_key, fail, has_raw_runs, load_committed_tables,  # noqa: E402
                         load_raw_runs, parse_args, pyplot, save)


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


def ours_from_tables(results):
    """The same, from the committed tables."""
    tables = load_committed_tables(results)
    out = defaultdict(lambda: defaultdict(dict))
    for measure, key in (("memory", "heap"), ("time", "time")):
        for (ds, side), row in tables[key].items():
            for algo, pct in row.items():
                if algo != "vfray":
                    out[(measure, ds)][algo][side] = pct
    return out


def matplotlib_ticker():
    import matplotlib.ticker
    return matplotlib.ticker


def main():
    args = parse_args(__doc__, lambda ap: ap.add_argument("--paper", default=str(PAPER_DIR),
                                                          help="folder of the paper's tables (default results/paper/)"))
    paper = load_paper(args.paper)
    if has_raw_runs(args.results):
        mine, source = ours(load_raw_runs(args.results)), "results/raw"
    else:
        mine, source = ours_from_tables(args.results), "results/table2.md, table3.md"
        print("plot_paper_ratios: no results/raw; ours from the committed tables", file=sys.stderr)
    if not mine:
        fail(f"missing input: no dataset/resolution in {source} has both VF-Ray and another algorithm")
    plt = pyplot()
    datasets = sorted({ds for (_, ds) in mine})
    fig, axes = plt.subplots(2, len(datasets), figsize=(3.6 * len(datasets) + 1.6, 6.4), squeeze=False)
    titles = {"memory": "memory (peak heap)", "time": "render time (median)"}
    handles = {}
    for col, ds in enumerate(datasets):
        for row, measure in enumerate(("memory", "time")):
            ax = axes[row][col]
            for algo, pts in sorted(mine.get((measure, ds), {}).items(), key=lambda kv: algo_key(kv[0])):
                xs = sorted(pts)
                line, = ax.plot(xs, [pts[x] for x in xs], "o-", color=COLOURS.get(algo), label=DISPLAY.get(algo, algo))
                handles.setdefault(algo, line)
            table = (paper.get(measure) or {}).get(PAPER_NAME.get(ds, ds)) or {}
            per_algo = defaultdict(dict)
            for res, vals in table.items():
                for algo, v in (vals or {}).items():
                    if algo != "vfray" and v is not None:
                        per_algo[algo][int(str(res).split("x")[0])] = float(v)
            for algo, pts in sorted(per_algo.items(), key=lambda kv: algo_key(kv[0])):
                xs = sorted(pts)
                ax.plot(xs, [pts[x] for x in xs], "s--", color=COLOURS.get(algo), alpha=0.6, ms=4)
            ax.axhline(100, color="grey", lw=0.8, ls=":")
            ax.set_xscale("log", base=2)
            sides = sorted({x for pts in list(mine.get((measure, ds), {}).values()) + list(per_algo.values())
                            for x in pts})
            ax.set_xticks(sides, [str(x) for x in sides])
            ax.minorticks_off()
            ax.set_xlabel("image side (pixels, square images)")
            ax.set_ylabel(f"{measure}, % of VF-Ray's")
            ax.set_title(f"{ds}: {titles[measure]}" + ("" if table else " (no paper numbers)"))
            ax.grid(True, which="both", alpha=0.3)
    legend = [handles[a] for a in sorted(handles, key=algo_key)]
    legend += [plt.Line2D([], [], color="black", marker="o", ls="-", label=f"ours ({source})"),
               plt.Line2D([], [], color="black", marker="s", ls="--", alpha=0.6, ms=4, label="paper (Tables 2, 3)"),
               plt.Line2D([], [], color="grey", lw=0.8, ls=":", label="VF-Ray (100 %)")]
    fig.legend(handles=legend, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=9)
    save(fig, args.out, "paper-ratios")


if __name__ == "__main__":
    main()
