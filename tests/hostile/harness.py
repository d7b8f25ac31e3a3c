"""Run crafted files through the ``quatkit`` CLI in subprocesses and judge how each ends.

A case module defines ``cases(folder) -> list[(name, argv, must_name)]``: it writes its
files into ``folder`` (a fresh directory inside a parent that also holds ``secret.bin``) and
returns, per case, the arguments after ``quatkit`` and the file (or argument) the error
message must name. :func:`run_case` runs one case in a fresh interpreter, and
:func:`run_batch` many (a forked child per case of one interpreter that imported quatkit
once, the way :func:`run_all` runs the corpus); each case

- records the path of every ``open`` audit event (``sys.addaudithook``),
- limits its address space (``RLIMIT_AS``, :data:`MEMORY_LIMIT`),
- calls ``quatkit.cli.main(argv)``,

under a wall-clock :data:`TIMEOUT`. :func:`judge` then requires: exit status 2; exactly one
stderr line, naming the file and a place in it; no traceback; no output file left behind;
no open of a path outside the case folder except the Python installation, the quatkit
package and a few system paths (:func:`allowed_roots`); and the secret's bytes nowhere in
stdout or stderr.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import sysconfig
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

#: Address-space limit of each case's process (bytes). numpy + quatkit start at ~0.3 GiB of
#: mappings; an OOM-prone read (``Frames: 100000000``) fails against this instead of
#: taking the machine's memory.
MEMORY_LIMIT = 1536 * 1024 * 1024

#: Longest error line accepted: messages quote at most a short piece of what they found
#: (a 1 MB token must not become a 1 MB line). The longest line in the corpus today is ~1000
#: characters: a glTF accessor message that quotes a 400-digit count in full.
MAX_LINE = 2000

#: Seconds a case may take (start-up and import included, ~0.5 s of it).
TIMEOUT = 10.0

#: A unique byte pattern for ``secret.bin``; it must never appear in any output.
SECRET = b"QK-SECRET-7f3a9c2e-" + bytes(range(0x41, 0x5B)) + b"-do-not-leak"

_RUNNER = r"""
import json, os, resource, sys
report, limit, argv = sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3])
opened = []

def hook(event, args):
    if event == "open" and args and isinstance(args[0], (str, bytes, os.PathLike)):
        opened.append(os.fsdecode(args[0]))

resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
sys.addaudithook(hook)
code = 1
try:
    from quatkit.cli import main
    code = main(argv)
except SystemExit as exc:
    code = exc.code if isinstance(exc.code, int) else 1
