"""The text syntax of key paths (``aircraft.gear.cg_height``, ``analyses[0].options``) and their use on
raw case mappings: parse, format, set a value. No dependency on the case model, so the loader
(``extends:`` with ``set:`` overrides) and :mod:`tocert.case.keypaths` both use it."""

from __future__ import annotations

import copy
import re
from typing import Any

__all__ = ["KeyPathError", "format_key_path", "parse_key_path", "replace_values", "set_in"]

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]")
_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*")


class KeyPathError(ValueError):
    """A key path that is not of the form ``name.name[0].name``."""


def parse_key_path(path: str) -> tuple[str | int, ...]:
    """Split ``"aircraft.gear.cg_height"`` or ``"analyses[0].step"`` into its parts.

    Raises
    ------
    KeyPathError
        For an empty path or one with characters outside names, dots and ``[index]``.
    """
    if not isinstance(path, str) or not path.strip():
        raise KeyPathError(f"{path!r}: expected a key path such as 'aircraft.mass'")
    text = path.strip()
    if _PATH.fullmatch(text) is None:  # a name, then ".name" or "[index]" parts ("a[0]b", "a.[0]" are not)
        raise KeyPathError(f"{path!r}: expected a key path such as 'aircraft.mass' or 'runway.elevation'")
    return tuple(m.group(1) if m.group(1) is not None else int(m.group(2)) for m in _PART.finditer(text))


def format_key_path(parts: tuple[str | int, ...]) -> str:
    """Inverse of :func:`parse_key_path`."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def set_in(raw: dict, path: str, value: Any) -> dict:
    """A deep copy of ``raw`` with ``value`` at ``path`` (intermediate mappings are created).

    Unknown keys are not rejected here: the validation of the result rejects them with the
    loader's usual message (key path, "did you mean").
    """
    parts = parse_key_path(path)
    out = copy.deepcopy(raw)
    node: Any = out
    for i, part in enumerate(parts[:-1]):
        nxt = parts[i + 1]
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyPathError(f"{path!r}: {format_key_path(parts[:i + 1])} is not an item of a list")
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise KeyPathError(f"{path!r}: {format_key_path(parts[:i])} is not a mapping")
        if part not in node or node[part] is None:
            node[part] = [] if isinstance(nxt, int) else {}
        node = node[part]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise KeyPathError(f"{path!r}: {format_key_path(parts)} is not an item of a list")
    elif not isinstance(node, dict):
        raise KeyPathError(f"{path!r}: {format_key_path(parts[:-1])} is not a mapping")
    node[last] = value
    return out


def replace_values(raw: dict, changes: dict[str, Any]) -> dict:
    """``raw`` with each key path of ``changes`` replaced (a copy); :class:`KeyPathError` if impossible."""
    out = raw
    for path, value in changes.items():
        out = set_in(out, path, value)
    return out
