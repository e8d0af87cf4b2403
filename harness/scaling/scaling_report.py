#!/usr/bin/python3
"""results/scaling.md: render time and speedup against threads (1, 2, ... up to the cores
present) and against MPI ranks (1 thread each), per algorithm, on the Blunt Fin and SPX at
1024^2, with the machine named. Each measurement is one `umvr run` of --frames frames (3; under
`mpirun -np R` for R ranks) kept as JSON in
results/scaling/raw/<dataset>/<algorithm>/t<T>-r<R>-c<K>.json. The configurations of one
algorithm are run in turn, --repeat cycles of them (3), so that a machine whose speed drifts (a
shared VM host) slows them alike; a rerun skips what is there (--force measures again). Run by
`make scaling` (mk/perf.mk); `make scaling THREADS="1 2 4 8" RANKS="1 2 4"` extends the
table on a bigger machine (a different machine writes under its own host name).

Before each algorithm's cycle, `umvr cpus` times a fixed probe on every CPU alone and on all
at once: the 1-thread, 1-rank run is pinned to the CPU the probe found fastest (as the
matrix's cells are), and the probe's own speedup on all CPUs over the fastest alone is the
machine's ceiling, given beside the renderers' (a virtual CPU the host serves slowly, or two
that slow each other, cap every renderer alike).

Speedup is the median over the cycles of the render wall time of 1 thread and 1 rank over
that of the configuration in the same cycle; the seconds shown are the medians over cycles. Peak heap is given at 1 thread and at the most threads run: the
difference is the per-thread structures of each algorithm (README.md of each says which), and
it can be negative, where threads cut the frame into pieces whose structures are smaller than
the whole frame's (ZSweep's bands hold the pixel lists of their own rows)."""
import argparse
import json
import os
import platform
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ALGORITHMS = ["vfray", "bunyk", "meray", "emeray", "zsweep"]
DISPLAY = {"vfray": "VF-Ray", "bunyk": "Bunyk", "meray": "ME-Ray", "emeray": "EME-Ray", "zsweep": "ZSweep"}


def fail(msg):
    print(f"scaling: {msg}", file=sys.stderr)
    sys.exit(1)


def mpirun_prefix(mpirun, ranks):
    env = {}
    if os.geteuid() == 0:  # Open MPI refuses root unless told
        env = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
    # Idle ranks yield the core instead of polling: on a machine with as many cores as ranks, a
    # polling rank would take time from the one still rendering.
    return [mpirun, "-np", str(ranks), "--oversubscribe", "--bind-to", "none", "--mca", "mpi_yield_when_idle", "1"], env


def probe_cpus(a):
    """`umvr cpus --json`: each CPU's probe time alone and all together, and the ceiling."""
    proc = subprocess.run([a.umvr, "cpus", "--json"], capture_output=True, text=True)
    if proc.returncode != 0:
        fail(f"`umvr cpus --json` failed ({proc.returncode}): {proc.stderr.strip()[-600:]}")
    return json.loads(proc.stdout)


def fastest_cpu(probe):
    timed = [(s, c) for s, c in zip(probe["aloneSeconds"], probe["cpus"]) if s > 0]
    return min(timed)[1] if len(timed) > 1 else None


def measured(path, frames):
    """Whether `path` holds a result of `frames` frames per run: a rerun with another --frames
    (or over a partial or unreadable file) measures again."""
    try:
        return json.loads(Path(path).read_text()).get("parameters", {}).get("repeat") == frames
    except (OSError, ValueError, AttributeError):
        return False


def measure(a, dataset, algorithm, threads, ranks, out, probe):
    scene = ["--mesh", dataset, "--dataset", dataset, "--size", f"{a.size}x{a.size}", "--integrator", a.integrator]
    cmd = [a.umvr, "run", "--algorithm", algorithm, *scene, "--threads", str(threads), "--repeat", str(a.frames)]
    env = dict(os.environ)
    pinned = fastest_cpu(probe) if threads == 1 and ranks == 1 and shutil.which("taskset") else None
    if ranks > 1:
        prefix, extra = mpirun_prefix(a.mpirun, ranks)
        cmd = prefix + cmd
        env.update(extra)
    elif pinned is not None:
        cmd = ["taskset", "-c", str(pinned)] + cmd
    with tempfile.TemporaryDirectory() as tmp:
        result = Path(tmp) / "r.json"
        proc = subprocess.run(cmd + ["--out", str(result)], capture_output=True, text=True, env=env)
        if proc.returncode != 0:
            fail(f"`{' '.join(cmd)}` failed ({proc.returncode}): {proc.stderr.strip()[-600:]}")
        j = json.loads(result.read_text())
    j["scalingCommand"] = " ".join(cmd[cmd.index(a.umvr):]).replace(a.umvr, "umvr")
    j["ranksRequested"] = ranks
    j["cpuProbe"] = probe
    j["pinnedCpu"] = pinned
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp_out = out.with_suffix(".tmp")
    tmp_out.write_text(repo_relative(json.dumps(j, indent=2)) + "\n")
    tmp_out.replace(out)
    return j


