"""Rendered figures and report documents kept with the results (``<cache root>/render/``).

A warm ``tocert run`` of an unchanged case reads its analyses from the result cache
(:mod:`tocert.cache`); drawing its figures and laying out its PDF again was then nine tenths of the
run. Here the PNG of every figure and the HTML and PDF of every report are stored as entries of a
:class:`tocert.cachedir.EntryStore` (HMAC-authenticated, regular files only, bounded reads, atomic
writes), so the same inputs give the same bytes without drawing or rendering.

The keys (SHA-256)
    A figure: the renderer (:func:`renderer_digest`), the figure function and the data it draws
    (:func:`figure_key`: its code identity, the arguments of a ``functools.partial`` or the closure
    of a function, digested by :func:`tocert.codec.digest`), and the resolution. A document: the
    renderer, the template's name and the template context (figures included, as the digest of their
    PNG bytes), and the format. The renderer digest covers the package's source and data files
    (:func:`tocert.cache.package_digest`), the templates, the versions of matplotlib, WeasyPrint and
    pydyf and matplotlib's rc settings: any change of the program or of the data gives another key, and
    an old entry is never read again.

What is stored
    Bytes only: a PNG, an HTML document (UTF-8), a PDF. No pickle, no code. A figure whose function
    cannot be digested (a callable that is not a plain function or a ``partial``, or data the codec does
    not take) is drawn every time (one debug line of the ``tocert.cache`` logger).

``--no-cache``, ``run_case(use_cache=False)`` and ``TOCERT_NO_CACHE`` (:func:`tocert.cachedir.caches_enabled`)
turn this cache off with the others; a folder that cannot be written turns it off silently.
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..cachedir import (
    EntryStore,
    cache_root,
    cache_secret,
    caches_enabled,
    library_versions,
    package_digest,
    tree_digest,
)
from ..codec import EncodeError, digest

__all__ = ["RENDER_FORMAT", "RenderCache", "document_key", "figure_key", "render_cache", "renderer_digest"]

#: version of the entries' layout and of what goes into their keys; bump it when either changes
RENDER_FORMAT = 1
#: largest rendered entry [bytes] (the A320 PDF: about 4 MB)
MAX_RENDER_BYTES = 64 * 2**20
#: the libraries whose version changes the bytes of a figure or a PDF
RENDER_LIBRARIES = ("matplotlib", "weasyprint", "pydyf", "Pillow")
#: the templates folder (HTML, CSS) of the reports
TEMPLATES = Path(__file__).resolve().parents[2] / "templates"

log = logging.getLogger("tocert.cache")


@functools.cache
def _versions() -> dict[str, str]:
    return library_versions(RENDER_LIBRARIES)


def _templates_digest() -> str:
    return tree_digest(TEMPLATES)


def _rc_digest() -> str:
    """matplotlib's rc settings (a user's ``matplotlibrc`` changes every figure).

    Read raw, ``backend`` left out: reading it through ``rcParams[...]`` resolves the interactive backend, which
    imports pyplot (0.3 s), and the figures are drawn on the Agg canvas whatever it is.
    """
    import matplotlib

    raw = dict.items(matplotlib.rcParams)
    return hashlib.sha256(repr(sorted((k, repr(v)) for k, v in raw if k != "backend")).encode()).hexdigest()


def renderer_digest() -> str:
    """SHA-256 of what turns data into a figure or a document: the package's sources and data, the
    templates, matplotlib's rc settings and the versions of the rendering libraries."""
    payload = {"format": RENDER_FORMAT, "package": package_digest(), "templates": _templates_digest(),
               "rc": _rc_digest(), "versions": _versions()}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


# ---------------------------------------------------------------- keys


def _code_node(enc: Any, fn: Any, path: str) -> Any:
    """The node of a figure function for :func:`tocert.codec.digest`: a ``partial`` by its function,
    arguments and keywords; a function by its module, name, code and the data it closes over and
    defaults to; a bound method by its function and object. Anything else is an :class:`EncodeError`."""
    if isinstance(fn, functools.partial):
        return {"$": "partial", "func": enc.node(fn.func, f"{path}.func"), "args": enc.node(list(fn.args), path),
                "keywords": enc.node(dict(fn.keywords), path)}
    if isinstance(fn, types.MethodType):
        return {"$": "method", "func": enc.node(fn.__func__, path), "self": enc.node(fn.__self__, f"{path}.self")}
    if isinstance(fn, types.FunctionType):
        code = fn.__code__
        cells = [c.cell_contents for c in (fn.__closure__ or ())]
        return {"$": "function", "module": fn.__module__, "qualname": fn.__qualname__,
                "code": hashlib.sha256(code.co_code + repr((code.co_names, code.co_firstlineno,
                                                            code.co_varnames)).encode()).hexdigest(),
                "closure": enc.node(cells, f"{path}.<closure>"),
                "defaults": enc.node(list(fn.__defaults__ or ()), path),
                "kwdefaults": enc.node(dict(fn.__kwdefaults__ or {}), path)}
    raise EncodeError(f"{path}: a {type(fn).__name__} is not a figure function the render cache can key")


