"""The render cache (tocert/report/render_cache.py): figures and documents are keyed by the data they draw, a
warm write gives the bytes of a fresh one without drawing, a tampered entry is a miss; the comparison's
wording helpers (tocert/report/compare.py)."""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

from tocert.cachedir import caches_disabled
from tocert.codec import EncodeError, digest
from tocert.report import compare
from tocert.report.render import write_documents
from tocert.report.render_cache import RenderCache, _code_node, figure_key


def _draw(values, title: str = "t"):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(2, 1.5))
    ax = fig.add_subplot()
    ax.plot(values)
    ax.set_title(title)
    return fig


def _png(make) -> bytes:
    from tocert.report.figures import figure_png

    return figure_png(make())


@pytest.fixture
def cache(tmp_path) -> RenderCache:
    return RenderCache(tmp_path / "cache")


def test_digest_follows_the_data_not_the_object():
    a = {"x": np.arange(5.0), "t": (1, "a")}
    b = {"x": np.arange(5.0), "t": (1, "a")}
    assert digest(a) == digest(b)
    b["x"][3] = np.nextafter(3.0, 4.0)  # one bit of one float
    assert digest(a) != digest(b)
    assert digest({"png": b"\x89PNG1"}) != digest({"png": b"\x89PNG2"})
    with pytest.raises(EncodeError):
        digest({"f": len})  # a callable without a code hook is not data


def test_figure_key_names_the_function_and_its_data():
    renderer = "r" * 64
    k1 = figure_key(functools.partial(_draw, np.arange(3.0)), 110, renderer)
    assert k1 == figure_key(functools.partial(_draw, np.arange(3.0)), 110, renderer)
    assert k1 != figure_key(functools.partial(_draw, np.arange(4.0)), 110, renderer)
    assert k1 != figure_key(functools.partial(_draw, np.arange(3.0), "other"), 110, renderer)
    assert k1 != figure_key(functools.partial(_draw, np.arange(3.0)), 120, renderer)
    assert k1 != figure_key(functools.partial(_draw, np.arange(3.0)), 110, "s" * 64)
    data = np.arange(3.0)
    same = figure_key(lambda: _draw(data), 110, renderer)
    assert same is not None and same != k1  # a lambda is keyed by its code and what it closes over
    other = np.arange(3.0) + 1
    assert figure_key(lambda: _draw(other), 110, renderer) != same

    class Callable_:
        def __call__(self):
            return _draw(data)

    assert figure_key(Callable_(), 110, renderer) is None  # not a function or a partial: drawn every time
    with pytest.raises(EncodeError):
        _code_node(None, Callable_(), "f")


def test_a_stored_figure_is_not_drawn_again(cache):
    drawn = []

    def draw(make):
        drawn.append(1)
        return _png(make)

    make = functools.partial(_draw, np.linspace(0, 1, 20))
    first = cache.figure(make, draw, 110)
    second = cache.figure(functools.partial(_draw, np.linspace(0, 1, 20)), draw, 110)
    assert first == second and first.startswith(b"\x89PNG") and len(drawn) == 1
    assert (cache.hits, cache.misses) == (1, 1)
    third = cache.figure(functools.partial(_draw, np.linspace(0, 2, 20)), draw, 110)
    assert len(drawn) == 2 and third != first


def test_a_tampered_entry_is_a_miss(cache):
    make = functools.partial(_draw, np.arange(6.0))
    png = cache.figure(make, _png, 110)
    entries = [p for p in (cache.root / "render").rglob("*.bin")]
    assert len(entries) == 1
    blob = entries[0].read_bytes()
    entries[0].write_bytes(blob[:-10] + b"0123456789")
    drawn = []
    again = cache.figure(make, lambda m: drawn.append(1) or _png(m), 110)
    assert drawn == [1] and again == png  # redrawn, and the same bytes


def test_no_cache_writes_nothing(cache):
    with caches_disabled():
        cache.figure(functools.partial(_draw, np.arange(3.0)), _png, 110)
    assert not (cache.root / "render").exists()


