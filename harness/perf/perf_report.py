#!/usr/bin/python3
"""results/perf.md: per algorithm, one thread, psi1024, each dataset at one size: CPU time per
cell step (median of the repeats, `umvr run --counters none`) and instructions per cell step
(the render alone under callgrind, `umvr run --counters cachegrind --repeat 1`), with the
commit and build each number came from. Run by `make perf` (mk/perf.mk)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ALGORITHMS = ["vfray", "bunyk", "meray", "emeray", "zsweep"]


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
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--integrator", default="psi1024")
    ap.add_argument("--out", default="results/perf.md")
    a = ap.parse_args()
    if not os.access(a.umvr, os.X_OK):
        fail(f"{a.umvr}: no umvr executable (run `make build`)")
    for d in a.datasets:
        if not os.path.exists(f"datasets/data/{d}.vtk"):
            fail(f"datasets/data/{d}.vtk missing (run `make datasets`)")
    rows, context = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for d in a.datasets:
            scene = ["--mesh", f"datasets/data/{d}.vtk", "--dataset", d, "--size", f"{a.size}x{a.size}",
                     "--integrator", a.integrator, "--threads", "1"]
            if os.path.exists(f"datasets/tf/{d}.tf"):
                scene += ["--tf", f"datasets/tf/{d}.tf"]
            for algo in a.algorithms:
                print(f"perf: {algo} on {d} at {a.size}^2", flush=True)
                timed = run(a.umvr, ["--algorithm", algo, *scene, "--repeat", str(a.repeat), "--counters", "none"],
                            f"{tmp}/t.json")
                counted = run(a.umvr, ["--algorithm", algo, *scene, "--repeat", "1", "--counters", "cachegrind"],
                              f"{tmp}/c.json")
                steps = timed["frame"]["cellSteps"]
                if steps == 0 or counted["frame"]["cellSteps"] != steps:
                    fail(f"{algo} on {d}: cell steps {steps} and {counted['frame']['cellSteps']} (timed, counted)")
                ir = counted["simulatedCache"]["events"]["Ir"]
                context = context or timed["context"]
                rows.append((timed["displayName"], d, steps, timed["renderCpuSeconds"]["median"],
                             timed["renderSeconds"]["median"], ir))
    c = context
    lines = [
        "# Per-step cost of every renderer (issue 11)", "",
        f"One thread, `{a.integrator}`, {a.size}x{a.size}, the datasets' default views and transfer functions. "
        f"CPU time: median of {a.repeat} frames (process CPU time around the render); instructions: the render "
        "alone under callgrind (`umvr run --counters cachegrind`), stable under load. Wall time is listed "
        "but is only meaningful on a quiet machine.", "",
        f"Made by `make perf{'' if a.size == 512 else ' PERF_SIZE=' + str(a.size)}` at git {c['gitSha']}, "
        f"{c.get('build', 'portable')} build, {c['compiler']}, flags `{c['flags']}`, CPU {c['cpu']} "
        f"({c['hardwareThreads']} hardware threads), host {c['host']}.", "",
        "| algorithm | dataset | cell steps | CPU ns/step | instructions/step | render CPU s | render wall s |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for name, d, steps, cpu, wall, ir in rows:
        lines.append(f"| {name} | {d} | {steps} | {1e9 * cpu / steps:.1f} | {ir / steps:.0f} | {cpu:.3f} | {wall:.3f} |")
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(a.out + ".tmp", a.out)
    print(f"perf: wrote {a.out}")


if __name__ == "__main__":
    main()
