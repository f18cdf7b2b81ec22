"""The ``tocert`` command line: a thin layer over :mod:`tocert.api` with honest exit codes.

Exit codes: 0 done; 1 internal error; 2 invalid input (one line naming the file, the key path,
the value and what was expected; nothing written); 3 ``run --strict`` and a requirement failed,
``diff --fail-on`` and something of that kind moved, or ``verify`` found a file that differs from
the folder's ``MANIFEST.json``.
Long runs show a progress bar on stderr (step i of n, then figures, HTML and PDF).
"""

from __future__ import annotations

import math
import sys
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from . import __version__
from .cli_progress import ProgressDisplay

if TYPE_CHECKING:
    from collections.abc import Callable

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_FAILED_REQUIREMENT = 0, 1, 2, 3


def _one_line(text: object, limit: int = 400) -> str:
    out = " ".join(str(text).split())
    return out if len(out) <= limit else out[: limit - 1] + "…"


def _fail_input(exc: Exception) -> None:
    click.echo(f"error: {_one_line(exc)}", err=True)
    sys.exit(EXIT_INPUT)


def _fail_internal(exc: BaseException, debug: bool) -> None:
    if debug:
        import traceback

        traceback.print_exc()
    click.echo(f"internal error: {type(exc).__name__}: {_one_line(exc, 300)} (run with --debug for the traceback)",
               err=True)
    sys.exit(EXIT_INTERNAL)


def _guard(func, debug: bool):
    from pydantic import ValidationError

    from .case.loader import CaseError
    from .units import UnitParseError

    try:
        return func()
    except (CaseError, UnitParseError) as exc:
        _fail_input(exc)
    except ValidationError as exc:  # input validated outside the case loader: first error, one line
        err = exc.errors(include_url=False)[0]
        _fail_input(ValueError(f"{'.'.join(map(str, err['loc']))}: {err['msg']}"))
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        sys.exit(130)
    except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence: a message, never a traceback
        _fail_internal(exc, debug)


def _terminate(signum: int, frame: object) -> None:
    """SIGTERM ends the run like Ctrl-C, so temporary report folders are removed on the way out."""
    raise KeyboardInterrupt


debug_option = click.option("--debug", is_flag=True, help="Print the traceback of internal errors.")
format_option = click.option("--format", "formats", default="html,pdf", show_default=True,
                             help="Comma-separated report formats: html, pdf.")


outside_files_option = click.option(
    "--allow-outside-files", is_flag=True,
    help="Accept files a case refers to (AVL geometry, comparison members) outside its folder tree.")


max_points_option = click.option(
    "--max-points", default=None, type=click.IntRange(min=1), metavar="N",
    help="Largest study analysis accepted (sweep grid, chart points, Monte-Carlo samples) [default: 100000].")


def _validated(case: Path, allow_outside_files: bool, max_points: int | None, use_cache: bool = False) -> Any:
    """:func:`tocert.api.load_case`, :func:`tocert.checks.check_files` (the AVL geometry parses) and
    :func:`tocert.checks.check_studies` (sizes, study options); with ``use_cache``, the studies of a case
    whose analyses are in the result cache (:func:`_cached`) are not planned again (their sizes are
    still checked against ``max_points``)."""
    from . import api
    from .checks import MAX_STUDY_POINTS, check_files, check_studies

    c = api.load_case(case, allow_outside_files=allow_outside_files)
    check_files(c)
    check_studies(c, max_points or MAX_STUDY_POINTS, plans=not (use_cache and _cached(c)))
    return c


def _cached(case: Any) -> bool:
    """Whether the result cache holds an entry for ``case`` (:func:`tocert.cache.case_key`: same case file,
    geometry, tocert sources and libraries): it ran, its study plans included, with this very input and code.
    The entry is authenticated only when it is read (a bad one is recomputed, its plans made then)."""
    from .cache import case_key, default_cache

    cache = default_cache()
    return cache is not None and bool(case.sha256) and cache.path(case_key(case)).is_file()


