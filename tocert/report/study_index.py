"""The study report: one page over the study reports of a folder, read like a results chapter.

``python -m tocert.report.study_index reports/studies`` (run by ``nox -s studies``) reads every
``<folder>/*/summary.json`` written by ``tocert run`` and writes ``<folder>/index.html``: per study,
its title and description, its verdict, the conclusions read off its tables
(:mod:`tocert.studies.conclusions`, nothing typed in) and the links to its full report (figures,
tables, inputs and provenance, FAR 25 audit). The page is written atomically (temporary file, then
renamed) and is byte-reproducible: no date unless ``SOURCE_DATE_EPOCH`` is set.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

from .. import __version__
from .render import build_date, render_html

#: the page written into the study folder
INDEX = "index.html"


def study_entries(folder: Path) -> list[dict[str, Any]]:
    """One entry per study report of ``folder`` (sorted by folder name): title, file, verdict, conclusions."""
    out = []
    for summary_file in sorted(Path(folder).glob("*/summary.json")):
        d = json.loads(summary_file.read_text(encoding="utf-8"))
        findings = d.get("findings", [])
        failed = [f for f in findings if f.get("kind", "requirement") == "requirement" and not f.get("passed")]
        flags = [f for f in findings if f.get("kind") == "plausibility" and not f.get("passed")]
        out.append({"folder": summary_file.parent.name, "title": d["case"]["title"], "file": d["case"]["file"],
                    "sha256": d["case"]["sha256"], "requirements_failed": [f["id"] for f in failed],
                    "plausibility_flags": [f["id"] for f in flags],
                    "conclusions": d.get("conclusions", {}),
                    "pdf": (summary_file.parent / "report.pdf").exists()})
    return out


def write_study_index(folder: Path, title: str = "PrandtlPlane take-off studies") -> Path:
    """Write ``folder/index.html`` over the study reports in ``folder`` and return its path."""
    folder = Path(folder)
    html = render_html("studies.html.j2", title=title, version=__version__, build_date=build_date(),
                       studies=study_entries(folder))
    target = folder / INDEX
    fd, tmp = tempfile.mkstemp(prefix=".tmp-index-", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(html)
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return target


def main(argv: list[str] | None = None) -> int:
    """``python -m tocert.report.study_index FOLDER``: write the study index; exit 2 on a bad folder."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1 or not Path(args[0]).is_dir():
        print("usage: python -m tocert.report.study_index FOLDER (a folder of study reports)", file=sys.stderr)
        return 2
    print(f"study index written to {write_study_index(Path(args[0]))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
