"""On-disk cache of point results, keyed by content hash (``<cache root>/points/ab/abcd….json``).

A result is written as soon as its point completes (atomically: temporary file, then rename), so
an interrupted study keeps every finished point and a re-run computes only the new ones. Only
``status == "ok"`` results are stored: an exception inside a point is retried next time.

Every entry carries the cache format version and the SHA-256 of its result: an entry of another
version, an altered one (a number changed by hand, NaN written in) or an unreadable one counts as
missing, so the point is computed again and the entry rewritten, never trusted.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any

#: format of the entries; an entry of another version is recomputed
CACHE_VERSION = 2


def result_digest(result: Any) -> str:
    """SHA-256 of a result's canonical JSON (sorted keys; NaN and inf written as JSON extensions)."""
    text = json.dumps(result, allow_nan=True, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


class PointCache:
    """Point results on disk.

    Parameters
    ----------
    root : cache folder; points go to ``root/points/`` (default :func:`tocert.cachedir.cache_root`)
    """

    def __init__(self, root: str | Path | None = None) -> None:
        from ..cachedir import cache_root

        self.directory = Path(cache_root() if root is None else root) / "points"

    def path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict | None:
        """The stored result of ``key`` or ``None``: a missing, unreadable, other-version or altered
        entry (checksum mismatch) counts as missing."""
        p = self.path(key)
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (FileNotFoundError, json.JSONDecodeError, UnicodeDecodeError, OSError, RecursionError):
            return None
        if not (isinstance(data, dict) and data.get("key") == key and data.get("version") == CACHE_VERSION):
            return None
        result = data.get("result")
        if not isinstance(result, dict) or data.get("sha256") != result_digest(result):
            return None
        return result

    def put(self, key: str, result: dict) -> None:
        """Store ``result`` under ``key`` (no-op for results that are not ``ok``, and when the
        folder cannot be written: the cache is an optimisation, never an error)."""
        if result.get("status") != "ok":
            return
        p = self.path(key)
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{key[:8]}.", suffix=".tmp", dir=p.parent)
        except OSError:
            return
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump({"key": key, "version": CACHE_VERSION, "sha256": result_digest(result), "result": result},
                          fh, allow_nan=True, sort_keys=True)
            os.replace(tmp, p)
        except OSError:  # disk full, folder made read-only meanwhile
            Path(tmp).unlink(missing_ok=True)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    def __len__(self) -> int:
        return sum(1 for _ in self.directory.glob("*/*.json")) if self.directory.exists() else 0
