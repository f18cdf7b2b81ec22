"""The report of one case, built from the analysed pipeline :class:`~tocert.pipeline.Context`.

:func:`build_case_report` gathers what the template ``templates/report.html.j2`` shows (results,
compliance audit, figures, step tables, inputs with provenance, assumptions) and the
machine-readable ``summary.json``; :func:`write_case_report` writes them with the trajectory and
table CSVs into a folder. The report reads the case itself only through
:func:`tocert.report.tables.case_inputs`; everything else comes from the step results.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

from .. import __version__
from ..certification.evidence import figure_key
from ..pipeline import Context, StepResult
from ..steps.takeoff import Trajectory
from . import document, figures, tables, validation_status
from .drawing import Drawing, drawing
from .manifest import tocert_commit
from .render import build_date, dump_json, json_safe, render_html, write_documents
from .units import TRAJECTORY_UNITS

__all__ = [
    "ASSUMPTIONS",
    "RESEARCH_ANALYSES",
    "CaseReport",
    "build_case_report",
    "document_context",
    "render_figures",
    "report_context",
    "step_figures",
    "step_title",
    "summary",
    "validation_context",
    "write_case_report",
    "write_trajectory_csv",
]

#: a figure to draw: (step name, caption, function returning a matplotlib Figure)
FigureItem = tuple[str, str, Callable[[], Any]]

#: the analyses of the thesis' research (optimal VR, δeR grids, elevator techniques after lift-off): open-loop
#: studies the report shows in its annex "Research studies (not part of the substantiation)", after the appendices
RESEARCH_ANALYSES = ("elevator_optimisation", "rotation_study")


def is_research(name: str) -> bool:
    """Whether the analysis ``name`` (``rotation_study``, ``sweep[14]``…) is a research study
    (:data:`RESEARCH_ANALYSES`)."""
    return name.split("[", 1)[0] in RESEARCH_ANALYSES

#: limitations every report states; steps add their own (:func:`_assumptions`)
ASSUMPTIONS = (
    "Rigid airplane in the longitudinal plane; the CG moves on the compressed-gear geometry (eqs 2.13-2.14 "
    "[Bianchi-MSc]). Where a main-gear strut stroke is given, the tail-strike geometry (the pilot's attitude "
    "protection, the tail-strike event, the tail clearance) rides on a linear strut extending with the "
    "main-gear unloading, from the compressed to the extended gear.",
    "Coulomb friction with constant μ per phase (eq 2.2 [Bianchi-MSc]); thrust along the body axis.",
    "Speeds in FAR terms are calibrated airspeeds (CAS); the simulation integrates true and ground speeds.",
    "Distances are those of the main-gear contact point from brake release; the screen height is the "
    "main-gear height above the runway.",
    "The elevator command is the pilot's pitch command, positive nose-up.",
    "Margins: value − limit for lower bounds, limit − value for upper bounds; a requirement passes "
    "when its margin is not below −1e-6 in SI units (no rounding). References are keys of the "
    "bibliography (docs/references.md).",
    "Results rest on the inputs of class 'estimate' listed in the inputs table as much as on the "
    "published ones; an auditor should weigh each finding against the provenance of its inputs.",
)


# ---------------------------------------------------------------- what steps hand the report
# A step hands data: quantities, findings, trajectories and its record; the report draws the record's
# tables, figures and summary entries (:mod:`.drawing`).


def _drawings(ctx: Context, report_order: bool = False) -> dict[str, Drawing]:
    """The drawing of every analysis that ran, by name, run order; with ``report_order``, in the order of the
    report: the analyses of the substantiation in run order, then the research studies (:func:`is_research`)
    in run order, so that the figures are numbered as they are read."""
    names = list(ctx.results)
    if report_order:
        names = [n for n in names if not is_research(n)] + [n for n in names if is_research(n)]
    return {name: drawing(ctx.results[name]) for name in names}


def _summary_extras(result: StepResult) -> dict[str, Any]:
    """Entries a step adds to the top level of ``summary.json`` (drawn from its record)."""
    return dict(drawing(result).summary)


def _assumptions(result: StepResult) -> list[str]:
    """Limitations a step adds to the report's assumptions."""
    return list(result.assumptions)