def test_documents_are_rendered_once_per_context(tmp_path, monkeypatch):
    """The same template and context write the same HTML and PDF bytes the second time without rendering;
    another context renders again."""
    import jinja2

    import tocert.cache
    from tocert.report import render

    monkeypatch.setattr(tocert.cache, "DEFAULT_ROOT", tmp_path / "cache")
    env = jinja2.Environment(loader=jinja2.DictLoader({"t.html.j2": "<p>{{ x }} {{ png | length }}</p>"}),
                             undefined=jinja2.StrictUndefined)
    monkeypatch.setattr(render, "environment", lambda: env)
    pdfs = []
    monkeypatch.setattr(render, "html_to_pdf", lambda html: pdfs.append(html) or b"%PDF-" + html.encode())

    def write(name: str, context: dict) -> Path:
        d = tmp_path / name
        d.mkdir()
        write_documents("t.html.j2", context, d, ("html", "pdf"), finish=lambda c: {**c, "x": c["x"] + "!"})
        return d

    a = write("a", {"x": "one", "png": b"\x89PNG"})
    b = write("b", {"x": "one", "png": b"\x89PNG"})
    assert len(pdfs) == 1
    assert (a / "index.html").read_bytes() == (b / "index.html").read_bytes() == b"<p>one! 4</p>"
    assert (a / "report.pdf").read_bytes() == (b / "report.pdf").read_bytes()
    c = write("c", {"x": "one", "png": b"\x89PNH"})  # other figure bytes: rendered again
    assert len(pdfs) == 2 and (c / "index.html").read_bytes() == b"<p>one! 4</p>"
    with caches_disabled():
        write("d", {"x": "one", "png": b"\x89PNG"})
    assert len(pdfs) == 3


# ---------------------------------------------------------------- the comparison's wording


def test_near_zero_references_give_a_difference_not_a_percentage():
    assert compare.near_zero(0.9632, 0.05634)  # a clearance: 0.06 m against 0.96 m
    assert compare.near_zero(1.0, 0.0) and compare.near_zero(0.2, -0.1)
    assert not compare.near_zero(2419.0, 2036.0)
    assert compare.difference_text(0.9632, 0.05634, "m") == "Δ +0.907 m"
    assert compare.difference_text(2419.0, 2036.0, "m") == "+18.8 %"
    assert compare.difference_text(math.nan, 1.0, "m") == "—"


def test_labels_are_words_not_identifiers():
    assert compare.label("V_S1g_model") == "VS1g model"
    assert compare.label("tail_clearance_min") == "tail clearance min"
    assert compare.label("V_1") == "V1"


def test_condition_states_the_mass_against_the_case_own_rtow():
    def case(mass, rtow, by="climb"):
        summary = {"quantities": {"MTOW_limited": {"value": rtow, "unit": "kg"}}, "mtow_limited_by": by}
        return compare.ComparedCase(label="X", summary=summary, descriptions={}, mass=mass)

    assert "ABOVE its own regulated take-off mass of 123.0 t, climb (+2.0 t)" in compare.condition(case(125e3, 123e3))
    assert "at its own regulated take-off mass, structural" in compare.condition(case(77e3, 77e3, "structural"))
    assert "below" in compare.condition(case(70e3, 77e3))
    assert "no regulated take-off mass" in compare.condition(
        compare.ComparedCase(label="X", summary={"quantities": {}}, descriptions={}, mass=70e3))


def test_each_case_keeps_its_own_description():
    a = compare.ComparedCase(label="A320", summary={"quantities": {"TODR": {"value": 2036.0, "unit": "m"}}},
                             descriptions={"TODR": "take-off distance required (AEO)"})
    b = compare.ComparedCase(label="MS1", summary={"quantities": {"TODR": {"value": 2419.0, "unit": "m"}}},
                             descriptions={"TODR": "take-off distance required (OEI)"})
    row = next(r for r in compare.quantity_rows([a, b])["distances"] if r["name"] == "TODR")
    assert row["descriptions"] == ["take-off distance required (AEO)", "take-off distance required (OEI)"]
    assert not row["same_description"]
    assert row["diff_text"] == ["+18.8 %"]


def test_renderer_digest_is_stable(tmp_path):
    assert RenderCache(tmp_path).renderer == RenderCache(tmp_path).renderer



def test_figures_drawn_on_forked_workers_are_the_bytes_drawn_here_in_order():
    """tocert/report/draw_pool.py: the PNGs of two forked workers are those of this process, in the given order,
    each counted once as it is done."""
    from tocert.report.draw_pool import MIN_PARALLEL, draw_all

    draws = [functools.partial(_png, functools.partial(_draw, np.linspace(0, k + 1, 20), f"figure {k}"))
             for k in range(MIN_PARALLEL + 1)]
    here = draw_all(draws, 1)
    counted: list[int] = []
    forked = draw_all(draws, 2, counted.append)
    assert forked == here
    assert len(set(here)) == len(here)  # five different figures: the order is checked, not five copies
    assert counted == list(range(1, len(draws) + 1))
