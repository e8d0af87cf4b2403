#!/usr/bin/python3
"""Memory and time against image resolution, one figure per dataset (log-log, one line per
algorithm), from the measured runs under results/raw/ (umvr matrix / umvr run output).

Memory: peak heap of the algorithm's structures (image buffer excluded, as in the paper's
tables) and, dashed, peak RSS above the dataset's load-only baseline where the matrix
recorded one. Time: median render seconds. Runs with more than one thread are left out
(the paper's tables are single-threaded), and so are runs under valgrind (--counters cachegrind).
Without results/raw (git keeps only the tables), the values are the committed
results/table2.md and table3.md: VF-Ray's MB or seconds, the others from their percentages
(rounded to 1 %). Output: plots/out/resolution-<dataset>.png/.svg.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import (COLOURS, DISPLAY, algo_key, fail, has_raw_runs,  # noqa: E402
                         load_committed_tables, load_raw_runs, parse_args, pyplot, save)


def series_from_raw(results):
    """dataset -> (algorithm, label) -> {"heap"|"rss"|"time": {side: MiB or seconds}}."""
    runs = [r for r in load_raw_runs(results) if (r["threads"] or 1) == 1 and not r["simulated"]]
    if not runs:
        fail("missing input: no single-threaded run under results/raw")
    grouped = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in runs:
        label = DISPLAY.get(r["algorithm"], r["algorithm"]) + (f" ({r['options']})" if r["options"] else "")
        grouped[r["dataset"]][(r["algorithm"], label)][int(round(r["pixels"] ** 0.5))].append(r)
    out = defaultdict(lambda: defaultdict(lambda: defaultdict(dict)))
    for ds, by_algo in grouped.items():
        for key, pts in by_algo.items():
            for side, rs in pts.items():
                out[ds][key]["heap"][side] = statistics.median([p["heapPeakBytes"] for p in rs]) / 2**20
                rss = [p["rssAboveBaselineBytes"] for p in rs if p["rssAboveBaselineBytes"]]
                if rss:
                    out[ds][key]["rss"][side] = statistics.median(rss) / 2**20
                out[ds][key]["time"][side] = statistics.median([p["renderSeconds"] for p in rs])
    return out


def series_from_tables(results):
    """The same from the committed tables (MB there are 10^6 bytes)."""
    out = defaultdict(lambda: defaultdict(lambda: defaultdict(dict)))
    for measure, rows in load_committed_tables(results).items():
        scale = 1e6 / 2**20 if measure != "time" else 1.0
        for (ds, side), row in rows.items():
            for algo, v in row.items():
                absolute = row["vfray"] if algo == "vfray" else row["vfray"] * v / 100.0
                out[ds][(algo, DISPLAY.get(algo, algo))][measure][side] = absolute * scale
    return out


def main():
    args = parse_args(__doc__)
    if has_raw_runs(args.results):
        series, source = series_from_raw(args.results), "results/raw"
    else:
        series, source = series_from_tables(args.results), "results/table2.md, table3.md"
        print("plot_resolution: no results/raw; values from the committed tables", file=sys.stderr)
    plt = pyplot()
    import matplotlib.ticker as ticker
    drawn = 0
    for ds, by_algo in sorted(series.items()):
        if all(len(m["time"]) < 2 for m in by_algo.values()):
            print(f"plot_resolution: {ds}: only one resolution measured; figure not drawn", file=sys.stderr)
            continue
        fig, (axm, axt) = plt.subplots(1, 2, figsize=(10.5, 4))
        handles = []
        for (algo, label), m in sorted(by_algo.items(), key=lambda kv: (algo_key(kv[0][0]), kv[0][1])):
            colour = COLOURS.get(algo)
            xs = sorted(m["heap"])
            axm.plot(xs, [m["heap"][x] for x in xs], "o-", color=colour)
            if m["rss"] and sorted(m["rss"]) == xs:
                axm.plot(xs, [m["rss"][x] for x in xs], "s--", color=colour, alpha=0.6, ms=4)
            xs = sorted(m["time"])
            handles += axt.plot(xs, [m["time"][x] for x in xs], "o-", color=colour, label=label)
        sides = sorted({x for m in by_algo.values() for x in m["time"]})
        for ax, title, unit in ((axm, "memory", "MiB"), (axt, "render time (median)", "seconds")):
            ax.set_xscale("log", base=2)
            ax.set_xticks(sides, [str(s) for s in sides])
            ax.minorticks_off()
            ax.set_yscale("log")
            # Ticks at 1, 2, 5 per decade, written plainly: a range within one decade still gets labels.
            ax.yaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1, 2, 5)))
            ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
            ax.set_xlabel("image side (pixels, square images)")
            ax.set_ylabel(f"{title} ({unit})")
            ax.set_title(f"{ds}: {title}")
            ax.grid(True, which="both", alpha=0.3)
        # One legend for both plots, outside them: colours are algorithms, line styles the measure.
        handles += [plt.Line2D([], [], color="black", marker="o", ls="-", label="memory: peak heap"),
                    plt.Line2D([], [], color="black", marker="s", ls="--", alpha=0.6, ms=4,
                               label="memory: peak RSS above\nthe load-only baseline")]
        fig.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=9)
        fig.text(0.0, -0.02, f"one thread; from {source}", fontsize=8, color="grey")
        save(fig, args.out, f"resolution-{ds}")
        plt.close(fig)
        drawn += 1
    if not drawn:
        fail(f"missing input: no dataset has runs at two or more resolutions in {source}")


if __name__ == "__main__":
    main()