SOURCE_DIR = Path(__file__).resolve().parents[2]


def repo_relative(text):
    """Paths inside the source tree (a dataset resolved by name) written relative to it: the
    results are committed, and a user's clone lives elsewhere."""
    return text.replace(str(SOURCE_DIR) + "/", "")


def fmt_s(x):
    return f"{x:.3f}" if x < 10 else f"{x:.2f}"


def speedup(base, run):
    """The median over the cycles of base's time over run's in the same cycle: a cycle's runs
    are seconds apart, so the host's drift between cycles (up to 1.4x for one configuration
    here) cancels."""
    common = sorted(set(base["cycleSeconds"]) & set(run["cycleSeconds"]))
    if not common:  # no cycle ran both: the ratio of the medians
        return base["renderSeconds"]["median"] / run["renderSeconds"]["median"]
    return statistics.median(base["cycleSeconds"][c] / run["cycleSeconds"][c] for c in common)


def ceiling_row(runs, dataset, algorithms, thread_cols, rank_cols):
    """The probe's speedup on all CPUs (median and range over the probes of this dataset's
    runs), in the columns that use every CPU: as many threads, or ranks, as there are CPUs."""
    probes = {json.dumps(j["cpuProbe"], sort_keys=True): j["cpuProbe"] for (d, al, _, _), j in runs.items()
              if d == dataset and al in algorithms and j.get("cpuProbe")}
    if not probes:
        return []
    ceilings = sorted(p["ceiling"] for p in probes.values())
    ncpu = len(next(iter(probes.values()))["cpus"])
    text = f"{statistics.median(ceilings):.2f}x ({ceilings[0]:.2f}-{ceilings[-1]:.2f})"
    cells = ["machine (probe)"] + ["-"] * len(thread_cols) + ["-"] * len(rank_cols) + ["-"]
    for k, n in enumerate(thread_cols + rank_cols):
        if n == ncpu:
            cells[1 + k] = text
    return ["| " + " | ".join(cells) + " |"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--umvr", default=os.environ.get("UMVR", "build/bin/umvr"))
    ap.add_argument("--mpirun", default=shutil.which("mpirun") or "")
    ap.add_argument("--datasets", nargs="+", default=["blunt", "spx"])
    ap.add_argument("--algorithms", nargs="+", default=ALGORITHMS)
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--threads", nargs="+", type=int, default=list(range(1, (os.cpu_count() or 1) + 1)))
    ap.add_argument("--ranks", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--repeat", type=int, default=3, help="cycles of every configuration")
    ap.add_argument("--frames", type=int, default=3,
                    help="frames per run, the median one kept: a process's first frame also pays one-time costs "
                         "(fresh pages of per-frame structures, MPI's first messages) that no thread count shares")
    ap.add_argument("--integrator", default="psi1024")
    ap.add_argument("--results", default="results/scaling")
    ap.add_argument("--out", default="results/scaling.md")
    ap.add_argument("--force", action="store_true", help="measure again what is already there")
    ap.add_argument("--report-only", action="store_true", help="write the report from what is there")
    a = ap.parse_args()
    if not os.access(a.umvr, os.X_OK):
        fail(f"{a.umvr}: no umvr executable (run `make build`)")
    if any(r > 1 for r in a.ranks) and not a.mpirun:
        fail("mpirun not found (install openmpi-bin, or pass --ranks 1)")
    if 1 not in a.threads:
        fail("--threads must include 1 (the baseline of every speedup)")
    if a.repeat < 1 or a.frames < 1:
        fail(f"--repeat {a.repeat} / --frames {a.frames}: must be positive")
    host = socket.gethostname() or "host"
    raw = Path(a.results) / "raw"
    configs = [(t, 1) for t in a.threads] + [(1, r) for r in a.ranks if r > 1]
    def path(d, al, t, r, c):
        return raw / d / al / f"t{t}-r{r}-c{c}.json"

    if not a.report_only:
        todo = [(d, al, t, r, c) for d in a.datasets for al in a.algorithms for c in range(1, a.repeat + 1)
                for t, r in configs if a.force or not measured(path(d, al, t, r, c), a.frames)]
        probe, probed_for = None, None
        for k, (d, al, t, r, c) in enumerate(todo, 1):
            if probed_for != (d, al, c):  # once per cycle of an algorithm, just before its runs
                probe, probed_for = probe_cpus(a), (d, al, c)
            print(f"scaling [{k}/{len(todo)}]: {al} on {d} at {a.size}^2, {t} thread(s) x {r} rank(s), cycle {c}"
                  f" (probe ceiling {probe['ceiling']:.2f}x)", flush=True)
            measure(a, d, al, t, r, path(d, al, t, r, c), probe)

    # One summary per configuration: the median over its cycles (the JSON of that cycle kept).
    runs, context = {}, None
    for d in a.datasets:
        for al in a.algorithms:
            for t, r in configs:
                by_cycle = {c: json.loads(p.read_text()) for c in range(1, a.repeat + 1)
                            if (p := path(d, al, t, r, c)).exists()}
                if by_cycle:
                    cycles = sorted(by_cycle.values(), key=lambda j: j["renderSeconds"]["median"])
                    j = dict(cycles[len(cycles) // 2])
                    j["cycleSeconds"] = {c: x["renderSeconds"]["median"] for c, x in by_cycle.items()}
                    runs[(d, al, t, r)] = j
                    context = context or j.get("context")
    if not runs:
        fail(f"no results under {raw}")
    ctx = context or {}
    loads = [j.get("context", {}).get("loadAverage1m") for j in runs.values()]
    loads = [x for x in loads if isinstance(x, (int, float)) and x >= 0]
    load_note = (f" Load average when the runs started: {min(loads):.2f} to {max(loads):.2f} "
                 f"(above {os.cpu_count()} the machine was shared and the times are noise)." if loads else "")
    lines = ["# Scaling: threads and MPI ranks", "",
             f"Written by `make scaling` (harness/scaling/scaling_report.py) from `{raw}/`. "
             f"Machine: {ctx.get('cpu', platform.processor() or 'unknown')}, {os.cpu_count()} logical cores "
             f"(host `{ctx.get('host', host)}`); git {ctx.get('gitSha', '?')}, build {ctx.get('build', '?')}. "
             f"{a.size}^2, {a.integrator}, default views, median of {a.repeat} cycles of one run each, a run's time "
             f"its median of {a.frames} frames, the "
             "configurations of an algorithm run in turn (wall time of the render; "
             "with ranks, from their common start until rank 0 holds the assembled image). "
             "Each cell: seconds, median over the cycles (speedup over 1 thread, 1 rank: the median of "
             "the cycles' own ratios, so that the host's drift between cycles cancels). The 1-thread, 1-rank runs are pinned to the "
             "CPU `umvr cpus` found fastest just before; the others run unpinned. The paper's tables use one "
             "thread and one rank." + load_note,
             ""]
    thread_cols = [t for t in a.threads]
    rank_cols = [r for r in a.ranks if r > 1]
    for d in a.datasets:
        lines += [f"## {d}", ""]
        head = ["algorithm"] + [f"{t} thread{'s' if t > 1 else ''}" for t in thread_cols] + \
               [f"{r} ranks x 1 thread" for r in rank_cols] + \
               [f"peak heap, 1 -> {thread_cols[-1]} threads"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for al in a.algorithms:
            base = runs.get((d, al, 1, 1))
            if not base:
                continue
            cells = [DISPLAY.get(al, al)]
            for t, r in [(t, 1) for t in thread_cols] + [(1, r) for r in rank_cols]:
                j = runs.get((d, al, t, r))
                if not j:
                    cells.append("not run")
                    continue
                s = j["renderSeconds"]["median"]
                used = j.get("threads", t)
                note = f" ({used} used)" if used != t else ""
                cells.append(f"{fmt_s(s)} ({speedup(base, j):.2f}x){note}" if (t, r) != (1, 1) else fmt_s(s))
            most = runs.get((d, al, thread_cols[-1], 1))
            if most and thread_cols[-1] > 1:
                cells.append(f"{base['heap']['peakBytes'] / 1e6:.1f} -> {most['heap']['peakBytes'] / 1e6:.1f} MB")
            else:
                cells.append("-")
            lines.append("| " + " | ".join(cells) + " |")
        lines += ceiling_row(runs, d, a.algorithms, thread_cols, rank_cols)
        lines.append("")
    lines += ["The machine row is `umvr cpus`: a fixed probe (dependent reads over 2 MiB beside a "
              "floating-point chain, as a cell walk makes) run on every CPU at once against the fastest CPU "
              "alone, median (range) over the probes taken before the cycles. A renderer whose work stays "
              "the same when the frame is cut cannot beat it; one whose pieces' working sets shrink (ZSweep's "
              "bands, ME-Ray's per-thread face stores) can, through the caches.", ""]
    lines += ["Per-rank time and peak RSS of every ranked run are in its JSON (`ranks`). "
              "Memory per rank: each rank holds the whole mesh and its algorithm's structures for the "
              "pixels it renders (sort-first); see ARCHITECTURE.md §8 for what the design leaves for "
              "meshes bigger than one node.", ""]
    Path(a.out).write_text("\n".join(lines))
    print(f"scaling: wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
