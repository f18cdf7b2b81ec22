"""On-disk cache of analysed cases, keyed by content hash (``<cache root>/results/ab/abcd….pickle``).

``tocert run`` and ``tocert compare`` run every analysis of a case, sweeps included; a comparison of
two cases just run would simulate them again. Here the outcome of a case's analyses (its SI
:class:`~tocert.case.problem.Problem` with the pilot law resolved, and the
:class:`~tocert.pipeline.StepResult` of every analysis, in run order) is stored once per case, so
that the next ``run`` or ``compare`` of the same case reads it instead.

What is stored
    The step results *as they are*, figure callables included: they are lambdas and partials over
    the step's data, which :mod:`cloudpickle` (a dependency of ``distributed``) serialises by value
    and the standard :mod:`pickle` loads. A report built from a loaded entry therefore goes down
    the same code path as a fresh one, and its bytes are the same (``tests/test_result_cache.py``).
    One entry per case rather than per step: the steps of a case read each other's records and
    share its resolved problem, and their names and options are part of the case file anyway.

The key (:func:`case_key`)
    SHA-256 of: the cache format (:data:`CACHE_FORMAT`), the tocert version *and* a digest of the
    package's source and data files (an edited checkout is a different program), the versions of
    Python and of the libraries that compute or serialise results, the case file's resolved path
    and the SHA-256 of its bytes (its analyses and their options included), and the content of
    the files it references (the AVL geometry). Anything else that changes gives another key; old
    entries are never read again (``tocert cache clear`` reclaims the space).

Integrity
    An entry is ``MAGIC``, an HMAC-SHA256 of the payload and the payload. The HMAC key is a random
    per-user key in the cache folder (``<cache root>/results.key``, mode 0600; the folder is
    :func:`tocert.cachedir.cache_root`), so an entry that is truncated, corrupt, or was not written
    by this user (entries copied from elsewhere) is never unpickled: it counts as missing, the case is
    recomputed and the entry rewritten. Entries are written atomically (temporary file, rename).
    Without a usable key folder the cache is off.

``--no-cache`` (or ``TOCERT_NO_CACHE=1``) neither reads nor writes entries.
"""

from __future__ import annotations

import functools
import hashlib
import hmac
import json
import os
import pickle
import secrets
import sys
import tempfile
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

from . import __version__

if TYPE_CHECKING:
    from .case.loader import Case
    from .case.problem import Problem
    from .pipeline import Context, StepResult

__all__ = ["CACHE_FORMAT", "DEFAULT_ROOT", "CachedRun", "ResultCache", "case_key", "default_cache"]

#: version of the entry layout and of what an entry holds; bump it when either changes
CACHE_FORMAT = 1
#: cache folder overriding :func:`tocert.cachedir.cache_root` (``None``: that folder, read at call time)
DEFAULT_ROOT: Path | None = None
#: first bytes of an entry
MAGIC = b"tocert-results\n"
#: libraries whose version can change a result or its serialisation
LIBRARIES = ("numpy", "scipy", "pandas", "pint", "matplotlib", "optvl", "cloudpickle")
_DIGEST_LEN = hashlib.sha256().digest_size


@dataclass
class CachedRun:
    """What a cache entry holds: the resolved SI problem and the results of a case's analyses.

    Attributes
    ----------
    problem : the case's :class:`~tocert.case.problem.Problem`, pilot law resolved
    results : every analysis' :class:`~tocert.pipeline.StepResult`, by name, in run order
    """

    problem: Problem
    results: dict[str, StepResult]

    def context(self, case: Case) -> Context:
        """A pipeline context of ``case`` (freshly loaded) holding these results; running nothing."""
        from .steps import context

        ctx = context(case, problem=self.problem)
        ctx.results.update(self.results)
        return ctx


@functools.cache
def package_digest() -> str:
    """SHA-256 over the package's source and data files (path and bytes; ``__pycache__`` excluded)."""
    root = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        if p.is_file() and "__pycache__" not in p.parts and p.suffix not in (".pyc", ".pyo"):
            h.update(p.relative_to(root).as_posix().encode() + b"\0")
            h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


@functools.cache
def _environment() -> dict[str, str]:
    versions = {"python": sys.version, "tocert": __version__, "source": package_digest()}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = ""
    return versions


def referenced_files(case: Case) -> list[Path]:
    """The files a case reads besides itself: the AVL geometry of ``aircraft.aerodynamics``."""
    geometry = getattr(case.model.aircraft.aerodynamics, "geometry", None)
    return [case.resolve(geometry)] if geometry else []