def _warnings(result: StepResult) -> list[str]:
    """Warnings a step raises for the report."""
    return list(result.warnings)


def _trajectories(ctx: Context) -> dict[str, Trajectory]:
    """Every simulated take-off of the run, by name (later steps win on equal names)."""
    out: dict[str, Trajectory] = {}
    for result in ctx.results.values():
        out.update(result.trajectories)
    return out


def _descriptions(ctx: Context) -> dict[str, str]:
    """Description of every result quantity, by name."""
    return {name: q.description for r in ctx.results.values() for name, q in r.quantities.items()}


# ---------------------------------------------------------------- summary, figures, context


def summary(ctx: Context) -> dict[str, Any]:
    """The machine-readable summary of a case (``summary.json``), SI units."""
    quantities: dict[str, dict] = {}
    findings: list[dict] = []
    extra: dict[str, Any] = {}
    for result in ctx.results.values():
        for name, q in result.quantities.items():
            quantities[name] = q.to_json()
        findings.extend(f.to_json() for f in result.findings)
        extra.update(_summary_extras(result))
    case = tables.case_inputs(ctx.case, ctx.problem)
    out = {
        "tocert_version": __version__,
        "case": {"file": case.file, "sha256": case.sha256, "title": case.title},
        "quantities": quantities,
        "findings": findings,
    }
    out.update(extra)
    # the design analyses' sentences (pitch_authority, cg_envelope), all of them
    design = [s for r in ctx.results.values() for s in _summary_extras(r).get("design_findings", [])]
    if design:
        out["design_findings"] = design
    # every input with its value and provenance, as the report's inputs table (read by `tocert diff`)
    out["inputs"] = [dict(r) for r in case.rows]
    # the sentences read off each study table (tocert.studies.conclusions), by table name
    conclusions = {name: list(frame.attrs["conclusions"]) for d in _drawings(ctx).values()
                   for name, frame in d.tables.items() if frame.attrs.get("conclusions")}
    if conclusions:
        out["conclusions"] = conclusions
    return out


def step_title(ctx: Context, name: str) -> str:
    """The title of an analysis that ran (its name when it has none); a study listed with a ``title:`` of its own
    (the sweeps of a case: ``sweep``, ``sweep[13]``) by that title before its parenthesis ("Take-off weight
    sweep"), so that the contents do not list three "Parametric sweep"."""
    result = ctx.results.get(name)
    title = (result.title if result is not None and result.title else "") or name
    own = _own_title(ctx, name)
    return own or title


def _own_title(ctx: Context, name: str) -> str:
    """The ``options.title`` of the entry of ``analyses:`` that ran under ``name`` (``step`` or ``step[i]``)."""
    m = re.fullmatch(r"(?P<step>[A-Za-z_]\w*)(?:\[(?P<i>\d+)\])?", name)
    entries = list(getattr(getattr(ctx.case, "model", None), "analyses", None) or [])
    if m is None or not entries:
        return ""
    if m.group("i") is not None:
        i = int(m.group("i"))
        entry = entries[i] if i < len(entries) else None
    else:
        entry = next((e for e in entries if getattr(e, "step", None) == m.group("step")), None)
    options = getattr(entry, "options", None) or {}
    title = options.get("title") if isinstance(options, dict) else getattr(options, "title", None)
    return str(title).split(" (")[0].strip() if title else ""


def step_figures(ctx: Context, drawings: dict[str, Drawing] | None = None) -> list[FigureItem]:
    """Every figure of a case as (step name, caption, function returning a Figure), report order.

    The time histories of all simulated take-offs come first, then each step's own figures (drawn
    from its record) in the order the steps ran.
    """
    drawings = _drawings(ctx) if drawings is None else drawings
    allowances = _allowances({n: q.to_json() for r in ctx.results.values() for n, q in r.quantities.items()})
    out: list[FigureItem] = [("trajectories", caption, make)
                             for caption, make in figures.trajectory_figures(_trajectories(ctx), allowances=allowances)]
    for name, d in drawings.items():
        out.extend((name, caption, make) for caption, make in d.figures)
    return out


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in text.lower()).strip("-")[:60]


