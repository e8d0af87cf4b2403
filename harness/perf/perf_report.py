#!/usr/bin/python3
"""results/perf.md: per algorithm, one thread, psi1024, each dataset at one size: CPU time per
cell step (median of the repeats, `umvr run --counters none`) and instructions per cell step
(the render alone under callgrind, `umvr run --counters cachegrind --repeat 1`), with the
commit and build each number came from. Callgrind may run a smaller image of the same view
(--callgrind-size) when the full size takes too long under it; its per-step counts are then
those of that size, and the table says so. Run by `make perf` (mk/perf.mk)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ALGORITHMS = ["vfray", "bunyk", "meray", "emeray", "zsweep"]
KEEP_MARKER = "<!-- make perf keeps what follows -->"


def fail(msg):
    print(f"perf: {msg}", file=sys.stderr)
    sys.exit(1)


def run(umvr, args, out):
    proc = subprocess.run([umvr, "run", *args, "--out", out], capture_output=True, text=True)
    if proc.returncode != 0:
        fail(f"`umvr run {' '.join(args)}` failed ({proc.returncode}): {proc.stderr.strip()[-400:]}")
    with open(out) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--umvr", default=os.environ.get("UMVR", "build/bin/umvr"))
    ap.add_argument("--datasets", nargs="+", default=["blunt", "spx"])
    ap.add_argument("--algorithms", nargs="+", default=ALGORITHMS)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--callgrind-size", type=int, default=0, help="image side under callgrind (default: --size)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--integrator", default="psi1024")
    ap.add_argument("--out", default="results/perf.md")
    a = ap.parse_args()
    cgSize = a.callgrind_size or a.size
    if a.size < 1 or cgSize < 1:
        fail(f"--size {a.size} / --callgrind-size {cgSize}: must be positive")
    if not os.access(a.umvr, os.X_OK):
        fail(f"{a.umvr}: no umvr executable (run `make build`)")
    for d in a.datasets:
        if not os.path.exists(f"datasets/data/{d}.vtk"):
            fail(f"datasets/data/{d}.vtk missing (run `make datasets`)")
    rows, context = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for d in a.datasets:
            scene = ["--mesh", f"datasets/data/{d}.vtk", "--dataset", d, "--integrator", a.integrator, "--threads", "1"]
            if os.path.exists(f"datasets/tf/{d}.tf"):
                scene += ["--tf", f"datasets/tf/{d}.tf"]
            for algo in a.algorithms:
                print(f"perf: {algo} on {d} at {a.size}^2 (callgrind {cgSize}^2)", flush=True)
                timed = run(a.umvr, ["--algorithm", algo, *scene, "--size", f"{a.size}x{a.size}", "--repeat",
                                     str(a.repeat), "--counters", "none"], f"{tmp}/t.json")
                counted = run(a.umvr, ["--algorithm", algo, *scene, "--size", f"{cgSize}x{cgSize}", "--repeat", "1",
                                       "--counters", "cachegrind"], f"{tmp}/c.json")
                steps, cgSteps = timed["frame"]["cellSteps"], counted["frame"]["cellSteps"]
                if steps == 0 or cgSteps == 0 or (cgSize == a.size and cgSteps != steps):
                    fail(f"{algo} on {d}: cell steps {steps} and {cgSteps} (timed, counted)")
                ev = counted["simulatedCache"]["events"]
                context = context or timed["context"]
                rows.append((timed["displayName"], d, steps, timed["renderCpuSeconds"]["median"],
                             timed["renderSeconds"]["median"], cgSteps, ev["Ir"], ev.get("D1mr", 0) + ev.get("D1mw", 0),
                             ev.get("DLmr", 0) + ev.get("DLmw", 0)))
    c = context
    lines = [
        "# Per-step cost of every renderer (issue 11)", "",
        f"One thread, `{a.integrator}`, {a.size}x{a.size}, the datasets' default views and transfer functions. "
        f"CPU time: median of {a.repeat} frames (process CPU time around the render); instructions and simulated "
        f"D1/LL misses (reads + writes; cache model in harness/cachegrind.cpp): the render alone under callgrind "
        f"(`umvr run --counters cachegrind`) at {cgSize}x{cgSize}"
        f"{' of the same view (the full size takes too long under callgrind), per step of that image' if cgSize != a.size else ''}"
        ", stable under load. Wall time is listed but is only meaningful on a quiet machine.", "",
        f"Made by `make perf{'' if a.size == 512 else ' PERF_SIZE=' + str(a.size)}"
        f"{'' if cgSize == a.size else ' PERF_CALLGRIND_SIZE=' + str(cgSize)}` at git {c['gitSha']}, "
        f"{c.get('build', 'portable')} build, {c['compiler']}, flags `{c['flags']}`, CPU {c['cpu']} "
        f"({c['hardwareThreads']} hardware threads), host {c['host']}.", "",
        "| algorithm | dataset | cell steps | CPU ns/step | render CPU s | render wall s | callgrind steps "
        "| instructions/step | D1 misses/step | LL misses/step |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, d, steps, cpu, wall, cgSteps, ir, d1, ll in rows:
        lines.append(f"| {name} | {d} | {steps} | {1e9 * cpu / steps:.1f} | {cpu:.3f} | {wall:.3f} | {cgSteps} "
                     f"| {ir / cgSteps:.0f} | {d1 / cgSteps:.2f} | {ll / cgSteps:.3f} |")
    # Notes below the marker (targets, comparisons measured by other commands) survive a rerun.
    kept = ""
    if os.path.exists(a.out):
        with open(a.out) as f:
            old = f.read()
        if KEEP_MARKER in old:
            kept = "\n" + old[old.index(KEEP_MARKER):]
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n" + kept)
    os.replace(a.out + ".tmp", a.out)
    print(f"perf: wrote {a.out}")


if __name__ == "__main__":
    main()
