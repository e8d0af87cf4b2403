#!/usr/bin/python3
"""results/perf.md: per algorithm, one thread, psi1024, each dataset at one size: CPU time per
cell step and instructions per cell step (the render alone under callgrind, `umvr run
--counters cachegrind --repeat 1`), with the commit and build each number came from. Callgrind
may run a smaller image of the same view (--callgrind-size) when the full size takes too long
under it; its per-step counts are then those of that size, and the table says so.

The timed runs (`umvr run --counters none`, --repeat frames each) go in rounds: each round runs
every algorithm once, pinned to the CPU that `umvr cpus` found fastest at the round's start,
and the table gives each algorithm's median over the rounds and its ratio to the first
algorithm as the median of the rounds' own ratios. The host of a VM changes speed from minute
to minute (VF-Ray's Blunt 512² frame measured 0.41 s in one unrounded run and 0.28 s a few
minutes later): algorithms measured one after the other would compare those minutes, the
rounds compare algorithms. Each algorithm's README gets its rows between the markers
README_BEGIN and README_END (--readmes-only writes them from an existing results/perf.md).
Run by `make perf` (mk/perf.mk)."""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scaling"))
from scaling_report import fastest_cpu, probe_cpus  # noqa: E402  (one probe for every report)

ALGORITHMS = ["vfray", "bunyk", "meray", "emeray", "zsweep"]
DISPLAY = {"vfray": "VF-Ray", "bunyk": "Bunyk", "meray": "ME-Ray", "emeray": "EME-Ray", "zsweep": "ZSweep"}
KEEP_MARKER = "<!-- make perf keeps what follows -->"
# Each algorithm's README holds its rows of the table between these lines (rewritten by each run).
README_BEGIN = "<!-- make perf writes from here -->"
README_END = "<!-- make perf writes up to here -->"


def fail(msg):
    print(f"perf: {msg}", file=sys.stderr)
    sys.exit(1)


def run(umvr, args, out, cpu=None):
    cmd = [umvr, "run", *args, "--out", out]
    if cpu is not None:
        cmd = ["taskset", "-c", str(cpu)] + cmd
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        fail(f"`umvr run {' '.join(args)}` failed ({proc.returncode}): {proc.stderr.strip()[-400:]}")
    with open(out) as f:
        return json.load(f)


def schedule(datasets, algorithms, rounds):
    """The timed runs in order: per dataset, `rounds` rounds that each visit every algorithm."""
    return [(d, r, al) for d in datasets for r in range(rounds) for al in algorithms]


def summarize(seconds, baseline):
    """seconds: {algorithm: [seconds per round]}. Each algorithm's median over the rounds, and
    its ratio to `baseline` as the median of the rounds' own ratios (None for a round either
    did not run)."""
    out = {}
    for al, xs in seconds.items():
        ratios = [x / b for x, b in zip(xs, seconds.get(baseline, [])) if x is not None and b]
        done = [x for x in xs if x is not None]
        out[al] = (statistics.median(done) if done else None, statistics.median(ratios) if ratios else None)
    return out


def update_readme(path, block):
    """Replace the text between README_BEGIN and README_END in `path` with `block`; False (and
    nothing written) when the file lacks the pair."""
    if not os.path.isfile(path):
        return False
    with open(path) as f:
        text = f.read()
    begin, end = text.find(README_BEGIN), text.find(README_END)
    if begin < 0 or end < begin:
        return False
    new = text[:begin + len(README_BEGIN)] + "\n" + block.rstrip("\n") + "\n" + text[end:]
    with open(path + ".tmp", "w") as f:
        f.write(new)
    os.replace(path + ".tmp", path)
    return True


