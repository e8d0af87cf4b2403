#!/usr/bin/python3
"""Speed against error from results/speed-vs-error.csv (make speed-vs-error): one panel per
dataset and error measure (RMS, max), render time on x, error against reference+exact on y
(log-log), one marker per configuration (colour = algorithm, shape = integrator, hollow =
float precision), and the Pareto front (no configuration both faster and more accurate)
drawn as a step line. An error of exactly 0 is drawn at the floor of the axis and labelled.
Time is the median render CPU time (renderCpuSeconds) when every row has it, the steadier
figure on a shared machine, else the median wall clock (renderSeconds); the axis says which.
Output: plots/out/speed-vs-error.png/.svg.
"""
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import COLOURS, DISPLAY, algo_key, fail, parse_args, pyplot, save  # noqa: E402

REQUIRED = ["dataset", "size", "algorithm", "precision", "integrator", "renderSeconds", "rmsError", "maxError", "status"]
MARKERS = {"exact": "o", "psi1024": "s", "psi512": "D", "average": "^", "midpoint": "v"}
FLOOR = 1e-12


def read_rows(path):
    if not path.is_file():
        fail(f"missing input {path} (run `make speed-vs-error`)")
    lines = [l for l in path.read_text().splitlines() if l and not l.startswith("#")]
    reader = csv.DictReader(lines)
    if not reader.fieldnames or any(c not in reader.fieldnames for c in REQUIRED):
        fail(f"malformed input {path}: header must contain {', '.join(REQUIRED)}; got {reader.fieldnames}")
    rows = []
    cpu = "renderCpuSeconds" in reader.fieldnames
    for n, r in enumerate(reader, 2):
        if r["status"] != "ok":
            continue
        try:
            r["wall"], r["rms"], r["max"] = float(r["renderSeconds"]), float(r["rmsError"]), float(r["maxError"])
            r["cpu"] = float(r["renderCpuSeconds"]) if cpu and r["renderCpuSeconds"] != "" else None
        except ValueError:
            fail(f"malformed input {path}: data row {n} has a non-numeric time or error: {r}")
        rows.append(r)
    if not rows:
        fail(f"missing input: {path} has no successful configuration")
    clock = "cpu" if all(r["cpu"] is not None for r in rows) else "wall"
    for r in rows:
        r["t"] = r[clock]
    return rows, clock


def pareto(points):
    """Points not dominated in (time, error), sorted by time."""
    front, best = [], float("inf")
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def main():
    args = parse_args(__doc__)
    rows, clock = read_rows(Path(args.results) / "speed-vs-error.csv")
    plt = pyplot()
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    datasets = sorted({r["dataset"] for r in rows})
    fig, axes = plt.subplots(2, len(datasets), figsize=(5.5 * len(datasets), 8), squeeze=False)
    for col, ds in enumerate(datasets):
        rs = [r for r in rows if r["dataset"] == ds]
        for row, (key, label) in enumerate((("rms", "RMS error"), ("max", "max abs error"))):
            ax = axes[row][col]
            for r in sorted(rs, key=lambda r: algo_key(r["algorithm"])):
                c = COLOURS.get(r["algorithm"], "black")
                hollow = r["precision"] == "float"
                ax.scatter(r["t"], max(r[key], FLOOR), marker=MARKERS.get(r["integrator"], "x"), s=40,
                           facecolors="none" if hollow else c, edgecolors=c, linewidths=1.2)
            front = pareto([(r["t"], max(r[key], FLOOR)) for r in rs])
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="black", lw=0.8,
                    alpha=0.6, label="Pareto front")
            if any(r[key] == 0 for r in rs):
                ax.axhline(FLOOR, color="grey", lw=0.5, ls=":")
                ax.text(0.01, FLOOR, "error 0", va="bottom", fontsize=8, color="grey", transform=ax.get_yaxis_transform())
            ax.set_xscale("log")
            ax.set_yscale("log")
            # The times span about one decade: label 1-2-5 steps, not just the powers of ten.
            ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1, 2, 5)))
            ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.set_xlabel(f"render {'CPU' if clock == 'cpu' else 'wall'} seconds (one thread, median)")
            ax.set_ylabel(f"{label} vs reference+exact (RGBA, 0–1)")
            ax.set_title(f"{ds} at {rs[0]['size']}²: {label}")
            ax.grid(True, which="both", alpha=0.3)
    # One legend for the encodings.
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], marker="o", ls="", color=COLOURS.get(a, "black"), label=DISPLAY.get(a, a))
               for a in sorted({r["algorithm"] for r in rows}, key=algo_key)]
    handles += [Line2D([], [], marker=m, ls="", color="black", label=i) for i, m in MARKERS.items()]
    handles += [Line2D([], [], marker="o", ls="", markerfacecolor="none", color="black", label="float (hollow)"),
                Line2D([], [], color="black", lw=0.8, label="Pareto front")]
    fig.legend(handles=handles, loc="center left", fontsize=8, bbox_to_anchor=(1.0, 0.5))
    save(fig, args.out, "speed-vs-error")


if __name__ == "__main__":
    main()