def figure_key(make: Callable[[], Any], dpi: int, renderer: str) -> str | None:
    """The key of the PNG ``make()`` draws at ``dpi``, or ``None`` when its data cannot be digested."""
    try:
        data = digest(make, _code_node)
    except (EncodeError, RecursionError, ValueError) as exc:
        log.debug("tocert: figure not cached: %s", exc)
        return None
    return hashlib.sha256(f"figure\0{renderer}\0{dpi}\0{data}".encode()).hexdigest()


def document_key(template: str, context: Any, renderer: str) -> str | None:
    """The key of the documents of ``template`` rendered with ``context`` (``None``: not digestible)."""
    try:
        data = digest(context)
    except (EncodeError, RecursionError, ValueError) as exc:
        log.debug("tocert: report %s not cached: %s", template, exc)
        return None
    return hashlib.sha256(f"document\0{renderer}\0{template}\0{data}".encode()).hexdigest()


# ---------------------------------------------------------------- the store


class RenderCache:
    """Rendered figures and documents on disk (``root/render/``).

    Parameters
    ----------
    root : cache folder (default: that of the result cache, :data:`tocert.cache.DEFAULT_ROOT` or
        :func:`tocert.cachedir.cache_root`)
    secret : HMAC key of the entries (default: the per-user key of ``root``; ``None`` there turns the cache off)
    """

    def __init__(self, root: str | Path | None = None, secret: bytes | None = None) -> None:
        if root is None:
            from .. import cache

            root = cache.DEFAULT_ROOT if cache.DEFAULT_ROOT is not None else cache_root()
        self.root = Path(root)
        self._secret = secret
        self._renderer: str | None = None
        self.hits = 0
        self.misses = 0

    @property
    def renderer(self) -> str:
        """:func:`renderer_digest`, computed once per cache object."""
        if self._renderer is None:
            self._renderer = renderer_digest()
        return self._renderer

    def _store(self) -> EntryStore | None:
        if not caches_enabled():
            return None
        if self._secret is None:
            self._secret = cache_secret(self.root)
        if self._secret is None:
            return None
        return EntryStore(self.root / "render", f"render/{RENDER_FORMAT}", self._secret, suffix=".bin",
                          max_bytes=MAX_RENDER_BYTES)

    def get_or_make(self, key: str | None, make: Callable[[], bytes]) -> bytes:
        """The bytes of entry ``key``, or ``make()`` (then stored under ``key``); ``key`` ``None``: ``make()``."""
        data = self.read(key)
        if data is None:
            data = make()
            self.write(key, data)
        return data

    def figure(self, make: Callable[[], Any], draw: Callable[[Any], bytes], dpi: int) -> bytes:
        """The PNG of the figure ``make()``, drawn by ``draw(make)`` only when it is not stored."""
        return self.get_or_make(self.figure_entry(make, dpi), lambda: draw(make))

    def figure_entry(self, make: Callable[[], Any], dpi: int) -> str | None:
        """The key of the figure ``make()`` at ``dpi`` (``None`` when the cache is off or its data cannot be
        digested): read it with :meth:`read`, store its PNG with :meth:`write`."""
        return figure_key(make, dpi, self.renderer) if self._store() is not None else None

    def read(self, key: str | None) -> bytes | None:
        """The bytes of entry ``key`` (``None``: not stored, or no key)."""
        store = self._store() if key is not None else None
        data = store.read(key) if store is not None and key is not None else None
        if data is not None:
            self.hits += 1
        return data

    def write(self, key: str | None, data: bytes) -> None:
        """Store ``data`` under ``key`` (nothing without a key)."""
        store = self._store() if key is not None else None
        if store is not None and key is not None:
            self.misses += 1
            store.write(key, data)

    def document_key(self, template: str, context: Any) -> str | None:
        """The key of a document (``None`` when the cache is off or the context cannot be digested)."""
        if self._store() is None:
            return None
        return document_key(template, context, self.renderer)


def render_cache() -> RenderCache | None:
    """The render cache of this run, ``None`` when caches are off (:func:`tocert.cachedir.caches_enabled`)."""
    return RenderCache() if caches_enabled() else None


def derived_key(key: str | None, what: str) -> str | None:
    """The key of the ``what`` part (``"html"``, ``"pdf"``) of the document ``key``."""
    return None if key is None else hashlib.sha256(f"{key}\0{what}".encode()).hexdigest()
