#!/usr/bin/python3
"""Memory and time against image resolution, one figure per dataset (log-log, one line per
algorithm), from the measured runs under results/raw/ (umvr matrix / umvr run output).

Memory: peak heap of the algorithm's structures (image buffer excluded, as in the paper's
tables) and, dashed, peak RSS above the dataset's load-only baseline where the matrix
recorded one. Time: median render seconds. Runs with more than one thread are left out
(the paper's tables are single-threaded), and so are runs under valgrind (--counters cachegrind). Output: plots/out/resolution-<dataset>.png/.svg.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import COLOURS, DISPLAY, algo_key, fail, legend_outside, load_raw_runs, parse_args, pyplot, save  # noqa: E402


def main():
    args = parse_args(__doc__)
    runs = [r for r in load_raw_runs(args.results) if (r["threads"] or 1) == 1 and not r["simulated"]]
    if not runs:
        fail("missing input: no single-threaded run under results/raw")
    plt = pyplot()
    by_ds = defaultdict(list)
    for r in runs:
        by_ds[r["dataset"]].append(r)
    drawn = 0
    for ds, rs in sorted(by_ds.items()):
        series = defaultdict(lambda: defaultdict(list))
        for r in rs:
            label = r["algorithm"] + (f" ({r['options']})" if r["options"] else "")
            series[(r["algorithm"], label)][r["pixels"]].append(r)
        if all(len(pts) < 2 for pts in series.values()):
            print(f"plot_resolution: {ds}: only one resolution measured; figure not drawn", file=sys.stderr)
            continue
        fig, (axm, axt) = plt.subplots(1, 2, figsize=(10, 4))
        for (algo, label), pts in sorted(series.items(), key=lambda kv: (algo_key(kv[0][0]), kv[0][1])):
            xs = sorted(pts)
            side = [int(round(x ** 0.5)) for x in xs]
            colour = COLOURS.get(algo)
            heap = [statistics.median([p["heapPeakBytes"] for p in pts[x]]) / 2**20 for x in xs]
            axm.plot(side, heap, "o-", color=colour, label=DISPLAY.get(algo, algo) + label[len(algo):] + " heap")
            rss = [[p["rssAboveBaselineBytes"] for p in pts[x] if p["rssAboveBaselineBytes"]] for x in xs]
            if all(rss):
                axm.plot(side, [statistics.median(v) / 2**20 for v in rss], "s--", color=colour, alpha=0.6,
                         label=DISPLAY.get(algo, algo) + " RSS above baseline")
            secs = [statistics.median([p["renderSeconds"] for p in pts[x]]) for x in xs]
            axt.plot(side, secs, "o-", color=colour, label=DISPLAY.get(algo, algo) + label[len(algo):])
        sides = sorted({int(round(r["pixels"] ** 0.5)) for r in rs})
        for ax, title, unit in ((axm, "memory", "MiB"), (axt, "render time (median)", "seconds")):
            ax.set_xscale("log", base=2)
            ax.set_xticks(sides, [str(s) for s in sides])
            ax.minorticks_off()
            ax.set_yscale("log")
            ax.set_xlabel("image side (pixels, square images)")
            ax.set_ylabel(f"{title} ({unit})")
            ax.set_title(f"{ds}: {title}")
            ax.grid(True, which="both", alpha=0.3)
            legend_outside(ax)
        save(fig, args.out, f"resolution-{ds}")
        plt.close(fig)
        drawn += 1
    if not drawn:
        fail("missing input: no dataset has runs at two or more resolutions under results/raw")


if __name__ == "__main__":
    main()
