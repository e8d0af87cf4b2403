#!/usr/bin/python3
"""A gallery of the datasets rendered by each algorithm, like the VF-Ray paper's Figures 3-6:
one row per dataset, one column per algorithm (the reference first), from the images that
`make check-images` wrote (results/image-diffs.json lists them; results/images/<dataset>/
<algorithm>.png), with each algorithm's max difference to the reference under its image, and
a second figure with the difference heatmaps. Output: plots/out/gallery.png/.svg and
plots/out/gallery-differences.png/.svg.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import DISPLAY, algo_key, fail, load_json, parse_args, pyplot, save  # noqa: E402


def main():
    args = parse_args(__doc__)
    results = Path(args.results)
    report = load_json(results / "image-diffs.json", "written by `make check-images`")
    try:
        datasets = [(e["name"], e["size"], e["vsReference"]) for e in report["datasets"]]
    except (KeyError, TypeError) as e:
        fail(f"malformed input {results / 'image-diffs.json'}: missing {e}")
    if not datasets:
        fail(f"missing input: {results / 'image-diffs.json'} lists no rendered dataset")
    algos = sorted({a for _, _, v in datasets for a in v}, key=algo_key)
    columns = ["reference"] + algos
    images = results / "images"
    missing = [str(images / ds / f"{a}.png") for ds, _, v in datasets for a in columns
               if (a == "reference" or a in v) and not (images / ds / f"{a}.png").is_file()]
    if missing:
        fail("missing input images (rerun `make check-images`): " + ", ".join(missing[:5]))
    plt = pyplot()
    import matplotlib.image as mpimg
    for kind in ("gallery", "gallery-differences"):
        cols = columns if kind == "gallery" else algos
        if not cols:
            continue
        fig, axes = plt.subplots(len(datasets), len(cols), figsize=(2.2 * len(cols), 2.4 * len(datasets)),
                                 squeeze=False)
        for r, (ds, size, vs) in enumerate(datasets):
            for c, a in enumerate(cols):
                ax = axes[r][c]
                ax.set_xticks([])
                ax.set_yticks([])
                name = f"{a}.png" if kind == "gallery" else f"{a}-vs-reference.png"
                p = images / ds / name
                if a != "reference" and a not in vs or not p.is_file():
                    ax.text(0.5, 0.5, "not rendered", ha="center", va="center", fontsize=8, transform=ax.transAxes)
                else:
                    img = mpimg.imread(p)
                    ax.set_facecolor("black")
                    ax.imshow(img, interpolation="nearest")
                    if a != "reference":
                        d = vs[a]
                        ax.set_xlabel(f"max {d['maxAbs']:.2g}, >1e-3: {d['over1e-3']}", fontsize=8)
                if r == 0:
                    ax.set_title(DISPLAY.get(a, a) + ("" if kind == "gallery" else " − reference"), fontsize=9)
                if c == 0:
                    ax.set_ylabel(f"{ds} ({size}²)", fontsize=8)
        if kind == "gallery-differences":
            fig.suptitle("|difference| per pixel, log scale: black = 0, dark blue = 1e-8, yellow = 1, magenta = NaN",
                         fontsize=8)
        save(fig, args.out, kind)
        plt.close(fig)


if __name__ == "__main__":
    main()
