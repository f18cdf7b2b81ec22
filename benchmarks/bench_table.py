"""Issue 12's table, the rows of the command line: start-up of ``tocert --help`` and ``tocert
validate``, and ``tocert compare`` of the shipped comparison cold and warm. Prints the table with
before / after / ratio; not part of the test run (the full test suite is timed separately).

Usage::

    python benchmarks/bench_table.py [--repeat 5] [--baseline-commit f3f22d5 | --baseline DIR]
                                     [--skip-compare] [--compare-repeat 3]

Start-up is the CPU time (user + system) of a fresh ``tocert`` process, minimum of ``--repeat``
runs. "before" is today's code path measured live when a baseline tree is given (``--baseline``: an
unpacked tree of an earlier tocert; ``--baseline-commit``: ``git archive`` of that commit into a
temporary folder), else the numbers measured on f3f22d5 (recorded below, with the load at the time).

``compare`` runs ``cases/comparison_ms1_a320.yaml`` in a temporary working folder (its own empty
caches, HTML and PDF): cold, nothing cached, both cases are simulated in full (sweeps included),
which is what every ``compare`` did before the result cache; warm, right after, the two cases are
read from the result cache (``<cache folder>/results/``), as after a ``tocert run`` of both (minimum of
``--compare-repeat`` runs). Wall-clock time, with
the process' CPU time next to it. The machine's load average is printed: on a shared machine,
read the numbers against it.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "a320_200.yaml"
COMPARISON = ROOT / "cases" / "comparison_ms1_a320.yaml"

#: measured on f3f22d5 with this script's method (min of 5, CPU user + sys; load average ≈ 3.4 on 2 cores)
RECORDED_BEFORE = {"help": 0.599, "validate": 1.682}
#: issue 12's targets
TARGETS = {"help": 0.1, "validate": 0.6, "compare_warm": 10.0}


@dataclass(frozen=True)
class Timing:
    wall: float
    cpu: float


def _run(args: list[str], tree: Path, cwd: Path | None = None, check: bool = True) -> Timing:
    """Wall and CPU time (user + system of the child) of ``python -m tocert.cli *args`` with the
    package of ``tree`` (first on the path; the working folder, first of all with ``-m``, is
    ``cwd`` or else ``tree`` itself)."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    env.pop("TOCERT_NO_CACHE", None)
    env["TOCERT_CACHE_DIR"] = str((cwd or tree) / ".tocert-cache")  # caches of the working folder, as before
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "tocert.cli", *args], cwd=cwd or tree, env=env, check=False,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if check and res.returncode != 0:
        raise SystemExit(f"tocert {' '.join(args)} failed ({res.returncode}): {res.stderr[-2000:]}")
    return Timing(wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)


def _min_cpu(args: list[str], tree: Path, repeat: int) -> float:
    return min(_run(args, tree).cpu for _ in range(repeat))


def _baseline(commit: str | None, folder: str | None, keep: list[tempfile.TemporaryDirectory]) -> Path | None:
    if folder:
        return Path(folder).resolve()
    if not commit:
        return None
    tmp = tempfile.TemporaryDirectory(prefix="tocert-baseline-")
    keep.append(tmp)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", tmp.name], input=archive, check=True)
    return Path(tmp.name)


def _row(what: str, before: float, after: float, unit: str, target: float | None, note: str = "") -> str:
    ratio = before / after if after > 0 else float("inf")
    met = "" if target is None else ("met" if after <= target else "NOT met")
    return (f"| {what} | {before:.3g} {unit}{note} | {after:.3g} {unit} | {ratio:.1f}× | "
            f"{'' if target is None else f'≤ {target:g} {unit}'} {met} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5, help="runs per start-up measurement (minimum reported)")
    ap.add_argument("--baseline-commit", default=None, help="measure 'before' live on this commit (git archive)")
    ap.add_argument("--baseline", default=None, help="measure 'before' live on this unpacked tree")
    ap.add_argument("--skip-compare", action="store_true", help="start-up rows only (compare cold takes minutes)")
    ap.add_argument("--compare-repeat", type=int, default=3, help="warm compare runs (minimum reported)")
    args = ap.parse_args()

    keep: list[tempfile.TemporaryDirectory] = []
    base = _baseline(args.baseline_commit, args.baseline, keep)
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}, "
          f"{os.cpu_count()} CPUs, Python {sys.version.split()[0]}")
    rows = []
    commands = {"help": ["--help"], "validate": ["validate", str(CASE)]}
    names = {"help": "`tocert --help` (CPU)", "validate": f"`tocert validate {CASE.name}` (CPU)"}
    for key, cmd in commands.items():
        _run(cmd, ROOT)  # warm the OS file cache, pyc files and the unit-registry cache
        after = _min_cpu(cmd, ROOT, args.repeat)
        if base is not None:
            _run(cmd, base)
            before, note = _min_cpu(cmd, base, args.repeat), ""
        else:
            before, note = RECORDED_BEFORE[key], " (f3f22d5, recorded)"
        rows.append(_row(names[key], before, after, "s", TARGETS[key], note))

    if not args.skip_compare:
        def compare(tree: Path, cwd: Path) -> Timing:
            return _run(["compare", str(COMPARISON), "-o", str(cwd / "reports")], tree, cwd=cwd)

        with tempfile.TemporaryDirectory(prefix="tocert-bench-compare-") as work:
            cwd = Path(work)
            cold = compare(ROOT, cwd)
            print(f"compare cold: {cold.wall:.1f} s wall, {cold.cpu:.1f} s CPU")
            warm = [compare(ROOT, cwd) for _ in range(args.compare_repeat)]
            best = min(warm, key=lambda t: t.wall)
            print("compare warm: " + ", ".join(f"{t.wall:.2f} s wall / {t.cpu:.2f} s CPU" for t in warm))
        before, note = cold, " (cold after: every compare before the cache)"
        if base is not None:
            with tempfile.TemporaryDirectory(prefix="tocert-bench-compare-base-") as work:
                before, note = compare(base, Path(work)), ""
            print(f"compare before: {before.wall:.1f} s wall, {before.cpu:.1f} s CPU")
        rows.append(_row(f"`tocert compare {COMPARISON.name}`, nothing cached (wall)", before.wall, cold.wall, "s",
                         None, note))
        rows.append(_row(f"`tocert compare {COMPARISON.name}`, after a run of both cases (wall)", before.wall,
                         best.wall, "s", TARGETS["compare_warm"], note))
        rows.append(_row("    same, CPU", before.cpu, best.cpu, "s", None, note))

    print()
    print("| what | before | after | ratio | target |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
