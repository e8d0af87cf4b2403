#!/usr/bin/python3
"""The VTK peers' images beside the reference and our renderers (issue 14): one row per
dataset at the smallest size of results/peers.json (written by `make peer-table`), one
column per renderer, each with its max difference to the reference; a second row per
dataset shows the difference heatmaps. Inputs: results/peers.json and the PNGs under
results/images/peers/<dataset>-<size>/. Output: plots/out/peer-gallery.png/.svg.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import DISPLAY, fail, load_json, parse_args, pyplot, save  # noqa: E402

PEER_DISPLAY = dict(DISPLAY, **{"vtk-bunyk": "VTK Bunyk", "vtk-zsweep": "VTK ZSweep"})


def main():
    args = parse_args(__doc__)
    results = Path(args.results)
    report = load_json(results / "peers.json", "written by `make peer-table`")
    try:
        rows = report["rows"]
        size = min(r["size"] for r in rows)
    except (KeyError, TypeError, ValueError) as e:
        fail(f"malformed input {results / 'peers.json'}: {e}")
    datasets = list(dict.fromkeys(r["dataset"] for r in rows if r["size"] == size))
    algos = list(dict.fromkeys(r["algorithm"] for r in rows if r["size"] == size))
    columns = ["reference"] + algos
    images = results / "images" / "peers"
    plt = pyplot()
    import matplotlib.image as mpimg
    fig, axes = plt.subplots(2 * len(datasets), len(columns), figsize=(2.0 * len(columns), 4.2 * len(datasets)),
                             squeeze=False)
    for d, ds in enumerate(datasets):
        by_algo = {r["algorithm"]: r for r in rows if r["dataset"] == ds and r["size"] == size}
        for c, a in enumerate(columns):
            for k, name in enumerate((f"{a}.png", f"{a}-vs-reference.png")):
                ax = axes[2 * d + k][c]
                ax.set_xticks([])
                ax.set_yticks([])
                p = images / f"{ds}-{size}" / name
                r = by_algo.get(a)
                if (a == "reference" and k == 1) or not p.is_file():
                    text = "" if a == "reference" and k == 1 else (r["status"] if r and r["status"] != "ok" else "no image")
                    ax.text(0.5, 0.5, text, ha="center", va="center", fontsize=8, wrap=True, transform=ax.transAxes)
                    ax.axis("off" if a == "reference" and k == 1 else "on")
                else:
                    ax.set_facecolor("black")
                    ax.imshow(mpimg.imread(p), interpolation="nearest")
                    if r and "maxAbs" in r and k == 0:
                        ax.set_xlabel(f"max {r['maxAbs']:.2g}, rms {r['rms']:.1g}", fontsize=8)
                if d == 0 and k == 0:
                    ax.set_title(PEER_DISPLAY.get(a, a), fontsize=9)
                if c == 0:
                    ax.set_ylabel(f"{ds} ({size}²)" + ("" if k == 0 else "\n|difference|"), fontsize=8)
    fig.suptitle("VTK peers (vtk-*) and ours against the reference; second row: |difference| per pixel, log scale: "
                 "black = 0, dark blue = 1e-8, yellow = 1, magenta = NaN", fontsize=8)
    save(fig, args.out, "peer-gallery")
    plt.close(fig)


if __name__ == "__main__":
    main()
