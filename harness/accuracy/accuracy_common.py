"""Shared pieces of the accuracy reports (make check-images, speed-vs-error, robustness).

Everything goes through the umvr CLI: `umvr render` makes the images (with --stats JSON for
timings and frame statistics), `umvr diff --json` compares them. Algorithms are the ones the
binary registers (read from `umvr render --help`); datasets come from datasets/manifest.json
and datasets/data/ when the datasets part has built them, and the built-in default scene is
always there. Anything missing is skipped with a note that the report prints, never silently.
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parents[2]


def repo_relative(value, root=SOURCE_DIR):
    """The result with paths inside the source tree written relative to it: committed results
    name no folder of the machine that made them."""
    prefix = str(root).rstrip("/") + "/"
    if isinstance(value, str):
        return value.replace(prefix, "")
    if isinstance(value, list):
        return [repo_relative(v, root) for v in value]
    if isinstance(value, dict):
        return {k: repo_relative(v, root) for k, v in value.items()}
    return value


class AccuracyError(Exception):
    """A problem the user can fix (missing binary, input, dataset); printed as one line."""


def fail(message):
    print(f"{Path(sys.argv[0]).name}: error: {message}", file=sys.stderr)
    sys.exit(1)


def umvr_binary(given=None):
    candidates = [given] if given else [os.environ.get("UMVR"), str(SOURCE_DIR / "build" / "bin" / "umvr")]
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return str(Path(c).resolve())
    raise AccuracyError(f"umvr binary missing (looked at {', '.join(c for c in candidates if c)}); run `make build`")


def registered_algorithms(umvr):
    """Registry keys in table order, 'reference' first (parsed from `umvr render --help`)."""
    out = subprocess.run([umvr, "render", "--help"], capture_output=True, text=True, timeout=60).stdout
    m = re.search(r"Algorithm:\s*([a-z0-9_, ]+)", out)
    if not m:
        raise AccuracyError("cannot read the algorithm list from `umvr render --help`")
    return [a.strip() for a in m.group(1).split(",") if a.strip()]


@dataclass
class Dataset:
    name: str
    args: list            # umvr render scene arguments (--mesh ... --tf ...)
    note: str = ""        # e.g. "stand-in", "raw SPX (not subdivided)"
    tets: int = 0         # cells, when known (for choosing a smaller reference size)


@dataclass
class Notes:
    """Skips and substitutions, printed and written into the report."""
    lines: list = field(default_factory=list)

    def add(self, text):
        if text in self.lines:  # the same skip met again (another dataset) is said once
            return
        print(f"note: {text}", file=sys.stderr)
        self.lines.append(text)


def _manifest_entries(manifest):
    entries = manifest.get("datasets", manifest) if isinstance(manifest, dict) else manifest
    if isinstance(entries, dict):
        out = []
        for k, v in entries.items():
            if isinstance(v, dict):
                v = dict(v)
                v.setdefault("name", k)
                out.append(v)
        return out
    return [e for e in entries if isinstance(e, dict)] if isinstance(entries, list) else []


def _resolve(p, base):
    """A path from a manifest or scene file: absolute, builtin:, or relative to `base`, the
    repository root or datasets/data (the first that exists)."""
    p = str(p)
    if p.startswith("builtin:") or Path(p).is_absolute():
        return p
    for b in (base, SOURCE_DIR, SOURCE_DIR / "datasets" / "data"):
        if (Path(b) / p).exists():
            return str(Path(b) / p)
    return str(Path(base) / p)


def _is_preset(tf):
    return "/" not in tf and "." not in tf  # as the harness decides (matrix_config.cpp)


def _args_from_entry(entry, base):
    """Render arguments of a manifest or scene.json entry: an explicit argument list when the
    entry has one ("renderArgs"/"args": list, or a dict of option -> value), else built from
    the usual fields (mesh/q/scalar/split/tf/tfRange/view). File arguments are resolved."""
    for key in ("renderArgs", "render_args", "args", "umvrArgs"):
        v = entry.get(key)
        if isinstance(v, str):
            v = v.split()
        if isinstance(v, dict):
            out = []
            for k, val in v.items():
                flag = k if k.startswith("--") else "--" + k
                if isinstance(val, bool):
                    if val:
                        out.append(flag)
                    continue
                if isinstance(val, (list, tuple)):
                    val = ",".join(str(x) for x in val)
                out += [flag, str(val)]
            v = out
        if isinstance(v, list):
            v = [str(x) for x in v]
            for i in range(1, len(v)):
                if v[i - 1] in ("--mesh", "--q") or (v[i - 1] == "--tf" and not _is_preset(v[i])):
                    v[i] = _resolve(v[i], base)
            return v
    mesh = entry.get("mesh") or entry.get("output") or entry.get("file") or entry.get("path")
    if isinstance(mesh, dict):
        mesh = mesh.get("path") or mesh.get("file")
    if not mesh:
        return None
    args = ["--mesh", _resolve(mesh, base)]
    if entry.get("q"):
        args += ["--q", _resolve(entry["q"], base)]
    for k in ("scalar", "split", "tf", "dir", "up", "center", "width"):
        v = entry.get(k)
        if isinstance(v, (list, tuple)):
            v = ",".join(str(x) for x in v)
        if isinstance(v, (str, int, float)) and v != "":
            if k == "tf" and not _is_preset(str(v)):
                v = _resolve(v, base)
            args += ["--" + k, str(v)]
    r = entry.get("tfRange", entry.get("tf_range"))
    if isinstance(r, (list, tuple)) and len(r) == 2:
        args += ["--tf-range", f"{r[0]!r},{r[1]!r}"]
    elif isinstance(r, str) and r:
        args += ["--tf-range", r]
    view = entry.get("view")
    if isinstance(view, dict):
        for k in ("dir", "up", "center", "width"):
            if k in view:
                v = view[k]
                args += ["--" + k, ",".join(str(x) for x in v) if isinstance(v, (list, tuple)) else str(v)]
    return args


def discover_datasets(umvr, notes, wanted=None):
    """The built-in default scene, then every dataset that `make datasets` built: the entries
    of datasets/data/index.json (file, stand-in flag) with the view and transfer function of
    the same-named datasets/manifest.json entry; without an index, each manifest entry whose
    datasets/data/<name>.vtk (or <name>-standin.vtk) exists. `wanted`: names to keep."""
    found = [Dataset("default", ["--mesh", "builtin:default"], "built-in default scene (24^3 5-tet grid, tunnel, cavity)", 63360)]
    data = SOURCE_DIR / "datasets" / "data"
    manifest_path = SOURCE_DIR / "datasets" / "manifest.json"
    entries = {}
    if manifest_path.exists():
        try:
            entries = {str(e.get("name")): e for e in _manifest_entries(json.loads(manifest_path.read_text()))}
        except json.JSONDecodeError as e:
            raise AccuracyError(f"{manifest_path}: malformed JSON: {e}")
    index = {}
    if (data / "index.json").exists():
        try:
            index = json.loads((data / "index.json").read_text())
        except json.JSONDecodeError as e:
            raise AccuracyError(f"{data / 'index.json'}: malformed JSON: {e}")
    if not entries and not index:
        notes.add("datasets/manifest.json and datasets/data/index.json missing (run `make datasets`): using the "
                  "built-in default scene and the raw files where present")
    names = list(index) + [n for n in entries if n not in index]
    not_built = []
    for name in names:
        entry = entries.get(name, {})
        built = index.get(name) if isinstance(index.get(name), dict) else None
        mesh = None
        if built and built.get("file") and (data / built["file"]).exists():
            mesh = str(data / built["file"])
        else:
            for stem in (name, name + "-standin"):
                for ext in (".vtk", ".off"):
                    if (data / (stem + ext)).exists() and not mesh:
                        mesh = str(data / (stem + ext))
        if not mesh:
            not_built.append(name)
            continue
        args = _args_from_entry({k: v for k, v in entry.items() if k not in ("mesh", "file", "output", "path", "q",
                                                                              "split", "scalar")}
                                | {"mesh": mesh}, SOURCE_DIR / "datasets")
        if "--tf" in args and not _is_preset(args[args.index("--tf") + 1]) and not Path(args[args.index("--tf") + 1]).exists():
            i = args.index("--tf")
            notes.add(f"dataset {name}: transfer function {args[i + 1]} missing; the `default` preset is used")
            del args[i:i + 2]
        standin = bool((built or {}).get("standin")) or mesh.endswith("-standin.vtk") or "standin" in name
        label = (built or {}).get("label", name)
        note = f"generated stand-in ({label})" if standin else ""
        cells = int((built or {}).get("cells") or 0)
        found.append(Dataset(name, args, note, cells))
    # Raw files read directly when `make datasets` has not built the dataset: the loader does
    # the same PLOT3D 5-tet split; SPX is the small original (not the paper's subdivided one).
    raw = _raw_dir()
    have = {d.name for d in found}
    if raw:
        for name, args, note in (
                ("blunt", ["--mesh", str(raw / "blunt/bluntfinxyz.bin"), "--q", str(raw / "blunt/bluntfinq.bin"),
                           "--scalar", "density"], "raw PLOT3D files read directly (5 tets per hex, density)"),
                ("post", ["--mesh", str(raw / "post/postxyz.bin"), "--q", str(raw / "post/postq.bin"),
                          "--scalar", "velocity"], "raw PLOT3D files read directly (5 tets per hex, velocity)"),
                ("spx-original", ["--mesh", str(raw / "spx/spx.off")],
                 "raw spx.off (12,936 tets), NOT the paper's twice-subdivided SPX")):
            base = name.split("-")[0]
            if base in have or name in have or not Path(args[1]).exists():
                continue
            notes.add(f"dataset {name}: not built by `make datasets`; using {note}")
            found.append(Dataset(name, args, note))
            if base in not_built:
                not_built.remove(base)
    for name in not_built:
        notes.add(f"dataset {name}: not built in datasets/data/ (run `make datasets`); skipped")
    if wanted:
        keep = sorted((d for d in found if d.name in wanted), key=lambda d: wanted.index(d.name))
        for w in wanted:
            if w not in [d.name for d in found]:
                notes.add(f"dataset {w}: requested but not available; skipped")
        found = keep
    return found


def _raw_dir():
    for d in (os.environ.get("UMVR_DATA_DIR"), SOURCE_DIR.parent / "shared" / "datasets" / "raw"):
        if d and Path(d).is_dir():
            return Path(d)
    return None


@dataclass
class RenderResult:
    ok: bool
    status: str           # "ok", "rejected: ...", "crash (signal N)", "error (exit N)", "hang (> T s)"
    seconds: float        # wall time of the process
    stats: dict           # --stats JSON, {} when none
    stderr: str


def render(umvr, algorithm, scene_args, size, out, stats_path=None, integrator="exact", options=(), threads=1,
           timeout=None, extra=(), cwd=None):
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    size_arg = size if isinstance(size, str) else f"{size}x{size}"
    cmd = [umvr, "render", "--algorithm", algorithm, *scene_args, "--size", size_arg,
           "--integrator", integrator, "--threads", str(threads), "--out", str(out), *extra]
    for o in options:
        cmd += ["--option", o]
    if stats_path:
        cmd += ["--stats", str(stats_path)]
    t0 = time.monotonic()
    returncode, err, _ = _run_group(cmd, timeout, cwd)
    seconds = time.monotonic() - t0
    if returncode is None:
        return RenderResult(False, f"hang (> {timeout:g} s)", seconds, {}, err)
    if returncode < 0:
        return RenderResult(False, f"crash ({signal.Signals(-returncode).name})", seconds, {}, err)
    if returncode == 2:
        msg = err.splitlines()[-1] if err else "rejected"
        return RenderResult(False, "rejected: " + msg.removeprefix("umvr: "), seconds, {}, err)
    if returncode != 0:
        return RenderResult(False, f"error (exit {returncode})", seconds, {}, err)
    stats = {}
    if stats_path:
        try:
            stats = json.loads(Path(stats_path).read_text())
        except (OSError, json.JSONDecodeError) as e:
            return RenderResult(False, f"error (unreadable --stats: {e})", seconds, {}, err)
        # The stats name the mesh and transfer function as given; results/ keeps them relative.
        relative = repo_relative(stats)
        if relative != stats:
            stats = relative
            write_atomic(stats_path, json.dumps(stats, indent=2) + "\n")
    return RenderResult(True, "ok", seconds, stats, err)


def has_run_command(umvr):
    """Whether this build has the harness's `umvr run` (repeated frames, median kept)."""
    p = subprocess.run([umvr, "run", "--help"], capture_output=True, text=True, timeout=60)
    return p.returncode == 0 and "--repeat" in p.stdout and "--image" in p.stdout