def render_figures(items: Iterable[FigureItem], progress: Callable[[str], None] | None = None) -> list[dict]:
    """Draw figures to PNG: one dict per figure with number, anchor id, key (the evidence key of a
    :class:`~tocert.certification.evidence.FigureCaption`, else ``""``), caption, step and PNG bytes.

    A figure drawn before from the same data by the same program is read from the render cache
    (:mod:`tocert.report.render_cache`); the others are drawn on the run's local workers
    (:func:`tocert.report.draw_pool.draw_all`, the processes of ``--workers``), ``progress`` told
    ``figure k/n`` as each is done.
    """
    from ..studies.execution import current_session
    from .draw_pool import draw_all
    from .render_cache import render_cache

    items = list(items)
    cache = render_cache()
    keys = [cache.figure_entry(make, figures.FIGURE_DPI) if cache is not None else None for _, _, make in items]
    pngs = [cache.read(key) if cache is not None else None for key in keys]
    todo = [k for k, png in enumerate(pngs) if png is None]
    hits = len(items) - len(todo)

    def told(count: int) -> None:
        if progress:
            progress(f"figure {hits + count}/{len(items)}")

    if progress and hits:
        progress(f"figure {hits}/{len(items)} (cached)")
    drawn = draw_all([_png_of(items[k][2]) for k in todo], current_session().workers, told)
    for k, png in zip(todo, drawn, strict=True):
        pngs[k] = png
        if cache is not None:
            cache.write(keys[k], png)
    return [{"number": k, "id": f"fig-{k}-{_slug(caption)}", "key": figure_key(caption), "caption": caption,
             "step": step, "png": png}
            for k, ((step, caption, _), png) in enumerate(zip(items, pngs, strict=True), start=1)]


def _png_of(make: Callable[[], Any]) -> Callable[[], bytes]:
    """A function drawing the figure ``make()`` to PNG (:func:`figures.figure_png`), axis offsets off."""
    def draw() -> bytes:
        with matplotlib.rc_context({"axes.formatter.useoffset": False}):  # no "1e-5+1.09999" axis offsets
            return figures.figure_png(make())
    return draw


def validation_context(ctx: Context, output: Path | None) -> dict[str, Any]:
    """The "Model validation" section of a case written into ``output/<case>/``.

    Read from ``output/validation/validation.json`` (:mod:`.validation_status`; the suite is never
    run here); without ``output`` or that file, the section says that the suite has not been run
    into the folder and how to run it.
    """
    case = tables.case_inputs(ctx.case, ctx.problem)
    subject = validation_status.Subject(case.file, case.sha256, ctx.problem.airplane.name)
    path = (output / validation_status.VALIDATION_JSON) if output is not None else None
    return validation_status.validation_section(path, [subject])