scheduler_timeout_option = click.option(
    "--scheduler-timeout", default=10.0, show_default=True, type=click.FloatRange(min=0.1, max=3600), metavar="S",
    help="Seconds to connect to the --scheduler and hear its handshake (then Dask's connect and TCP timeouts).")


def _check_scheduler(scheduler: str | None, timeout: float) -> None:
    """Exit 2 with "cannot reach the scheduler at ADDRESS" unless a Dask scheduler answers there."""
    if scheduler is None:
        return
    from .checks import SchedulerError, check_scheduler

    try:
        check_scheduler(scheduler, timeout)
    except SchedulerError as exc:
        _fail_input(exc)


class WorkersType(click.ParamType):
    """``--workers``: a count of at least 1, or ``auto`` (:data:`tocert.studies.execution.AUTO`, given as 0)."""

    name = "workers"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> int:
        if isinstance(value, int) and not isinstance(value, bool):
            n = value
        elif isinstance(value, str) and value.strip().lower() == "auto":
            return 0  # tocert.studies.execution.AUTO (not imported here: the command line starts light)
        else:
            try:
                n = int(str(value).strip())
            except ValueError:
                self.fail(f"{value!r}: expected a whole number of at least 1, or 'auto'", param, ctx)
        if n < 1:
            self.fail(f"{value!r}: expected a whole number of at least 1, or 'auto'", param, ctx)
        return n


no_cache_option = click.option(
    "--no-cache", is_flag=True,
    help="Neither read nor write the result and point caches (see `tocert cache info`): simulate everything.")


#: where the commands write without ``-o``: a folder of the working directory that no checkout tracks (the
#: committed ``reports/`` of the repository are regenerated with ``nox -s reports``, which passes ``-o reports``)
DEFAULT_OUTPUT = "tocert-reports"


def output_option(help_text: str | None = None):
    """``--output/-o DIR`` (default :data:`DEFAULT_OUTPUT`), shared by the commands that write folders."""
    return click.option("--output", "-o", default=DEFAULT_OUTPUT, show_default=True,
                        type=click.Path(file_okay=False, path_type=Path), help=help_text)


def _import_pint_without_dask() -> None:
    """Import pint with dask hidden from it, as the first thing a command does.

    When dask is installed, ``pint.compat`` imports ``dask.base`` for pint's dask-array support
    (a third of a second or more), which tocert never uses: its quantities hold floats. The command
    line owns its process, so it imports pint first with ``sys.modules["dask"] = None`` (then
    ``importlib.util.find_spec("dask")`` is ``None``) and removes the mark at once: dask and
    distributed still import normally for ``--scheduler``. A library user's ``import tocert``
    leaves pint alone.
    """
    if "pint" in sys.modules or "dask" in sys.modules:
        return
    sys.modules["dask"] = None  # type: ignore[assignment]
    try:
        import pint  # noqa: F401
    finally:
        del sys.modules["dask"]


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="tocert")
@click.option("--cache-dir", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="Cache folder (results, study points, AVL maps); default $TOCERT_CACHE_DIR, else the user"
                   " cache folder. See `tocert cache info`.")
def main(cache_dir: Path | None) -> None:
    """tocert: take-off performance and FAR/CS-25 certification reports from YAML cases."""
    import os
    import signal

    if cache_dir is not None:  # the environment carries it to the worker processes too
        from .cachedir import ENV_VAR

        os.environ[ENV_VAR] = str(cache_dir.expanduser().absolute())

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _terminate)
    _import_pint_without_dask()
    _announce_kernel_compile()


def _announce_kernel_compile() -> None:
    """Name the one-time compile of the take-off kernel before it starts (numba, cached per machine in the
    cache folder's ``numba/``): the open progress display or log prints it (:func:`tocert.progress.notice`)."""
    from .dynamics import kernel  # layout constants only: numba is imported when the kernel is first used
    from .progress import notice

    kernel.on_compile(lambda seconds: notice("compiling the take-off kernel, once per machine", seconds))