def folds(umvr, scene_args, size, a, b, threshold=1e-6):
    """`umvr folds`: the mesh's folded faces, the pixels of this view over their cells, and how
    many pixels where images a and b differ by more than threshold lie there."""
    cmd = [umvr, "folds", *scene_args, "--size", f"{size}x{size}", "--diff", str(a), str(b),
           "--threshold", repr(threshold), "--json"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        raise AccuracyError(f"umvr folds on {a} {b}: {p.stderr.strip()}")
    j = json.loads(p.stdout)
    over = j["diff"]["over"][0]
    return {"foldedFaces": j["foldedFaces"], "foldedFaceCells": j["foldedFaceCells"],
            "footprintPixels": j["footprintPixels"], "pixels": over["pixels"], "underFolds": over["underFolds"]}


def measure(umvr, algorithm, dataset, scene_args, size, image, result, integrator, options, repeat, timeout):
    """One measured configuration through `umvr run` (one process: prepare once, render
    `repeat` frames, median and min kept); returns (RenderResult, median, min)."""
    Path(image).parent.mkdir(parents=True, exist_ok=True)
    cmd = [umvr, "run", "--algorithm", algorithm, "--dataset", dataset, *scene_args, "--size", f"{size}x{size}",
           "--integrator", integrator, "--threads", "1", "--repeat", str(repeat), "--counters", "none",
           "--out", str(result), "--image", str(image)]
    for o in options:
        cmd += ["--option", o]
    t0 = time.monotonic()
    returncode, err, peak_rss = _run_group(cmd, timeout)
    if returncode is None:
        return RenderResult(False, f"hang (> {timeout:g} s)", time.monotonic() - t0, {}, err), None, None
    if returncode != 0:
        status = (f"crash ({signal.Signals(-returncode).name})" if returncode < 0 else
                  "rejected: " + (err.splitlines()[-1] if err else "").removeprefix("umvr: ") if returncode == 2
                  else f"error (exit {returncode})")
        return RenderResult(False, status, time.monotonic() - t0, {}, err), None, None
    try:
        j = json.loads(Path(result).read_text())
        j["rss"] = {"peakBytes": peak_rss, "source": "wait4 ru_maxrss of the umvr run process (max over it and "
                    "the children it waited for)"}
        rs = j["renderSeconds"]
        return RenderResult(True, "ok", time.monotonic() - t0, j, err), float(rs["median"]), float(rs["min"])
    except (OSError, json.JSONDecodeError, KeyError, TypeError) as e:
        return RenderResult(False, f"error (unreadable umvr run result: {e})", time.monotonic() - t0, {}, err), None, None


def _kill_group(p):
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _run_group(cmd, timeout, cwd=None):
    """Run cmd in a process group of its own; (exit status, or None when it ran past timeout,
    stderr, peak RSS bytes from wait4). On a timeout, when this script is interrupted, and once
    cmd has ended, the whole group is killed, as the matrix does (harness/child_process.cpp): a
    peer renderer runs under xvfb-run, whose children outlived a killed `umvr run` and kept
    a CPU busy under the next runs (VTK's ZSweep at Post 1024², 40 minutes)."""
    with tempfile.TemporaryFile() as errf:
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=errf, cwd=cwd, start_new_session=True)
        timer = threading.Timer(timeout, _kill_group, (p,)) if timeout else None
        try:
            if timer:
                timer.start()
            _, status, usage = os.wait4(p.pid, 0)
        except BaseException:
            _kill_group(p)
            p.wait()
            raise
        finally:
            timed_out = bool(timer) and not timer.is_alive()
            if timer:
                timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        _kill_group(p)  # whatever of its group is left
        errf.seek(0)
        err = errf.read().decode(errors="replace").strip()
    return (None if timed_out else p.returncode), err, usage.ru_maxrss * 1024


