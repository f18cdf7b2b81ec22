"""``MANIFEST.json`` of a report folder, and its check (``tocert verify``).

Every report folder tocert writes (case, comparison, studies, validation) carries a manifest: the
SHA-256 and size of every other file in the folder, the tocert version and source commit, the
SHA-256 of the case file(s) and the versions of Python and of the libraries that make the bytes
(numpy, scipy, pint, matplotlib, WeasyPrint). The manifest is written inside the atomic write of
the folder (:func:`tocert.report.render.write_atomically`), after the other files, so a folder
never has a manifest that does not describe it.

The manifest is reproducible like the report: no date (``build_date`` is the date of
``SOURCE_DATE_EPOCH`` or ``null``), files sorted by path. The commit is that of the git checkout
tocert runs from (``git rev-parse HEAD`` in the folder of the ``tocert`` package, when that folder
is tracked by git), with ``tocert_tree_modified`` telling whether ``tocert/`` or ``templates/``
differ from it; both are ``null`` when tocert runs from an installed package or git is
unavailable. ``commit_source`` in the manifest says this in words.
"""

from __future__ import annotations

import hashlib
import json
import platform
import subprocess
from collections.abc import Iterator, Mapping
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from .. import __version__

__all__ = ["LIBRARIES", "MANIFEST", "ManifestError", "build_manifest", "file_sha256", "tocert_commit",
           "verify_folder", "write_manifest"]

#: the manifest's file name in a report folder
MANIFEST = "MANIFEST.json"

#: distributions whose versions the manifest records (with Python's)
LIBRARIES = ("numpy", "scipy", "pint", "matplotlib", "weasyprint")

COMMIT_SOURCE = ("git rev-parse HEAD in the folder of the tocert package; tocert_tree_modified: "
                 "git diff --quiet HEAD -- tocert templates; null when tocert is not run from a git "
                 "checkout or git is unavailable")

_CHUNK = 1 << 20


def file_sha256(path: Path) -> str:
    """The SHA-256 (hex) of a file's bytes."""
    h = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(_CHUNK), b""):
            h.update(block)
    return h.hexdigest()


def _git(root: Path, *args: str) -> subprocess.CompletedProcess[str] | None:
    try:
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10,
                              check=False)
    except (OSError, subprocess.SubprocessError):
        return None


@lru_cache(maxsize=1)
def tocert_commit() -> tuple[str | None, bool | None]:
    """The commit of the git checkout tocert runs from and whether its sources differ from it.

    ``(None, None)`` when the ``tocert`` package is not tracked by git (an installed package) or
    git is unavailable.
    """
    package = Path(__file__).resolve().parents[1]
    tracked = _git(package, "ls-files", "--error-unmatch", "__init__.py")
    if tracked is None or tracked.returncode != 0:
        return None, None
    head = _git(package, "rev-parse", "HEAD")
    if head is None or head.returncode != 0:
        return None, None
    diff = _git(package.parent, "diff", "--quiet", "HEAD", "--", "tocert", "templates")
    modified = None if diff is None or diff.returncode not in (0, 1) else diff.returncode == 1
    return head.stdout.strip() or None, modified


def _version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def _files(directory: Path) -> Iterator[tuple[str, Path]]:
    """Every file below ``directory`` but the manifest, as (POSIX relative path, path), sorted.

    A sub-folder with a manifest of its own (``<case>/studies/`` of ``tocert sweep``) is a bundle of
    its own: its files are not listed.
    """
    nested = [p.parent for p in directory.rglob(MANIFEST) if p.parent != directory]
    for path in sorted(directory.rglob("*")):
        rel = path.relative_to(directory).as_posix()
        if rel == MANIFEST or not (path.is_file() or path.is_symlink()):
            continue
        if any(n in path.parents for n in nested):
            continue
        yield rel, path


def build_manifest(directory: Path, subject: Mapping[str, Any], build_date: str | None = None) -> dict[str, Any]:
    """The manifest of a written report folder.

    Parameters
    ----------
    directory : the folder (all its files but ``MANIFEST.json`` are listed)
    subject : what the folder reports on: ``{"case": {"file", "sha256"}}``, ``{"cases": [...]}``
        or ``{"validation": ...}``
    build_date : the report date (``SOURCE_DATE_EPOCH``) or ``None``
    """
    commit, modified = tocert_commit()
    files = {rel: {"sha256": file_sha256(p), "bytes": p.stat().st_size} for rel, p in _files(directory)}
    return {
        "manifest_version": 1,
        "generator": "tocert",
        "tocert_version": __version__,
        "tocert_commit": commit,
        "tocert_tree_modified": modified,
        "commit_source": COMMIT_SOURCE,
        **dict(subject),
        "build_date": build_date,
        "environment": {"python": platform.python_version(), **{name: _version(name) for name in LIBRARIES}},
        "files": files,
    }


def write_manifest(directory: Path, subject: Mapping[str, Any], build_date: str | None = None) -> Path:
    """Write ``directory/MANIFEST.json`` (:func:`build_manifest`) and return its path."""
    path = directory / MANIFEST
    data = build_manifest(directory, subject, build_date)
    path.write_text(json.dumps(data, indent=2, allow_nan=False) + "\n", encoding="utf-8")
    return path


class ManifestError(ValueError):
    """A folder without a readable manifest (an input error of ``tocert verify``)."""


def verify_folder(directory: Path, case: Path | None = None) -> list[str]:
    """The differences between a report folder and its manifest, one line each (empty: intact).

    Lines start with ``modified:``, ``missing:`` or ``extra:`` (a file not in the manifest), or
    ``case:`` when ``case`` is given and its SHA-256 is not the one the manifest records. A
    sub-folder with its own manifest is not checked here (verify it on its own).

    Raises
    ------
    ManifestError
        When ``directory`` is not a folder or its ``MANIFEST.json`` is missing or unreadable.
    """
    directory = Path(directory)
    path = directory / MANIFEST
    if not directory.is_dir():
        raise ManifestError(f"{directory}: not a folder: expected a report folder with {MANIFEST}")
    if not path.is_file():
        raise ManifestError(f"{path}: missing: expected the manifest of a report folder written by tocert")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        listed = data["files"]
        expected = {str(rel): str(entry["sha256"]) for rel, entry in listed.items()}
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError, AttributeError) as exc:
        raise ManifestError(f"{path}: unreadable ({type(exc).__name__}): expected JSON with a 'files' "
                            "mapping of path → {sha256, bytes}") from None
    problems: list[str] = []
    present = dict(_files(directory))
    for rel, sha in sorted(expected.items()):
        if rel not in present:
            problems.append(f"missing: {rel}")
        elif (actual := file_sha256(present[rel])) != sha:
            problems.append(f"modified: {rel} (SHA-256 {actual[:16]}…, manifest {sha[:16]}…)")
    problems += [f"extra: {rel} (not in {MANIFEST})" for rel in sorted(set(present) - set(expected))]
    if case is not None:
        recorded = [c.get("sha256") for c in ([data["case"]] if "case" in data else data.get("cases", []))
                    if isinstance(c, dict)]
        actual = file_sha256(Path(case))
        if actual not in recorded:
            problems.append(f"case: {case} has SHA-256 {actual[:16]}…, not the case of this report "
                            f"({', '.join(str(r)[:16] + '…' for r in recorded) or 'none recorded'})")
    return problems