def report_context(ctx: Context, summ: dict[str, Any], progress: Callable[[str], None] | None = None,
                   validation: dict[str, Any] | None = None) -> dict[str, Any]:
    """Everything the report template shows (see ``templates/report.html.j2``).

    Parameters
    ----------
    ctx : the analysed case
    summ : its :func:`summary`
    progress : told ``figure k/n`` while the figures are drawn
    validation : the "Model validation" section (:func:`validation_context`; default: the suite
        has not been run into the output folder)
    """
    case = tables.case_inputs(ctx.case, ctx.problem)
    p = ctx.problem
    drawings = _drawings(ctx, report_order=True)
    figs = render_figures(step_figures(ctx, drawings), progress)
    figure_ids: dict[str, tuple[int, str]] = {}
    for f in figs:
        if f["key"]:
            figure_ids.setdefault(f["key"], (f["number"], f["id"]))
    table_names = [n for d in drawings.values() for n in d.tables]
    evidence = [{**f.to_json(), "evidence_id": f.evidence_id} for r in ctx.results.values() for f in r.findings]
    findings = document.matrix_rows(tables.audit_rows(evidence, figure_ids, table_names))
    steps = [{"name": name, "title": step_title(ctx, name)} for name in ctx.results]
    step_tables = []
    for step, d in drawings.items():
        for name, frame in d.tables.items():
            step_tables.append({"name": name, "step": step, "table": tables.frame_table(frame),
                                "csv": f"data/{name}.csv", "conclusions": list(frame.attrs.get("conclusions", []))})
    inputs = case.rows
    assumptions = list(ASSUMPTIONS)
    for result in ctx.results.values():
        assumptions.extend(_assumptions(result))
    assumptions = list(dict.fromkeys(assumptions))  # two studies stating the same limitation: said once
    s = p.settings
    descriptions = _descriptions(ctx)
    verdict = tables.verdict(findings)
    validation = validation if validation is not None else validation_context(ctx, None)
    provenance = tables.provenance_counts(inputs)
    commit, modified = tocert_commit()
    ref = tables.stall_reference(summ["quantities"])
    trajectories = _trajectories(ctx)
    allowances = _allowances(summ["quantities"])
    return {
        "title": case.title, "description": case.description, "version": summ["tocert_version"],
        "design_findings": list(summ.get("design_findings", [])),
        # the limits of the case's own take-off as determinations (flight_manual): a mass above a limit is
        # "not permitted", which is not a failure of the data
        "takeoff_permitted": summ.get("takeoff_permitted"),
        "flight_manual_verdict": str(summ.get("flight_manual_verdict", "")),
        "commit": commit or "", "commit_modified": bool(modified),
        "document": document.document_control(case.document, build_date()),
        "case_file": case.file, "sha256": case.sha256, "airplane": p.airplane.name,
        "air": p.env.air, "env": p.env, "build_date": build_date(),
        "solver": f"solve_ivp {s.method}, rtol {s.rtol:g}, atol {s.atol:g}, max step {s.max_step:g} s, "
                  f"output every {s.output_interval:g} s",
        "steps": steps,
        "results": tables.result_tables(summ["quantities"], descriptions, case.runway_conditions,
                                        p.env.condition),
        "headline": document.headline(summ["quantities"], descriptions),
        "limiting": document.limiting_items(findings),
        "confidence": document.confidence(provenance, summ["quantities"], descriptions, verdict, validation),
        "method": document.METHOD,
        "pilot_inputs": [r for r in inputs if r["key"].startswith(("pilot.", "performance."))],
        "analyses": _analyses(ctx, drawings, figs, ref),
        "runs": [{"name": name, "display": document.display_name(name), "outcome": tr.message,
                  "completed": tr.completed, "segments": document.trajectory_segments(
                      tr.frame, allowances.get(name))} for name, tr in trajectories.items()],
        "trajectory_figures": [f for f in figs if f["step"] == "trajectories"],
        "findings": findings, "verdict": verdict, "figures": figs,
        "step_tables": step_tables, "inputs": inputs, "provenance": provenance,
        # appendix A.2-A.3: the settings without a source, each analysis of `analyses:` in one row
        "settings": document.settings_rows(r for r in inputs if not r["source"] and not r["class"]),
        "estimate_keys": [r["key"] for r in inputs if r["class"] == "estimate"],
        "outcomes": {name: tr.message for name, tr in trajectories.items()},
        "warnings": [w for r in ctx.results.values() for w in _warnings(r)],
        "assumptions": assumptions,
        "validation": validation,
        "all_passed": verdict["passed"],
        "bibliography": [], "data_files": [],
    }


def _allowances(quantities: dict[str, Any]) -> dict[str, float]:
    """The FAR 25.109(a) allowance [m] added after the stop of each rejected take-off ``RTO_<tag>``
    (the ``allowance_<tag>`` quantity of the accelerate-stop step)."""
    out = {}
    for name, q in quantities.items():
        if name.startswith("allowance_") and q.get("value") is not None and q.get("unit") == "m":
            out[f"RTO_{name[len('allowance_'):]}"] = float(q["value"])
    return out


def _analyses(ctx: Context, drawings: dict[str, Drawing], figs: list[dict],
              ref: tuple[str, float] | None) -> list[dict[str, Any]]:
    """The detailed results of each analysis that ran: its quantities, tables and figures, in the order of
    ``drawings`` (:func:`_drawings`), each marked ``research`` when it belongs in the annex."""
    out = []
    for name in drawings:
        result = ctx.results[name]
        tables_of = drawings[name].tables
        out.append({
            "name": name, "title": step_title(ctx, name), "research": is_research(name),
            "quantities": document.quantity_rows(result.quantities, ref),
            "tables": [{"name": t, "title": document.display_name(t), "csv": f"data/{t}.csv",
                        "table": document.display_table(frame),
                        "conclusions": list(frame.attrs.get("conclusions", []))}
                       for t, frame in tables_of.items()],
            "figures": [f for f in figs if f["step"] == name],
            "charts_first": drawings[name].charts_first,
            "runs": list(result.trajectories),
        })
    return out