def diff(umvr, a, b, thresholds=(1e-3, 1e-6), heatmap=None):
    cmd = [umvr, "diff", str(a), str(b), "--json"]
    for t in thresholds:
        cmd += ["--threshold", repr(t)]
    if heatmap:
        Path(heatmap).parent.mkdir(parents=True, exist_ok=True)
        cmd += ["--heatmap", str(heatmap)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    # idiff-style status: 0 equal, 1 within --warn, 2 beyond --fail; the statistics are on
    # stdout in every case, and only an error leaves stdout empty.
    if p.returncode not in (0, 1, 2) or not p.stdout.strip():
        raise AccuracyError(f"umvr diff {a} {b}: {p.stderr.strip()}")
    d = json.loads(p.stdout)
    d["overBy"] = {o["threshold"]: o["pixels"] for o in d["over"]}
    if d["maxAbs"] is None:
        d["maxAbs"] = float("inf")
    return d


def to_png(exr, png):
    """A viewable 8-bit straight-alpha copy of a float image (oiiotool, from openimageio-tools)."""
    tool = shutil.which("oiiotool")
    if not tool:
        return False
    # --nosoftwareattrib: no ImageHistory, which would carry this command line (machine paths) into the PNG.
    p = subprocess.run([tool, "--nosoftwareattrib", str(exr), "--unpremult", "-d", "uint8", "-o", str(png)],
                       capture_output=True, text=True)
    return p.returncode == 0


def supports_option(umvr, algorithm, option):
    """Whether `algorithm` accepts `--option option` (tried on a tiny built-in mesh)."""
    tmp = Path(os.environ.get("TMPDIR", "/tmp")) / f"umvr-probe-{os.getpid()}-{algorithm}.exr"
    p = subprocess.run([umvr, "render", "--algorithm", algorithm, "--mesh", "builtin:cube-2-tet5", "--size", "4x4",
                        "--option", option, "--out", str(tmp)], capture_output=True, text=True, timeout=120)
    tmp.unlink(missing_ok=True)
    return p.returncode == 0, p.stderr.strip()


def fmt(x, digits=3):
    if x is None:
        return "–"
    if isinstance(x, str):
        return x
    if x == 0:
        return "0"
    if x == float("inf"):
        return "inf"
    return f"{x:.{digits}g}" if abs(x) >= 1e-3 and abs(x) < 1e4 else f"{x:.{digits - 1}e}"


def write_atomic(path, text):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".tmp-{os.getpid()}-{path.name}")
    tmp.write_text(text)
    tmp.replace(path)


def context_line(umvr):
    sha = subprocess.run([umvr, "--version"], capture_output=True, text=True).stdout.strip()
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{sha}; CPU {cpu}; {os.cpu_count()} cores; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