@main.command()
@click.argument("cases", nargs=-1, required=True, type=click.Path(dir_okay=False, path_type=Path))
@output_option("Folder receiving one sub-folder per case.")
@format_option
@click.option("--strict", is_flag=True, help="Exit with code 3 when any requirement fails.")
@click.option("--workers", "-j", default="auto", show_default=True, type=WorkersType(), metavar="N|auto",
              help="Local processes computing the points of study analyses (sweep, sensitivity, RTOW, ...); auto:"
                   " the usable cores, forked for a study of 4 points or more, in-process for fewer; 1: in-process.")
@click.option("--scheduler", default=None, metavar="ADDRESS", help="Dask scheduler for the study points.")
@scheduler_timeout_option
@click.option("--junit", "junit", default=None, type=click.Path(path_type=Path),
              help="Write the compliance audit of the cases as JUnit XML (one test case per row) to a regular file "
                   "or a new path (never a link, device, FIFO or folder), atomically.")
@click.option("--summary-md", "summary_md", default=None, type=click.Path(path_type=Path),
              help="Write a Markdown summary (verdict, counts, headline table, failed items) to a regular file or a "
                   "new path, e.g. $GITHUB_STEP_SUMMARY.")
@no_cache_option
@max_points_option
@outside_files_option
@debug_option
def run(cases: tuple[Path, ...], output: Path, formats: str, strict: bool, workers: int, scheduler: str | None,
        scheduler_timeout: float, junit: Path | None, summary_md: Path | None, no_cache: bool,
        max_points: int | None, allow_outside_files: bool, debug: bool) -> None:
    """Run the analyses of each CASE and write its report to OUTPUT/<case stem>/.

    A case run before (same file, geometry and tocert) is read from the result cache. With
    --junit and --summary-md the audits of all CASES go to one JUnit file and one Markdown file,
    written after the last case.
    """
    from .api import report_case
    from .studies.execution import ExecutionSettings, execution

    fmts = _parse_formats(formats)
    _check_ci_outputs(junit, summary_md)
    # validate every case before running any, so bad input writes nothing; each is loaded once
    loaded = [_guard(lambda c=c: _validated(c, allow_outside_files, max_points, not no_cache), debug)
              for c in cases]
    _check_scheduler(scheduler, scheduler_timeout)
    any_failed = False
    outcomes: list = []
    settings = ExecutionSettings(workers=workers, scheduler=scheduler, use_cache=not no_cache)
    for c, case in zip(cases, loaded, strict=True):
        with ProgressDisplay(start=f"{c.name}: starting") as show, execution(settings):
            outcome = _guard(lambda case=case: report_case(case, output, fmts, progress=show,
                                                           use_cache=not no_cache), debug)
        verdict = "all requirements met" if outcome.all_passed else "REQUIREMENTS NOT MET"
        any_failed |= not outcome.all_passed
        outcomes.append(outcome)
        click.echo(f"{c}: {verdict}; report in {outcome.directory}")
    _results_table([(str(c), o.summary) for c, o in zip(cases, outcomes, strict=True)])
    if junit is not None or summary_md is not None:
        _guard(lambda: _write_ci_outputs(outcomes, junit, summary_md), debug)
    sys.exit(EXIT_FAILED_REQUIREMENT if strict and any_failed else EXIT_OK)