def case_key(case: Case) -> str:
    """The cache key of a case's analyses (see the module docstring)."""
    files = {}
    for p in referenced_files(case):
        files[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else None
    payload = {"format": CACHE_FORMAT, "environment": _environment(), "case": str(case.path.resolve()),
               "sha256": case.sha256, "files": files}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode("utf-8")).hexdigest()


def _user_key(folder: Path) -> bytes | None:
    """The per-user HMAC key (created on first use), or ``None`` when the folder is not usable."""
    path = folder / "results.key"
    try:
        return path.read_bytes()
    except FileNotFoundError:
        pass
    except OSError:
        return None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:  # another process created it meanwhile
        return path.read_bytes()
    except OSError:
        return None
    key = secrets.token_bytes(32)
    with os.fdopen(fd, "wb") as fh:
        fh.write(key)
    return key


def _key_folder() -> Path:
    from .cachedir import cache_root

    return DEFAULT_ROOT if DEFAULT_ROOT is not None else cache_root()


class ResultCache:
    """Analysed cases on disk.

    Parameters
    ----------
    root : cache folder; entries go to ``root/results/`` (default :func:`_default_root`)
    secret : HMAC key of the entries (default: the per-user key of the cache folder)
    """

    def __init__(self, root: str | Path | None = None, secret: bytes | None = None) -> None:
        self.directory = Path(_default_root() if root is None else root) / "results"
        self._secret = secret

    @property
    def secret(self) -> bytes | None:
        if self._secret is None:
            self._secret = _user_key(_key_folder())
        return self._secret

    def path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.pickle"

    def load(self, case: Case) -> CachedRun | None:
        """The stored analyses of ``case``, or ``None`` (missing, unreadable or not ours: recompute).

        A case that was not read from a file (no SHA-256, e.g. a study point) is never cached.
        """
        secret = self.secret
        if secret is None or not case.sha256:
            return None
        key = case_key(case)
        try:
            blob = self.path(key).read_bytes()
        except OSError:
            return None
        head = len(MAGIC)
        mac, payload = blob[head:head + _DIGEST_LEN], blob[head + _DIGEST_LEN:]
        if not blob.startswith(MAGIC) or not hmac.compare_digest(mac, _mac(secret, payload)):
            return None
        try:
            entry = pickle.loads(payload)  # authenticated above: written by this user
        except Exception:  # noqa: BLE001 - an entry of a program that changed under the same key: recompute
            return None
        if not isinstance(entry, dict) or entry.get("key") != key or not isinstance(entry.get("run"), CachedRun):
            return None
        run: CachedRun = entry["run"]
        return run

    def store(self, case: Case, ctx: Context) -> Path | None:
        """Store the analyses of ``ctx`` (a context of ``case`` whose analyses have all run).

        Returns the entry's path, or ``None`` when nothing was written (no key folder, a result
        that does not serialise, a read-only folder): caching is an optimisation, never an error.
        """
        secret = self.secret
        if secret is None or not case.sha256:
            return None
        import cloudpickle  # type: ignore[import-untyped]

        key = case_key(case)
        try:
            payload = cloudpickle.dumps({"key": key, "run": CachedRun(ctx.problem, dict(ctx.results))},
                                        protocol=pickle.HIGHEST_PROTOCOL)
        except Exception:  # noqa: BLE001 - a figure closure over something unpicklable: do not cache
            return None
        p = self.path(key)
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{key[:8]}.", suffix=".tmp", dir=p.parent)
        except OSError:
            return None
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(MAGIC + _mac(secret, payload) + payload)
            os.replace(tmp, p)
        except OSError:
            Path(tmp).unlink(missing_ok=True)
            return None
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return p

    def __len__(self) -> int:
        return sum(1 for _ in self.directory.glob("*/*.pickle")) if self.directory.exists() else 0


def _mac(secret: bytes, payload: bytes) -> bytes:
    return hmac.new(secret, payload, hashlib.sha256).digest()


def default_cache(use_cache: bool = True, root: str | Path | None = None) -> ResultCache | None:
    """The result cache of a run: ``None`` when ``use_cache`` is false or ``TOCERT_NO_CACHE`` is set.

    ``root`` defaults to :data:`DEFAULT_ROOT`, else :func:`tocert.cachedir.cache_root` (read at call time).
    """
    if not use_cache or os.environ.get("TOCERT_NO_CACHE", ""):
        return None
    return ResultCache(root)


def _default_root() -> Path:
    from .cachedir import cache_root

    return DEFAULT_ROOT if DEFAULT_ROOT is not None else cache_root()