# ---------------------------------------------------------------- the report folder


@dataclass(frozen=True)
class CaseReport:
    """A case's report, ready to write.

    Attributes
    ----------
    ctx : the analysed case (its trajectories and tables become CSVs)
    summary : ``summary.json`` before JSON clean-up (NaN kept)
    context : the template context (:func:`report_context`)
    """

    ctx: Context
    summary: dict[str, Any]
    context: dict[str, Any]

    @property
    def all_passed(self) -> bool:
        """Whether every requirement of the audit is met."""
        return bool(self.context["all_passed"])


def build_case_report(ctx: Context, progress: Callable[[str], None] | None = None,
                      output: Path | None = None) -> CaseReport:
    """Summary and template context of an analysed case; draws its figures (``progress``: per figure).

    ``output`` is the folder the report folder is written into: its ``validation/validation.json``
    (when there is one) gives the "Model validation" section and the ``validation`` entry of
    ``summary.json`` (file, its SHA-256 and the row counts; not a result quantity).
    """
    summ = summary(ctx)
    validation = validation_context(ctx, output)
    summ["validation"] = validation["summary"]
    context = report_context(ctx, summ, progress, validation)
    # a study (a case that extends a base case): its cover states the base case's verdict, not its own
    from .study_index import study_cover
    context["study"] = study_cover(ctx.case.path, output) if ctx.case.root is not None else None
    return CaseReport(ctx, summ, context)


def write_trajectory_csv(traj: Trajectory, path: Path) -> None:
    """A take-off's time history as CSV, SI units in the column headers (``x_gear [m]``)."""
    units = TRAJECTORY_UNITS
    frame = traj.frame.rename(columns={c: f"{c} [{units[c]}]" if units.get(c) else c for c in traj.frame.columns})
    frame.to_csv(path, index=False, float_format="%.9g")


def write_case_report(report: CaseReport, directory: Path, formats: Iterable[str],
                      stage: Callable[[str], None] | None = None) -> None:
    """Write ``summary.json``, ``data/`` and the report ``formats`` (``html``, ``pdf``) into ``directory``.

    ``data/`` holds ``<take-off>.csv`` per simulated take-off and ``<table>.csv`` per step table
    (also ``.parquet`` for study tables). ``stage`` is told ``HTML`` and ``PDF`` as each starts.
    """
    formats = tuple(formats)
    dump_json(json_safe(report.summary), directory / "summary.json")
    data = directory / "data"
    data.mkdir()
    for result in report.ctx.results.values():
        for name, traj in result.trajectories.items():
            write_trajectory_csv(traj, data / f"{name}.csv")
        for name, table in drawing(result).tables.items():
            table.to_csv(data / f"{name}.csv", index=False, float_format="%.9g")
            if table.attrs.get("parquet"):  # study tables (tocert/studies/analyses.py): also Parquet
                table.to_parquet(data / f"{name}.parquet", index=False)
    write_documents("report.html.j2", {**report.context, "data_files": document.data_files(directory)}, directory,
                    formats, stage, finish=with_bibliography)


def with_bibliography(context: dict[str, Any]) -> dict[str, Any]:
    """The template context with the bibliography entries of every key the report cites (the template
    is rendered once without them to find the keys)."""
    text = render_html("report.html.j2", **context)
    return {**context, "bibliography": document.bibliography(document.cited_keys(text))}


def document_context(context: dict[str, Any], directory: Path) -> dict[str, Any]:
    """The template context with the appendices that need the written folder and the rendered text:
    the data files of ``directory/data`` with their SHA-256, and the bibliography entries of every
    key the report cites (:func:`with_bibliography`)."""
    return with_bibliography({**context, "data_files": document.data_files(directory)})