def results_table_rows(summary: dict) -> list[str]:
    """The headline cells of one case for the console: V1, VR, V2 [kt CAS], TODR, ASD [m], the limiting
    items (every failed requirement, one line each, else the met one with the smallest margin in %; then
    the summary's ``limitations``) and the verdict."""
    from .report.document import limiting_items, matrix_rows
    from .report.tables import audit_rows, verdict
    from .report.units import convert

    q = summary.get("quantities", {})

    def cell(name: str, unit: str) -> str:
        v = (q.get(name) or {}).get("value")
        if v is None:
            return "—"
        return f"{convert(v, 'm/s', 'kt'):.1f}" if unit == "kt" else f"{v:,.0f}"

    rows = matrix_rows(audit_rows(summary.get("findings", [])))
    limiting = limiting_items(rows, n=1)
    # every failed requirement gets a line of its own; without any, the one nearest to its limit
    failed = [f for f in limiting if f.get("status") == "fail"]

    def words(f: dict) -> str:
        pct = f.get("margin_pct")
        return f"{f['paragraph']} ({f['scenario']}) {f['status_text']}" + (
            f", margin {pct:+.2f} %" if isinstance(pct, float) and pct == pct else "")

    items = [words(f) for f in (failed or limiting[:1])]
    permitted = summary.get("takeoff_permitted")
    if permitted is False:  # an operating limit of the flight manual (a determination, not a failure)
        items.append(_one_line(str(summary.get("flight_manual_verdict") or "take-off not permitted"), 120))
        for lim in summary.get("limitations", []) or []:
            if isinstance(lim, dict) and lim.get("governs"):
                items.append(_one_line(f"limitation: {lim.get('name')} ({lim.get('paragraph')})", 120))
    item = "\n".join(items) or "—"
    v = verdict(rows)  # the counts of every output (tocert.certification.finding.tally)
    text = f"{'PASS' if v['passed'] else 'FAIL'}: {v['sentence']}"
    if permitted is False:
        text = f"NOT PERMITTED at this mass; {text}"
    return [cell("V_1", "kt"), cell("V_R", "kt"), cell("V_2", "kt"), cell("TODR", "m"), cell("ASD", "m"), item, text]


def _results_table(cases: list[tuple[str, dict]]) -> None:
    """A compact table of the headline results of every case run, on stdout (rich)."""
    import shutil

    from rich.console import Console
    from rich.table import Table

    table = Table(title="tocert run: headline results", title_justify="left", highlight=False)
    for name, justify in (("case", "left"), ("V1 (kt CAS)", "right"), ("VR (kt CAS)", "right"),
                          ("V2 (kt CAS)", "right"), ("TODR (m)", "right"), ("ASD (m)", "right"),
                          ("limiting item", "left"), ("verdict", "left")):
        table.add_column(name, justify=justify)  # type: ignore[arg-type]
    for name, summ in cases:
        table.add_row(Path(name).name, *results_table_rows(summ))
    Console(width=max(100, shutil.get_terminal_size((140, 24)).columns)).print(table)


def _check_ci_outputs(junit: Path | None, summary_md: Path | None) -> None:
    """``--junit`` and ``--summary-md`` must name a regular file or a new path (never a link, a device, a
    FIFO or a folder): checked before any case runs, exit 2 with one line otherwise."""
    from .report.ci import OutputFileError, check_output_file

    try:
        for path, option in ((junit, "--junit"), (summary_md, "--summary-md")):
            if path is not None:
                check_output_file(path, option)
    except OutputFileError as exc:
        _fail_input(exc)


def _write_ci_outputs(outcomes: list, junit: Path | None, summary_md: Path | None) -> None:
    """The JUnit XML and Markdown summary of ``run`` (:mod:`tocert.report.ci`), each written atomically to a
    regular file or a new path (:func:`tocert.report.ci.write_output_file`; anything else: exit 2)."""
    from .report.ci import OutputFileError, junit_xml, summary_markdown, write_output_file
    from .report.render import json_safe

    summaries = [json_safe(o.summary) for o in outcomes]
    try:
        if junit is not None:
            write_output_file(junit, junit_xml(summaries), "--junit")
            click.echo(f"JUnit results in {junit}")
        if summary_md is not None:
            text = summary_markdown([(s, str(o.directory)) for s, o in zip(summaries, outcomes, strict=True)])
            write_output_file(summary_md, text, "--summary-md")
            click.echo(f"Markdown summary in {summary_md}")
    except OutputFileError as exc:
        _fail_input(exc)


def _stdout_is_terminal() -> bool:
    """Whether standard output is a terminal (tests replace this)."""
    try:
        return sys.stdout.isatty()
    except (AttributeError, ValueError):
        return False


def _parse_formats(formats: str) -> tuple[str, ...]:
    from .api import FORMATS

    fmts = tuple(f.strip() for f in formats.split(",") if f.strip())
    bad = [f for f in fmts if f not in FORMATS]
    if bad or not fmts:
        click.echo(f"error: --format {formats!r}: expected a comma-separated list of {', '.join(FORMATS)}", err=True)
        sys.exit(EXIT_INPUT)
    return fmts


