#!/usr/bin/python3
"""Speedup against threads (solid) and against MPI ranks of one thread (dashed), one panel per
dataset, one line per algorithm, from results/scaling/raw/ (written by `make scaling`; the
median over the cycles of each configuration). The
dotted diagonal is perfect scaling; the star is the machine's own ceiling (`umvr cpus`: a fixed
probe on every CPU at once against the fastest alone, median over the probes). Output: plots/out/scaling.png/.svg.
"""
import json
import statistics
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import COLOURS, DISPLAY, algo_key, fail, legend_outside, parse_args, pyplot, save  # noqa: E402


def main():
    args = parse_args(__doc__)
    raw = Path(args.results) / "scaling" / "raw"
    cycles = defaultdict(lambda: defaultdict(list))  # (dataset, algorithm) -> {(threads, ranks): [seconds]}
    probes = defaultdict(dict)  # dataset -> {probe as text: (cpu count, ceiling)}
    for p in sorted(raw.glob("*/*/t*-r*-c*.json")):
        try:
            j = json.loads(p.read_text())
            t, rest = p.stem[1:].split("-r")
            r, c = rest.split("-c")
            cycles[(p.parts[-3], p.parts[-2])][(int(t), int(r))].append((int(c), j["renderSeconds"]["median"]))
            if j.get("cpuProbe"):
                probes[p.parts[-3]][json.dumps(j["cpuProbe"], sort_keys=True)] = \
                    (len(j["cpuProbe"]["cpus"]), j["cpuProbe"]["ceiling"])
        except (ValueError, KeyError, json.JSONDecodeError) as e:
            fail(f"{p}: malformed scaling result ({e})")
    # Speedup as in results/scaling.md: the median of each cycle's own ratio to the 1-thread run.
    runs = {}
    for key, pts in cycles.items():
        base = dict(pts.get((1, 1), []))
        runs[key] = {cfg: statistics.median(base[c] / sec for c, sec in v if c in base)
                     for cfg, v in pts.items() if any(c in base for c, _ in v)}
    if not runs:
        fail(f"missing input: no results under {raw} (run `make scaling`)")
    plt = pyplot()
    datasets = sorted({d for d, _ in runs})
    fig, axes = plt.subplots(1, len(datasets), figsize=(4.2 * len(datasets) + 1.4, 3.6), squeeze=False)
    top = 1
    for ax, d in zip(axes[0], datasets):
        for (ds, algo), pts in sorted(runs.items(), key=lambda kv: algo_key(kv[0][1])):
            if ds != d or (1, 1) not in pts:
                continue
            threads = sorted(t for t, r in pts if r == 1)
            ranks = sorted(r for t, r in pts if t == 1)
            colour = COLOURS.get(algo)
            ax.plot(threads, [pts[(t, 1)] for t in threads], "-o", color=colour, label=f"{DISPLAY.get(algo, algo)} threads")
            if len(ranks) > 1:
                ax.plot(ranks, [pts[(1, r)] for r in ranks], "--s", color=colour, mfc="none",
                        label=f"{DISPLAY.get(algo, algo)} ranks")
            top = max(top, max(threads + ranks))
        ax.plot([1, top], [1, top], ":", color="#888888", label="perfect")
        if probes.get(d):
            ncpu = max(n for n, _ in probes[d].values())
            ax.plot([ncpu], [statistics.median(c for n, c in probes[d].values() if n == ncpu)], "*", color="black",
                    markersize=11, label="machine ceiling (probe)")
        ax.set_title(d)
        ax.set_xlabel("threads, or MPI ranks of 1 thread")
        ax.set_ylabel("speedup over 1 thread (x)")
        ax.set_xticks(range(1, top + 1))
        ax.grid(alpha=0.3)
    legend_outside(axes[0][-1])
    save(fig, args.out, "scaling")


if __name__ == "__main__":
    main()
