"""Where tocert keeps its caches: one folder per user, never the working directory.

The folder (:func:`cache_root`) is, in order of precedence, the global ``--cache-dir`` option of
the command line (which sets the environment variable for the processes it starts), the
environment variable ``TOCERT_CACHE_DIR``, and the user cache folder of the platform
(``platformdirs.user_cache_dir("tocert")``: ``~/.cache/tocert`` on Linux,
``~/Library/Caches/tocert`` on macOS, ``%LOCALAPPDATA%\\tocert\\Cache`` on Windows). It holds

``results/``
    analysed cases (:mod:`tocert.cache`), authenticated with ``results.key`` (a random per-user
    key, mode 0600, kept beside them: give ``TOCERT_CACHE_DIR`` a folder only you can write);
``points/``
    study points (:mod:`tocert.studies.cache`);
``aero/``
    AVL ground-effect maps (:func:`tocert.airplane.avl.build_aero_maps`), keyed by content, so
    a case run from any folder builds its maps once;
``pint/``
    pint's parsed unit definitions (:mod:`tocert.units`).

Every cache is an optimisation: a folder that cannot be created or written (read-only, a file in
the way) turns that cache off, and the run goes on. ``tocert cache info`` shows the folder and
its size, ``tocert cache clear`` empties it. Importing this module is light (``os``, ``pathlib``).
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CACHE_KINDS", "ENV_VAR", "CacheUsage", "cache_root", "cache_usage", "clear_cache", "writable_folder"]

#: environment variable naming the cache folder
ENV_VAR = "TOCERT_CACHE_DIR"
#: the sub-folders of the cache root, with what they hold
CACHE_KINDS = {
    "results": "analysed cases (tocert run, tocert compare)",
    "points": "study points (sweeps, field-length-limited weight, Monte-Carlo)",
    "aero": "AVL ground-effect maps",
    "pint": "parsed unit definitions",
}


def cache_root() -> Path:
    """The cache folder: ``$TOCERT_CACHE_DIR`` when set (``~`` expanded), else the user cache folder."""
    value = os.environ.get(ENV_VAR, "").strip()
    if value:
        return Path(value).expanduser()
    import platformdirs

    return platformdirs.user_cache_path("tocert", appauthor=False)


def writable_folder(folder: Path) -> Path | None:
    """``folder``, created when missing, or ``None`` when it cannot be created or written."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return folder if os.access(folder, os.W_OK | os.X_OK) else None


@dataclass(frozen=True)
class CacheUsage:
    """Files and bytes of one kind of cache entry (a sub-folder of :func:`cache_root`)."""

    kind: str
    folder: Path
    files: int
    bytes: int


def cache_usage(root: Path | None = None) -> list[CacheUsage]:
    """Files and bytes per sub-folder of the cache (:data:`CACHE_KINDS`)."""
    root = cache_root() if root is None else root
    out = []
    for kind in CACHE_KINDS:
        folder = root / kind
        files = [p for p in folder.rglob("*") if p.is_file()] if folder.is_dir() else []
        out.append(CacheUsage(kind, folder, len(files), sum(p.stat().st_size for p in files)))
    return out


def clear_cache(root: Path | None = None, kinds: tuple[str, ...] = tuple(CACHE_KINDS)) -> int:
    """Remove the sub-folders ``kinds`` of the cache; returns the bytes freed.

    The per-user key ``results.key`` stays (entries written after clearing use it).

    Raises
    ------
    ValueError
        For a kind that is not one of :data:`CACHE_KINDS`.
    """
    root = cache_root() if root is None else root
    for kind in kinds:
        if kind not in CACHE_KINDS:
            raise ValueError(f"cache kind {kind!r} is not valid: expected one of {', '.join(CACHE_KINDS)}")
    freed = sum(u.bytes for u in cache_usage(root) if u.kind in kinds)
    for kind in kinds:
        shutil.rmtree(root / kind, ignore_errors=True)
    return freed