@main.command()
@click.argument("cases", nargs=-1, required=True, type=click.Path(dir_okay=False, path_type=Path))
@output_option("Folder receiving the comparison sub-folder.")
@format_option
@click.option("--title", default=None, help="Title of the comparison (default: from the comparison file or the stems).")
@click.option("--name", default=None, help="Sub-folder name (default: the comparison file's stem or compare_A_vs_B).")
@click.option("--workers", "-j", default="auto", show_default=True, type=WorkersType(), metavar="N|auto",
              help="Local processes for the study points of cases not run before and for drawing the figures;"
                   " auto: the usable cores; 1: in-process.")
@no_cache_option
@outside_files_option
@debug_option
def compare(cases: tuple[Path, ...], output: Path, formats: str, title: str | None, name: str | None,
            workers: int, no_cache: bool, allow_outside_files: bool, debug: bool) -> None:
    """Compare CASES side by side (the first is the reference), or run one comparison file.

    Writes OUTPUT/<name>/ with index.html, report.pdf and summary.json: tables of distances per
    segment, V-speeds over VS and extremes, overlaid time histories, and the differences in words.
    Cases run before (tocert run) are read from the result cache instead of being simulated again.
    """
    from .api import compare_cases
    from .case.comparison import is_comparison_file
    from .studies.execution import ExecutionSettings, execution

    fmts = _parse_formats(formats)
    if len(cases) == 1 and not is_comparison_file(cases[0]):
        click.echo(f"error: {cases[0]}: one argument must be a comparison file (top-level key 'comparison');"
                   " otherwise give at least two case files", err=True)
        sys.exit(EXIT_INPUT)
    arg = cases[0] if len(cases) == 1 else list(cases)
    # the study points of cases not run before and the figures on --workers processes
    with ProgressDisplay() as show, execution(ExecutionSettings(workers=workers, use_cache=not no_cache)):
        outcome = _guard(lambda: compare_cases(arg, output, fmts, title=title, name=name, progress=show,
                                               use_cache=not no_cache, allow_outside_files=allow_outside_files),
                         debug)
    click.echo(f"comparison written to {outcome.directory}")
    sys.exit(EXIT_OK)


@main.command()
@click.argument("cases", nargs=-1, required=True, type=click.Path(dir_okay=False, path_type=Path))
@max_points_option
@outside_files_option
@debug_option
def validate(cases: tuple[Path, ...], max_points: int | None, allow_outside_files: bool, debug: bool) -> None:
    """Check each CASE against the schema without simulating.

    Prints every error of every file, one line each (file, key path, value, what was expected),
    then exits with code 2 when there was any.
    """
    from functools import partial

    from .case.comparison import is_comparison_file, load_comparison

    outside = allow_outside_files
    n_errors = 0
    for c in cases:
        if _guard(partial(is_comparison_file, c), debug):
            spec, problems = _input_errors(partial(load_comparison, c, allow_outside_files=outside), debug)
            for f in spec.cases if spec is not None else ():
                problems += _input_errors(partial(_validated, f, outside, max_points), debug)[1]
            ok = f"{c}: valid comparison of {len(spec.cases)} cases" if spec is not None else ""
        else:
            _case, problems = _input_errors(partial(_validated, c, outside, max_points), debug)
            ok = f"{c}: valid"
        for line in problems:
            click.echo(f"error: {line}", err=True)
        if not problems:
            click.echo(ok)
        n_errors += len(problems)
    if n_errors:
        sys.exit(EXIT_INPUT)


