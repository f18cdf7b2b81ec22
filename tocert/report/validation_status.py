"""How far the model is validated, in one paragraph, for the case and comparison reports.

The validation suite (:mod:`tocert.validation`, ``tocert validation -o OUTPUT``) writes
``OUTPUT/validation/validation.json``: a list of rows ``{reference, source, quantity, unit,
expected, tocert, deviation, tolerance, pass, …}``; each row of a case run also names the case
file, its SHA-256 and the airplane (``case_file``, ``case_sha256``, ``airplane``). A report
written into ``OUTPUT/<name>/`` reads that file (never runs the suite) and states

* the rows flown on its own airplane first (same case file or same airplane name), with the
  deviation of each row outside its tolerance, and whether they were flown on this very case file;
* then the other rows (checks of the model's parts, other airplanes);
* then the totals, and the relative link ``../validation/index.html`` to the validation report.

Without the file the paragraph says so and gives the command that writes it. Every number comes
from the rows, so the same ``validation.json`` gives the same bytes. This module lives in the
report package because the validation suite already depends on the report (figures, HTML), so
the report cannot import the suite; :mod:`tocert.validation.paragraph` re-exports
:func:`validation_paragraph`.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = [
    "LINK",
    "VALIDATION_JSON",
    "Subject",
    "ValidationFileError",
    "read_rows",
    "relevant",
    "validation_paragraph",
    "validation_section",
]

#: where the suite's rows are, relative to the output folder holding the report folders
VALIDATION_JSON = Path("validation") / "validation.json"
#: the validation report, relative to a report folder ``OUTPUT/<name>/``
LINK = "../validation/index.html"
#: keys every row must have for the paragraph
REQUIRED = ("reference", "quantity", "deviation", "tolerance", "pass")


class ValidationFileError(ValueError):
    """``validation.json`` cannot be read as a list of validation rows (the message says why)."""


@dataclass(frozen=True)
class Subject:
    """What a report is about: its case file name, the SHA-256 of the file, the airplane, a label."""

    file: str
    sha256: str
    airplane: str
    label: str = ""


# ------------------------------------------------------------------------------ rows


def _get(row: Any, key: str) -> Any:
    if isinstance(row, Mapping):
        return row.get(key)
    attr = {"pass": "passed"}.get(key, key)
    return getattr(row, attr, None)


def _fmt_pct(d: float) -> str:
    return f"{100 * d:+.1f} %"


def _deviation(row: Any) -> float:
    d = _get(row, "deviation")
    return float(d) if d is not None and math.isfinite(float(d)) else math.nan


def read_rows(path: str | Path) -> list[dict[str, Any]]:
    """The rows of a ``validation.json``.

    Raises
    ------
    FileNotFoundError
        When there is no such file.
    ValidationFileError
        When it is not JSON or not a list of rows with :data:`REQUIRED` keys (one-line reason).
    """
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValidationFileError(f"{p.name} is not readable JSON ({str(exc)[:80]})") from None
    if not isinstance(data, list):
        raise ValidationFileError(f"{p.name} is a {type(data).__name__}, expected a list of rows")
    for i, row in enumerate(data):
        if not isinstance(row, dict):
            raise ValidationFileError(f"{p.name}: row {i} is a {type(row).__name__}, expected a mapping")
        missing = [k for k in REQUIRED if k not in row]
        if missing:
            raise ValidationFileError(f"{p.name}: row {i} lacks {', '.join(missing)}")
        for key in ("deviation", "tolerance"):
            v = row[key]
            if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float))):
                raise ValidationFileError(f"{p.name}: row {i} {key} is {str(v)[:40]!r}, expected a number")
        if row["tolerance"] is None:
            raise ValidationFileError(f"{p.name}: row {i} tolerance is null, expected a number")
    return data


def relevant(row: Any, subject: Subject) -> bool:
    """Whether a row was flown on the subject's airplane: the same case file (name or SHA-256) or
    the same airplane name. Rows without these keys (written before tocert named them) are not."""
    sha = _get(row, "case_sha256") or ""
    name = _get(row, "case_file") or ""
    airplane = _get(row, "airplane") or ""
    return bool((sha and sha == subject.sha256) or (name and name == subject.file)
                or (airplane and airplane == subject.airplane))


# ------------------------------------------------------------------------------ sentences


def _by_reference(rows: Sequence[Any]) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for r in rows:
        out.setdefault(str(_get(r, "reference")), []).append(r)
    return out


def _title(ref: str, rows: Sequence[Any], titles: Mapping[str, str] | None) -> str:
    if titles and ref in titles:
        return titles[ref]
    return str(_get(rows[0], "title") or ref)


def _reference_phrases(rows: Sequence[Any], titles: Mapping[str, str] | None = None
                       ) -> tuple[list[str], list[str], list[str]]:
    """Per reference "Title (k/n, largest deviation ±x %)": (agreeing, not agreeing, failing rows)."""
    by_ref = _by_reference(rows)
    agree: list[str] = []
    disagree: list[str] = []
    failing: list[str] = []
    for ref, rs in by_ref.items():
        devs = [d for d in (_deviation(r) for r in rs) if math.isfinite(d)]
        k = sum(bool(_get(r, "pass")) for r in rs)
        text = f"{_title(ref, rs, titles)} ({k}/{len(rs)}"
        if devs:
            text += f", largest deviation {_fmt_pct(max(devs, key=abs))}"
        if len(rs) - len(devs):
            text += f", {len(rs) - len(devs)} not computed"
        text += ")"
        (agree if k == len(rs) else disagree).append(text)
    for rs in by_ref.values():
        for r in rs:
            if _get(r, "pass"):
                continue
            case = _get(r, "case")
            where = f" ({case})" if case else ""
            d = _deviation(r)
            if math.isnan(d):
                failing.append(f"{_get(r, 'quantity')}{where} not computed")
            else:
                failing.append(f"{_get(r, 'quantity')}{where} {_fmt_pct(d)} against "
                               f"±{100 * float(_get(r, 'tolerance')):.2g} %")
    return agree, disagree, failing


def _agreement(rows: Sequence[Any], subject: str = "It", titles: Mapping[str, str] | None = None) -> list[str]:
    agree, disagree, failing = _reference_phrases(rows, titles)
    parts = []
    if agree:
        parts.append(f"{subject} agrees with " + "; ".join(agree) + ".")
    if disagree:
        parts.append(f"{subject} does not yet agree with " + "; ".join(disagree) + ": " + ", ".join(failing) + ".")
    return parts


def _closing(link: str | None) -> str:
    return ("Deviations are (tocert − reference)/reference; every reference, tolerance and its "
            "justification is listed in the validation report" + (f" ({link})." if link else "."))


def validation_paragraph(rows: Iterable[Any], titles: Mapping[str, str] | None = None,
                         link: str | None = None) -> str:
    """The validation status of the model in one paragraph (the validation report's cover).

    Parameters
    ----------
    rows : validation rows (``validation.json`` dicts or :class:`tocert.validation.Row`)
    titles : reference id → title (default: the rows' ``title`` when they have one, else the id)
    link : where the full validation report is (a relative URL or path), named at the end

    Returns
    -------
    str
        Plain text; deterministic for the same rows.
    """
    rows = list(rows)
    if not rows:
        return "The model has not been compared with any public reference (no validation rows)."
    n_pass = sum(bool(_get(r, "pass")) for r in rows)
    parts = [f"tocert was compared with {len(_by_reference(rows))} public references in {len(rows)} quantities; "
             f"{n_pass} of {len(rows)} agree within their stated tolerance."]
    parts.extend(_agreement(rows, titles=titles))
    parts.append(_closing(link))
    return " ".join(parts)


def _subject_sentences(rows: Sequence[Any], subject: Subject, output_hint: str) -> list[str]:
    who = f"{subject.label}: " if subject.label else ""
    mine = [r for r in rows if relevant(r, subject)]
    if not mine:
        return [f"{who}No row of the validation suite was flown on this airplane ({subject.airplane}) or this "
                f"case file ({subject.file}): the suite's rows check the model's parts and other airplanes only."]
    k = sum(bool(_get(r, "pass")) for r in mine)
    parts = [f"{who}{len(mine)} of the {len(rows)} validation rows were flown on this airplane "
             f"({subject.airplane}); {k} of {len(mine)} agree within their stated tolerance."]
    parts.extend(_agreement(mine, subject=f"tocert's {subject.airplane}"))
    stale = sorted({str(_get(r, "case_sha256")) for r in mine
                    if _get(r, "case_file") == subject.file and _get(r, "case_sha256")
                    and _get(r, "case_sha256") != subject.sha256})
    if stale:
        parts.append(f"The rows of {subject.file} were flown on another version of it (SHA-256 "
                     f"{', '.join(s[:12] + '…' for s in stale)}; this report's is {subject.sha256[:12]}…): "
                     f"{output_hint} brings them up to date.")
    others = sorted({str(_get(r, "case_file")) for r in mine
                     if _get(r, "case_file") and _get(r, "case_file") != subject.file})
    if others:
        parts.append(f"Some of them were flown on other case files of the same airplane ({', '.join(others)}).")
    return parts


#: the command that writes the rows; the output folder is not named (the report's bytes do not
#: depend on where it is written)
COMMAND = '"tocert validation -o DIR", with the DIR given to "tocert run -o",'


def validation_section(path: str | Path | None, subjects: Sequence[Subject], link: str = LINK) -> dict[str, Any]:
    """The "Model validation" section of a report about ``subjects``, from ``validation.json``.

    Parameters
    ----------
    path : the ``validation.json`` to read (``OUTPUT/validation/validation.json``); ``None`` when
        the report is not written into an output folder (then there are no rows)
    subjects : the case (one) or the compared cases; their rows are stated first
    link : the validation report relative to the report folder

    Returns
    -------
    dict
        ``available`` (the rows were read), ``paragraph`` (text), ``link`` (``None`` without
        rows), ``rows`` (the subjects' rows, for a table), ``subjects`` (how many) and
        ``summary`` (for ``summary.json``: file, SHA-256 of it, counts; no paragraph).
    """
    command = COMMAND
    source = Path(link).parent.as_posix() + "/validation.json"
    try:
        if path is None:
            raise FileNotFoundError("no output folder")
        p = Path(path)
        raw = p.read_bytes()
        rows = read_rows(p)
    except FileNotFoundError:
        return {"available": False, "link": None, "rows": [], "subjects": len(subjects),
                "paragraph": f"The validation suite has not been run into this output folder (no "
                             f"{VALIDATION_JSON.as_posix()} next to this report), so this report cannot state how "
                             f"far the model is validated; {command} writes it, and the reports written "
                             f"afterwards into the same folder state it here.",
                "summary": {"file": source, "available": False}}
    except (OSError, ValidationFileError) as exc:
        if not isinstance(exc, ValidationFileError):  # no path in the report: its bytes do not depend on it
            exc = ValidationFileError(f"validation.json: {exc.strerror or type(exc).__name__}")
        return {"available": False, "link": None, "rows": [], "subjects": len(subjects),
                "paragraph": f"The validation rows next to this report could not be read ({exc}), so this "
                             f"report cannot state how far the model is validated; {command} rewrites them.",
                "summary": {"file": source, "available": False, "error": str(exc)}}
    if not rows:
        return {"available": True, "link": link, "rows": [], "subjects": len(subjects),
                "paragraph": validation_paragraph(rows) + " " + _closing(link),
                "summary": {"file": source, "available": True, "sha256": hashlib.sha256(raw).hexdigest(),
                            "rows": 0, "passed": 0}}
    parts: list[str] = []
    if any("case_sha256" in r or "airplane" in r for r in rows):
        for s in subjects:
            parts.extend(_subject_sentences(rows, s, command))
    else:
        parts.append(f"This validation.json does not name the airplane of its rows (it was written by an older "
                     f"tocert; {command} rewrites it), so the rows of this airplane cannot be told apart.")
    others = [r for r in rows if not any(relevant(r, s) for s in subjects)]
    if others:
        k = sum(bool(_get(r, "pass")) for r in others)
        label = "The other" if len(others) < len(rows) else "The"
        parts.append(f"{label} {len(others)} rows check the model's parts and other airplanes; {k} agree.")
        parts.extend(_agreement(others, subject="The model"))
    n_pass = sum(bool(_get(r, "pass")) for r in rows)
    parts.append(f"In all, {n_pass} of {len(rows)} rows over {len(_by_reference(rows))} public references agree "
                 f"within their stated tolerance.")
    parts.append(_closing(link))
    mine = [r for r in rows if any(relevant(r, s) for s in subjects)]
    table = [{"reference": _title(str(_get(r, "reference")), [r], None), "quantity": _get(r, "quantity"),
              "case": _get(r, "case") or "", "unit": _get(r, "unit") or "",
              "expected": _num(_get(r, "expected")), "tocert": _num(_get(r, "tocert")),
              "deviation": _deviation(r), "tolerance": float(_get(r, "tolerance")),
              "passed": bool(_get(r, "pass"))} for r in mine]
    summary = {"file": source, "available": True, "sha256": hashlib.sha256(raw).hexdigest(),
               "rows": len(rows), "passed": n_pass,
               "rows_this_airplane": len(mine), "passed_this_airplane": sum(t["passed"] for t in table)}
    return {"available": True, "link": link, "rows": table, "paragraph": " ".join(parts), "summary": summary,
            "subjects": len(subjects)}


def _num(v: Any) -> float:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else math.nan
