#!/usr/bin/python3
"""Cache miss ratios per algorithm, dataset and resolution from the measured runs under
results/raw/: hardware counters (perf_event_open: L1D read misses / L1D reads, LLC misses /
LLC references) where the machine had them, else valgrind's simulated cache (D1 and LL read
miss ratios over data reads), labelled as simulated. Runs without counters carry no numbers
and are not drawn as zeros. Output: plots/out/cache-miss-ratios.png/.svg.
"""
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import COLOURS, DISPLAY, algo_key, fail, legend_outside, load_raw_runs, parse_args, pyplot, save  # noqa: E402


def ratios(run):
    """(source, L1 ratio, last-level ratio) or None."""
    c = run["counters"]
    if c:
        ev = c.get("events", {})
        l1 = ev.get("l1dReadMisses") / ev["l1dReads"] if ev.get("l1dReads") and "l1dReadMisses" in ev else None
        ll = ev.get("llcMisses") / ev["llcReferences"] if ev.get("llcReferences") and "llcMisses" in ev else None
        if l1 is not None or ll is not None:
            return "hardware", l1, ll
    s = run["simulatedCache"]
    if s and (s.get("l1dReadMissRatio") is not None or s.get("llReadMissRatio") is not None):
        return "simulated", s.get("l1dReadMissRatio"), s.get("llReadMissRatio")
    return None


def main():
    args = parse_args(__doc__)
    runs = load_raw_runs(args.results)
    data = defaultdict(dict)  # (dataset, side) -> algo -> (source, l1, ll)
    for r in runs:
        q = ratios(r)
        if q:
            data[(r["dataset"], int(round(r["pixels"] ** 0.5)))][r["algorithm"]] = q
    if not data:
        fail("missing input: no run under results/raw has cache counters (this machine may have none: "
             "run the matrix with --counters cachegrind for simulated ones)")
    plt = pyplot()
    groups = sorted(data)
    algos = sorted({a for g in data.values() for a in g}, key=algo_key)
    fig, axes = plt.subplots(1, 2, figsize=(max(6, 1.2 * len(groups) * len(algos) / 2 + 3), 4), squeeze=False)
    width = 0.8 / len(algos)
    sources = {q[0] for g in data.values() for q in g.values()}
    for k, (idx, name) in enumerate(((1, "L1D read miss ratio"), (2, "last-level miss ratio"))):
        ax = axes[0][k]
        for ai, a in enumerate(algos):
            xs, ys = [], []
            for gi, g in enumerate(groups):
                q = data[g].get(a)
                if q and q[idx] is not None:
                    xs.append(gi + (ai - (len(algos) - 1) / 2) * width)
                    ys.append(q[idx])
            ax.bar(xs, ys, width, color=COLOURS.get(a), label=DISPLAY.get(a, a))
        ax.set_xticks(range(len(groups)), [f"{d}\n{s}²" for d, s in groups], fontsize=8)
        ax.set_ylabel(f"{name} (misses per access)")
        ax.set_title(name)
        ax.grid(True, axis="y", alpha=0.3)
        legend_outside(ax)
    fig.suptitle(f"cache miss ratios during the render ({' and '.join(sorted(sources))} counters)", fontsize=10)
    save(fig, args.out, "cache-miss-ratios")


if __name__ == "__main__":
    main()