def _input_errors(func: Callable[[], Any], debug: bool) -> tuple[Any, list[str]]:
    """``(func(), [])``, or ``(None, one line per input error)`` when it raises a
    :class:`~tocert.case.loader.CaseError` (all the errors it carries) or another input error."""
    from pydantic import ValidationError

    from .case.loader import CaseError
    from .units import UnitParseError

    try:
        return func(), []
    except CaseError as exc:
        return None, [_one_line(e) for e in exc.errors]
    except UnitParseError as exc:
        return None, [_one_line(exc)]
    except ValidationError as exc:
        return None, [_one_line(f"{'.'.join(map(str, e['loc']))}: {e['msg']}") for e in exc.errors(include_url=False)]
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        sys.exit(130)
    except Exception as exc:  # the CLI's last line of defence: a message, never a traceback
        _fail_internal(exc, debug)
        raise  # not reached: _fail_internal exits


@main.command()
@click.option("--output", "-o", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="Write the schema to this file (UTF-8) instead of printing it.")
def schema(output: Path | None) -> None:
    """Print the JSON Schema of case files: every key, with its meaning, unit, range, default and an example.

    Without -o the schema goes to a pipe or a file (tocert schema > FILE); on a terminal the command
    refuses with a hint rather than print 100 kB of JSON.

    Editors with the YAML language server complete and check a case file whose first line is
    ``# yaml-language-server: $schema=<path of the schema file>`` (the shipped cases point to
    docs/tocert-case.schema.json, written by ``tocert schema -o docs/tocert-case.schema.json``).
    """
    from .case.schema import schema_text

    if output is None and _stdout_is_terminal():
        click.echo("error: the schema is about 100 kB of JSON: write it to a file (tocert schema -o FILE) or pipe"
                   " it (tocert schema | less)", err=True)
        sys.exit(EXIT_INPUT)
    text = schema_text()
    if output is None:
        click.echo(text, nl=False)
        return
    try:
        output.write_text(text, encoding="utf-8")
    except OSError as exc:
        click.echo(f"error: --output {str(output)!r}: cannot write the schema ({exc.strerror or exc})", err=True)
        sys.exit(EXIT_INPUT)
    click.echo(f"schema written to {output}")


@main.command()
@click.argument("name", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--like", default="minimal", show_default=True,
              type=click.Choice(["minimal", "a320_200", "prandtlplane_ms1"]),
              help="Starting values: a textbook twin jet, or the required keys of a shipped case.")
def init(name: Path, like: str) -> None:
    """Write NAME.yaml, a commented starter case: every required key with its meaning, unit and an
    example value marked class: estimate. It validates as written; replace the values with your airplane's.
    """
    from .init import InitError, write_starter

    try:
        write_starter(name, like)
    except InitError as exc:
        _fail_input(exc)
    click.echo(f"{name}: starter case written (values from {like}); next: tocert validate {name}")


@main.command()
@click.argument("case", type=click.Path(dir_okay=False, path_type=Path))
@output_option("Folder receiving <case stem>/aero/.")
@outside_files_option
@debug_option
def aero(case: Path, output: Path, allow_outside_files: bool, debug: bool) -> None:
    """Build the AVL ground-effect maps of CASE and write OUTPUT/<stem>/aero/ (maps.csv, contour plots)."""
    from .api import build_aero_outputs

    written = _guard(lambda: build_aero_outputs(case, output, allow_outside_files=allow_outside_files), debug)
    for p in written:
        click.echo(str(p))