def write_readmes(perf_md, algorithms_dir):
    """Each algorithm's rows of perf_md's table, with its header and the sentence naming the
    commit, into that algorithm's README (results/perf.md is the one source)."""
    if not os.path.isfile(perf_md):
        fail(f"{perf_md}: not found (run `make perf`)")
    with open(perf_md) as f:
        text = f.read().split(KEEP_MARKER)[0]
    table = [line for line in text.splitlines() if line.startswith("|")]
    made = next((line for line in text.splitlines() if line.startswith("Made by")), "")
    if len(table) < 3:
        fail(f"{perf_md}: no table")
    header, rule, body = table[0], table[1], table[2:]
    names = {v: k for k, v in DISPLAY.items()}
    for algo in {names.get(row.split("|")[1].strip()) for row in body} - {None}:
        own = [row for row in body if names.get(row.split("|")[1].strip()) == algo]
        block = [f"From results/perf.md, {made[0].lower() + made[1:] if made else 'made by `make perf`.'} "
                 "That file says how each column is measured (CPU time in rounds that ran every algorithm in "
                 "turn; instructions and misses under callgrind).", "", header, rule, *own]
        readme = os.path.join(algorithms_dir, algo, "README.md")
        if update_readme(readme, "\n".join(block)):
            print(f"perf: wrote {readme}")
        else:
            print(f"perf: {readme} has no '{README_BEGIN}' ... '{README_END}' pair; not written", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--umvr", default=os.environ.get("UMVR", "build/bin/umvr"))
    ap.add_argument("--datasets", nargs="+", default=["blunt", "spx"])
    ap.add_argument("--algorithms", nargs="+", default=ALGORITHMS)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--callgrind-size", type=int, default=0, help="image side under callgrind (default: --size)")
    ap.add_argument("--repeat", type=int, default=3, help="frames per timed run")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of timed runs, every algorithm once in each")
    ap.add_argument("--integrator", default="psi1024")
    ap.add_argument("--out", default="results/perf.md")
    ap.add_argument("--algorithms-dir", default=str(Path(__file__).resolve().parents[2] / "algorithms"),
                    help="where each algorithm's README.md gets its rows")
    ap.add_argument("--readmes-only", action="store_true",
                    help="measure nothing: write each README's rows from the existing --out")
    a = ap.parse_args()
    if a.readmes_only:
        write_readmes(a.out, a.algorithms_dir)
        return
    cgSize = a.callgrind_size or a.size
    if a.size < 1 or cgSize < 1:
        fail(f"--size {a.size} / --callgrind-size {cgSize}: must be positive")
    if a.rounds < 1 or a.repeat < 1:
        fail(f"--rounds {a.rounds} / --repeat {a.repeat}: must be positive")
    if not os.access(a.umvr, os.X_OK):
        fail(f"{a.umvr}: no umvr executable (run `make build`)")
    for d in a.datasets:
        if not os.path.exists(f"datasets/data/{d}.vtk"):
            fail(f"datasets/data/{d}.vtk missing (run `make datasets`)")
    scenes = {}
    for d in a.datasets:
        scenes[d] = ["--mesh", f"datasets/data/{d}.vtk", "--dataset", d, "--integrator", a.integrator, "--threads", "1"]
        if os.path.exists(f"datasets/tf/{d}.tf"):
            scenes[d] += ["--tf", f"datasets/tf/{d}.tf"]
    timed, cpu, context = {}, None, None
    with tempfile.TemporaryDirectory() as tmp:
        for d, r, algo in schedule(a.datasets, a.algorithms, a.rounds):
            if algo == a.algorithms[0]:  # a round starts: every run of it on the CPU found fastest now
                cpu = fastest_cpu(probe_cpus(a)) if shutil.which("taskset") else None
            print(f"perf: {algo} on {d} at {a.size}^2, round {r + 1} of {a.rounds}"
                  f"{'' if cpu is None else f' (CPU {cpu})'}", flush=True)
            j = run(a.umvr, ["--algorithm", algo, *scenes[d], "--size", f"{a.size}x{a.size}", "--repeat",
                             str(a.repeat), "--counters", "none"], f"{tmp}/t.json", cpu)
            timed.setdefault((d, algo), []).append(j)
            context = context or j["context"]
        rows = []
        for d in a.datasets:
            cpuSeconds = {al: [j["renderCpuSeconds"]["median"] for j in timed[(d, al)]] for al in a.algorithms}
            summary = summarize(cpuSeconds, a.algorithms[0])
            for algo in a.algorithms:
                print(f"perf: {algo} on {d} under callgrind at {cgSize}^2", flush=True)
                counted = run(a.umvr, ["--algorithm", algo, *scenes[d], "--size", f"{cgSize}x{cgSize}", "--repeat", "1",
                                       "--counters", "cachegrind"], f"{tmp}/c.json")
                first = timed[(d, algo)][0]
                steps, cgSteps = first["frame"]["cellSteps"], counted["frame"]["cellSteps"]
                if steps == 0 or cgSteps == 0 or (cgSize == a.size and cgSteps != steps):
                    fail(f"{algo} on {d}: cell steps {steps} and {cgSteps} (timed, counted)")
                ev = counted["simulatedCache"]["events"]
                wall = statistics.median(j["renderSeconds"]["median"] for j in timed[(d, algo)])
                rows.append((algo, first["displayName"], d, steps, *summary[algo], wall, cgSteps, ev["Ir"],
                             ev.get("D1mr", 0) + ev.get("D1mw", 0), ev.get("DLmr", 0) + ev.get("DLmw", 0),
                             ev.get("Bcm")))
    c = context
    lines = [
        "# Per-step cost of every renderer (issue 11)", "",
        f"One thread, `{a.integrator}`, {a.size}x{a.size}, the datasets' default views and transfer functions. "
        f"CPU time: process CPU time around the render, median of {a.repeat} frames per run and over {a.rounds} "
        f"rounds that each ran every algorithm once, pinned to the CPU `umvr cpus` found fastest at the round's "
        f"start; × {rows[0][1] if rows else 'the first'}: the median of the rounds' own ratios (the host's speed "
        "drifts between minutes; within a round the algorithms share them). Instructions and simulated "
        "D1/LL misses (reads + writes; cache model in harness/cachegrind.cpp) and mispredicted conditional "
        "branches (valgrind's simple predictor, a proxy for the CPU's): the render alone under callgrind "
        f"(`umvr run --counters cachegrind`) at {cgSize}x{cgSize}"
        f"{' of the same view (the full size takes too long under callgrind), per step of that image' if cgSize != a.size else ''}"
        ", stable under load. Wall time is listed but is only meaningful on a quiet machine.", "",
        f"Made by `make perf{'' if a.size == 512 else ' PERF_SIZE=' + str(a.size)}"
        f"{'' if cgSize == a.size else ' PERF_CALLGRIND_SIZE=' + str(cgSize)}` at git {c['gitSha']}, "
        f"{c.get('build', 'portable')} build, {c['compiler']}, flags `{c['flags']}`, CPU {c['cpu']} "
        f"({c['hardwareThreads']} hardware threads), host {c['host']}.", "",
        f"| algorithm | dataset | cell steps | CPU ns/step | render CPU s | × {rows[0][1] if rows else 'first'} (CPU) "
        "| render wall s | callgrind steps | instructions/step | D1 misses/step | LL misses/step "
        "| mispredicts/step |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for algo, name, d, steps, cpu, ratio, wall, cgSteps, ir, d1, ll, bcm in rows:
        lines.append(f"| {name} | {d} | {steps} | {1e9 * cpu / steps:.1f} | {cpu:.3f} | {ratio:.2f} | {wall:.3f} "
                     f"| {cgSteps} | {ir / cgSteps:.0f} | {d1 / cgSteps:.2f} | {ll / cgSteps:.3f} "
                     f"| {'—' if bcm is None else f'{bcm / cgSteps:.2f}'} |")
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
    write_readmes(a.out, a.algorithms_dir)


if __name__ == "__main__":
    main()