finally:
    paths = list(opened)
    sys.stdout.flush()
    sys.stderr.flush()
    fd = os.open(report, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    os.write(fd, json.dumps(paths).encode())
    os.close(fd)
sys.exit(code)
"""


@dataclass
class Result:
    """What one case did."""

    name: str
    argv: list[str]
    must_name: str
    returncode: Optional[int]
    stdout: bytes
    stderr: bytes
    opened: list[str]
    seconds: float
    timed_out: bool = False
    problems: list[str] = field(default_factory=list)


#: The batch runner: imports quatkit (and what the readers import lazily) once, then forks
#: one child per case, so each case starts from the same fresh state without paying the
#: ~0.5-1 s interpreter start-up (220 cases: ~110 s -> a fraction of it). Each child sets
#: the memory limit, installs the audit hook, sends fds 1/2 to files and runs main(argv);
#: the parent kills a child that outlives TIMEOUT.
_BATCH_RUNNER = r"""
import json, os, resource, signal, sys, time, traceback
jobs = json.load(open(sys.argv[1]))
limit, timeout = int(sys.argv[2]), float(sys.argv[3])
import numpy
import quatkit.cli, quatkit.io, quatkit.io.bvh, quatkit.io.keyframes_csv
import quatkit.io.keyframes_json
try:
    import quatkit.io.gltf, pygltflib
except ImportError:
    pass
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot
except ImportError:
    pass
results = []
for job in jobs:
    sys.stdout.flush(); sys.stderr.flush()
    start = time.monotonic()
    pid = os.fork()
    if pid == 0:
        code = 1
        try:
            os.chdir(job["cwd"])
            for fd, path in ((1, job["out"]), (2, job["err"])):
                f = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                os.dup2(f, fd); os.close(f)
            opened = []
            def hook(event, args):
                if event == "open" and args and isinstance(args[0], (str, bytes, os.PathLike)):
                    opened.append(os.fsdecode(args[0]))
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            sys.addaudithook(hook)
            try:
                code = quatkit.cli.main(job["argv"])
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
            except BaseException:
                traceback.print_exc()
                code = 1
            paths = list(opened)
            sys.stdout.flush(); sys.stderr.flush()
            f = os.open(job["report"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
            os.write(f, json.dumps(paths).encode()); os.close(f)
        finally:
            os._exit(code if isinstance(code, int) else 1)
    timed_out, status = False, None
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() - start > timeout:
            os.kill(pid, signal.SIGKILL); os.waitpid(pid, 0); timed_out = True
            break
        time.sleep(0.002)
    code = None if timed_out else os.waitstatus_to_exitcode(status)
    results.append({"code": code, "timed_out": timed_out, "seconds": time.monotonic() - start})
print(json.dumps(results))
"""


def run_batch(jobs: list[tuple], workdir: Path, env: dict, tag: str) -> list[Result]:
    """Run ``jobs`` (``(name, argv, must_name, folder)``) through one fork server."""
    specs = []
    for k, (_, argv, _, folder) in enumerate(jobs):
        base = workdir / f"{tag}-{k}"
        specs.append(
            {
                "argv": argv,
                "cwd": str(folder),
                "out": f"{base}.out",
                "err": f"{base}.err",
                "report": f"{base}.opened.json",
            }
        )
    spec_file = workdir / f"{tag}-jobs.json"
    spec_file.write_text(json.dumps(specs))
    cmd = [sys.executable, "-c", _BATCH_RUNNER, str(spec_file), str(MEMORY_LIMIT), str(TIMEOUT)]
    proc = subprocess.run(
        cmd,
        capture_output=True,
        timeout=TIMEOUT * len(jobs) + 60,
        env=env,
        cwd=workdir,
        stdin=subprocess.DEVNULL,
    )
    lines = proc.stdout.decode().strip().splitlines()
    if proc.returncode != 0 or not lines:
        raise RuntimeError(f"batch runner failed: {proc.stderr.decode()[-2000:]}")
    summary = json.loads(lines[-1])
    out = []
    for (name, argv, must_name, _), spec, res in zip(jobs, specs, summary):

        def read(path, default=b""):
            try:
                return Path(path).read_bytes()
            except OSError:
                return default

        try:
            opened = json.loads(read(spec["report"], b"[]"))
        except ValueError:
            opened = []
        out.append(
            Result(
                name,
                argv,
                str(must_name),
                res["code"],
                read(spec["out"]),
                read(spec["err"]),
                opened,
                res["seconds"],
                res["timed_out"],
            )
        )
    return out


def allowed_roots(extra: tuple[str, ...] = ()) -> list[str]:
    """Paths a case may open outside its folder: the interpreter and its libraries, the venv,
    the quatkit package, matplotlib's font and config files, and /proc, /dev/null."""
    import quatkit

    roots = {
        sys.prefix,
        sys.base_prefix,
        sys.exec_prefix,
        os.path.dirname(os.path.dirname(quatkit.__file__)),
        os.path.dirname(quatkit.__file__),
        *(p for p in sysconfig.get_paths().values()),
        "/proc",
        "/dev/null",
        "/dev/urandom",
        "/usr/share/fonts",
        "/usr/share/matplotlib",
        "/etc/fonts",
        "/etc/localtime",
        "/usr/share/zoneinfo",
        *extra,
    }
    real = {os.path.realpath(r) for r in roots if r}
    return sorted(real | {r for r in roots if r})


def _inside(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip("/") + "/")


def _output_of(argv: list[str]) -> Optional[str]:
    for flag in ("-o", "--output"):
        if flag in argv[:-1]:
            return argv[argv.index(flag) + 1]
    return None


def run_case(
    name: str, argv: list[str], must_name, folder: Path, workdir: Path, env: dict
) -> Result:
    """Run one case in a fresh interpreter (see the module docstring)."""
    report = workdir / f"opened-{re.sub(r'[^A-Za-z0-9_.-]', '_', name)}.json"
    cmd = [sys.executable, "-c", _RUNNER, str(report), str(MEMORY_LIMIT), json.dumps(argv)]
    start = time.monotonic()
    try:
        proc = subprocess.run(
            cmd, capture_output=True, timeout=TIMEOUT, cwd=folder, env=env, stdin=subprocess.DEVNULL
        )
        code, out, err, timed_out = proc.returncode, proc.stdout, proc.stderr, False
    except subprocess.TimeoutExpired as exc:
        code, out, err, timed_out = None, exc.stdout or b"", exc.stderr or b"", True
    seconds = time.monotonic() - start
    try:
        opened = json.loads(report.read_text())
    except (OSError, ValueError):
        opened = []
    return Result(name, argv, str(must_name), code, out, err, opened, seconds, timed_out)


#: Words that say where in the file (or which setting) an error is about.
PLACE = re.compile(
    r"line \d+|column|accessor|bufferView|buffer|byteStride|byteOffset|byteLength|uri|"
    r"channel|sampler|animation|node|track|tracks\[|times|rotation|translation|scale|"
    r"frame|Frame|header|CHANNELS|joint|--[a-z-]+|no such file|directory|suffix|"
    r"file type|UTF-8|empty|JSON|nested|glTF|GLB|chunk|magic"
)


def judge(result: Result, folder: Path, before: set[str], allowed: list[str]) -> list[str]:
    """The rules a hostile case must keep; an empty list when it kept them all."""
    problems = []
    err = result.stderr.decode("utf-8", "replace")
    out = result.stdout.decode("utf-8", "replace")
    if result.timed_out:
        problems.append(f"did not finish within {TIMEOUT:g} s")
    elif result.returncode != 2:
        problems.append(f"exit status {result.returncode}, expected 2")
    lines = [ln for ln in err.splitlines() if ln.strip()]
    if "Traceback (most recent call last)" in err:
        problems.append("traceback on stderr")
    if len(lines) != 1:
        problems.append(f"{len(lines)} stderr lines, expected 1: {err[:300]!r}")
    elif len(lines[0]) > MAX_LINE:
        problems.append(f"the error line has {len(lines[0])} characters (at most {MAX_LINE})")
    elif "error:" not in lines[0]:
        problems.append(f"stderr line is not an error: {lines[0][:200]!r}")
    else:
        if result.must_name not in lines[0]:
            problems.append(f"error does not name {result.must_name!r}: {lines[0][:300]!r}")
        # A file path names no place by itself (its suffix would match); other names
        # (options like --fps) are places.
        rest = lines[0].split("error:", 1)[1]
        if os.sep in result.must_name:
            rest = rest.replace(result.must_name, "")
        if not PLACE.search(rest):
            problems.append(f"error names no place: {lines[0][:300]!r}")
    if SECRET in result.stdout or SECRET in result.stderr:
        problems.append("the secret's bytes appear in the output")
    if any(SECRET[:16] in s for s in (out.encode(), err.encode())):
        problems.append("part of the secret appears in the output")
    target = _output_of(result.argv)
    if target is not None:
        t = Path(target) if os.path.isabs(target) else folder / target
        if t.exists() and t.is_file() and str(t) not in before and t.parent == folder:
            problems.append(f"output file {t.name} left behind")
    root = str(folder.resolve())
    for p in result.opened:
        full = os.path.realpath(os.path.join(folder, p)) if not os.path.isabs(p) else p
        real = os.path.realpath(full)
        if _inside(full, root) and _inside(real, root):
            continue
        if any(_inside(full, a) or _inside(real, a) for a in allowed):
            continue
        problems.append(f"opened {p!r} outside the case folder")
        break
    return problems


def run_all(
    case_lists: list[tuple[Path, list[tuple[str, list[str], object]]]],
    workdir: Path,
    jobs: int = 2,
) -> list[Result]:
    """Run every case (two at a time) and judge it; ``case_lists`` pairs each folder with
    the cases written into it. Returns the results with ``problems`` filled in."""
    mpl = workdir / "mplconfig"
    mpl.mkdir(exist_ok=True)
    env = dict(os.environ)
    env.update(
        MPLCONFIGDIR=str(mpl),
        MPLBACKEND="Agg",
        OPENBLAS_NUM_THREADS="1",
        OMP_NUM_THREADS="1",
        PYTHONDONTWRITEBYTECODE="1",
    )
    env.pop("PYTHONSTARTUP", None)
    allowed = allowed_roots((str(mpl), str(workdir)))
    jobs_list = []
    for folder, cases in case_lists:
        before = {str(p) for p in folder.iterdir()}
        for name, argv, must_name in cases:
            jobs_list.append((folder, before, name, argv, must_name))

    # Two fork servers side by side (two shared cores), cases dealt out alternately.
    batches = [jobs_list[k::jobs] for k in range(jobs)]

    def one(k):
        batch = batches[k]
        results = run_batch([(j[2], j[3], j[4], j[0]) for j in batch], workdir, env, f"b{k}")
        for job, res in zip(batch, results):
            res.problems = judge(res, job[0], job[1], allowed)
        return results

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        parts = list(pool.map(one, range(jobs)))
    order = {id(j): i for i, j in enumerate(jobs_list)}
    results = [None] * len(jobs_list)
    for batch, part in zip(batches, parts):
        for job, res in zip(batch, part):
            results[order[id(job)]] = res
    for folder, _ in case_lists:
        before = {str(p) for f, b, *_ in jobs_list if f == folder for p in b}
        left = sorted(p.name for p in folder.iterdir() if str(p) not in before)
        if left:
            results[0].problems.append(f"files left in {folder.name} after the run: {left}")
    return results


def report(results: list[Result]) -> str:
    """A table of the failing cases (name, problems, stderr) for the assertion message."""
    rows = []
    for r in results:
        if r.problems:
            err = r.stderr.decode("utf-8", "replace").strip().splitlines()
            rows.append(f"- {r.name}: {'; '.join(r.problems)}\n    stderr: {err[-1:]}")
    return "\n".join(rows)