@main.command()
@click.argument("case", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--workers", "-j", default="auto", show_default=True, type=WorkersType(), metavar="N|auto",
              help="Local processes computing the points (auto: the usable cores, forked, for 4 points or more;"
                   " 1: in-process).")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Dask scheduler address (tcp://host:8786); overrides --workers.")
@scheduler_timeout_option
@output_option("Folder receiving <case stem>/studies/.")
@click.option("--no-cache", is_flag=True, help="Neither read nor write the point cache (see `tocert cache info`).")
@max_points_option
@outside_files_option
@debug_option
def sweep(case: Path, workers: int, scheduler: str | None, scheduler_timeout: float, output: Path, no_cache: bool,
          max_points: int | None, allow_outside_files: bool, debug: bool) -> None:
    """Run only the study analyses of CASE (sweep, field_length_weight, monte_carlo); write tables and figures."""
    from .report.study_output import checked_study_entries, run_studies
    from .studies.execution import ExecutionSettings

    checked = _guard(lambda: _validated(case, allow_outside_files, max_points), debug)
    _guard(lambda: checked_study_entries(checked), debug)  # before the first progress line (the case loaded once)
    _check_scheduler(scheduler, scheduler_timeout)
    with ProgressDisplay(transient=False, start=f"{case.name}: starting the studies") as bar:
        settings = ExecutionSettings(workers=workers, scheduler=scheduler, use_cache=not no_cache, progress=bar)
        outcome = _guard(lambda: run_studies(checked, output, settings), debug)
    for name, n in outcome.tables.items():
        click.echo(f"{name}: {n} points")
    click.echo(f"{case}: studies in {outcome.directory}")


@main.group()
def cache() -> None:
    """Show or empty the cache folder (analysed cases, study points, AVL maps, unit definitions)."""


def _size(n: int) -> str:
    """``"512 B"``, ``"3.4 MB"``…"""
    if n < 1000:
        return f"{n} B"
    value, prefix = n / 1000, 0
    while value >= 1000 and prefix < 2:
        value, prefix = value / 1000, prefix + 1
    return f"{value:.1f} {('kB', 'MB', 'GB')[prefix]}"


@cache.command("info")
def cache_info() -> None:
    """Print the cache folder, and the entries and size of each of its caches."""
    import os

    from .cachedir import CACHE_KINDS, ENV_VAR, cache_root, cache_usage

    root = cache_root()
    origin = f"${ENV_VAR}" if os.environ.get(ENV_VAR, "").strip() else "user cache folder"
    click.echo(f"cache folder: {root} ({origin})")
    usage = cache_usage(root)
    for u in usage:
        click.echo(f"  {u.kind + '/':9} {u.files:6d} files {_size(u.bytes):>9}  {CACHE_KINDS[u.kind]}")
    click.echo(f"  total     {sum(u.files for u in usage):6d} files {_size(sum(u.bytes for u in usage)):>9}")
    if Path(".tocert-cache").is_dir():
        click.echo("note: ./.tocert-cache/ (where earlier tocert versions cached) is no longer read; delete it")


@cache.command("clear")
@click.argument("kinds", nargs=-1, type=click.Choice(["results", "points", "aero", "render", "pint"]))
def cache_clear(kinds: tuple[str, ...]) -> None:
    """Delete the cached entries of KINDS (results, points, aero, pint; default all of them)."""
    from .cachedir import CACHE_KINDS, cache_root, clear_cache

    freed = clear_cache(cache_root(), kinds or tuple(CACHE_KINDS))
    click.echo(f"cleared {', '.join(kinds or CACHE_KINDS)} in {cache_root()}: {_size(freed)} freed")


@main.command()
@output_option("Folder receiving validation/ (index.html, validation.json).")
@click.option("--references", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="Folder of validation reference files (default: the repository's validation/).")
@click.option("--strict", is_flag=True, help="Exit with code 3 when any row is outside its tolerance.")
@debug_option
def validation(output: Path, references: Path | None, strict: bool, debug: bool) -> None:
    """Compare tocert with the public references of validation/ and write OUTPUT/validation/."""
    from .validation import ReferenceFileError, run_validation

    def go():
        try:
            return run_validation(output, references, progress=lambda ref: click.echo(ref, err=True))
        except ReferenceFileError as exc:  # a bad reference file is an input error (exit 2)
            _fail_input(exc)

    outcome = _guard(go, debug)
    click.echo(f"{outcome.passed} of {len(outcome.rows)} rows within tolerance; report in {outcome.directory}")
    sys.exit(EXIT_FAILED_REQUIREMENT if strict and outcome.passed < len(outcome.rows) else EXIT_OK)


def _parse_tolerances(items: tuple[str, ...]) -> dict[str, float]:
    out: dict[str, float] = {}
    for item in items:
        kind, sep, value = item.partition("=")
        try:
            rel = float(value)
        except ValueError:
            rel = math.nan
        if not sep or not (rel >= 0 and math.isfinite(rel)):
            click.echo(f"error: --tol {_one_line(item, 80)!r}: expected KIND=RELATIVE with KIND an SI unit "
                       "(m, m/s, rad, s, -) or 'default', e.g. m=1e-3", err=True)
            sys.exit(EXIT_INPUT)
        out[kind.strip()] = rel
    return out


@main.command()
@click.argument("old", type=click.Path(path_type=Path))
@click.argument("new", type=click.Path(path_type=Path))
@click.option("--output", "-o", default=None, type=click.Path(file_okay=False, path_type=Path),
              help="Folder receiving diff.json and diff.html (an HTML section of the differences).")
@click.option("--rel-tol", default=None, type=click.FloatRange(min=0),
              help="Relative tolerance of the quantities of every kind without a --tol [default: 1e-4].")
@click.option("--tol", "tols", multiple=True, metavar="KIND=REL",
              help="Relative tolerance of the quantities of one kind (SI unit: m, m/s, rad, s, -); repeatable.")
@click.option("--fail-on", "fail_on", multiple=True, type=click.Choice(["status", "quantity"]),
              help="Exit with code 3 when a requirement (not a plausibility row) changed status, appeared or "
                   "disappeared (status), or a quantity moved (quantity); repeatable.")
@debug_option
def diff(old: Path, new: Path, output: Path | None, rel_tol: float | None, tols: tuple[str, ...],
         fail_on: tuple[str, ...], debug: bool) -> None:
    """What changed from the case report OLD to NEW (report folders or summary.json files).

    Prints every input whose value or provenance changed, every quantity that moved beyond its
    relative tolerance and every requirement whose status or margin changed.
    """
    from .report.diff import DEFAULT_TOLERANCE, DiffInputError, diff_html, diff_reports, load_report
    from .report.render import dump_json, json_safe

    tolerances = _parse_tolerances(tols)
    default = tolerances.pop("default", rel_tol if rel_tol is not None else DEFAULT_TOLERANCE)

    def go():
        try:
            a, b = load_report(old), load_report(new)
        except DiffInputError as exc:
            _fail_input(exc)
        d = diff_reports(a, b, {"__default__": default, **tolerances})
        if output is not None:
            output.mkdir(parents=True, exist_ok=True)
            dump_json(json_safe(d.to_json()), output / "diff.json")
            (output / "diff.html").write_text(diff_html(d), encoding="utf-8")
        return d

    d = _guard(go, debug)
    click.echo(d.text())
    if output is not None:
        click.echo(f"diff written to {output / 'diff.json'} and {output / 'diff.html'}")
    gate = ("status" in fail_on and d.status_changed) or ("quantity" in fail_on and bool(d.quantities))
    sys.exit(EXIT_FAILED_REQUIREMENT if gate else EXIT_OK)


@main.command()
@click.argument("directory", type=click.Path(path_type=Path))
@click.option("--case", "case", default=None, type=click.Path(dir_okay=False, exists=True, path_type=Path),
              help="Also check that the report was produced from this case file (its SHA-256).")
def verify(directory: Path, case: Path | None) -> None:
    """Check a report folder against its MANIFEST.json: every file present, unmodified, none extra.

    Prints one line per difference and exits with code 3 when there is any (0 when intact); a folder
    that cannot be checked (no manifest, a bad manifest, a link, --case not a regular file) is one line,
    exit 2. Nothing below the folder is followed through a symbolic link.
    """
    from .report.manifest import ManifestError, verify_folder

    try:
        problems = verify_folder(directory, case)
    except ManifestError as exc:
        _fail_input(exc)
    except OSError as exc:  # the folder changed while it was read: one line, never a traceback
        _fail_input(ValueError(f"{directory}: cannot be read ({exc.strerror or exc})"))
    for line in problems:
        click.echo(f"{directory}: {line}")
    if problems:
        sys.exit(EXIT_FAILED_REQUIREMENT)
    click.echo(f"{directory}: intact ({'every file matches MANIFEST.json'})")
    sys.exit(EXIT_OK)


if __name__ == "__main__":  # pragma: no cover
    main()
