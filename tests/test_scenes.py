"""The scenes: every built-in figure renders, the CSV numbers hold against independent references, users' files.

References share no code with what they check: the periodic load from
mpmath's own ellipk/ellipe with findroot for Delta/L -> m (Eqs.
delta-period-final, p-period-final), the fold branch likewise (Eqs.
Deltafold, pressure-fold), the infinite-sheet amplitudes by mpmath
quadrature of sin(phi) (not the closed form of Eq. elastica-hydro that the
scene evaluates), the deltas of Appendix B by mpmath findroot at 40 digits
(``verify.claims.sec_appendix_b.certified_deltas``, against the scene's
series or float64 roots) and the singular points by the shooting of the
linearised problem (against the collocation's).  Each comparison is against
the error estimate the scene itself reports for the curve: that estimate is
the claim under test.
"""

from __future__ import annotations

import json
import math

import mpmath
import numpy as np
import pytest

from tests.tolerances import report_bad, tol
from verify.__main__ import main as verify_main
from verify.scenes import FIGURES, get, names, run, validate
from verify._blas import single_blas_thread
from verify.scenes.render import read_csv, render
from verify.scenes.user import load, loads

LAMBDA = 2 * math.pi


@pytest.fixture(scope="module", autouse=True)
def _one_blas_thread():
    # as the CLI does: on a shared machine threaded BLAS makes the small factorisations 100x slower
    with single_blas_thread():
        yield


# --------------------------------------------------------------------------- references
def _P_periodic_mp(delta):
    """P(Delta/L) on the periodic branch, L = N pi: findroot on 2(1 - E/K)(m) = delta, then Eq. (p-period-final)."""
    t = mpmath.mpf(float(delta))
    m = mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t)
    K = mpmath.ellipk(m)
    return 4 * K**2 / mpmath.pi**2 + mpmath.pi**2 * (1 - 2 * m) / (4 * K**2)


def _P_fold_mp(Delta, L):
    """P at displacement Delta on the fold branch: findroot on 16 K E/L = Delta, then Eq. (pressure-fold)."""
    D, Lm = mpmath.mpf(float(Delta)), mpmath.mpf(float(L))
    # m in (0, 1): bracket away from the ends, the target is strictly inside
    m = mpmath.findroot(lambda x: 16 * mpmath.ellipk(x) * mpmath.ellipe(x) / Lm - D,
                        (mpmath.mpf("1e-30"), 1 - mpmath.mpf("1e-30")), solver="anderson")
    return 2 - 16 * (2 - m) * mpmath.ellipk(m) ** 2 / Lm**2


def _breather_amplitudes_mp(Delta):
    """|h(0)| and |h(pi/k)| of the infinite sheet's exact fold by quadrature of h' = sin(phi) from -inf."""
    q = mpmath.mpf(float(Delta)) / 8
    k = mpmath.sqrt(1 - q**2)

    def sphi(s):
        return mpmath.sin(4 * mpmath.atan(q * mpmath.sin(k * s) / (k * mpmath.cosh(q * s))))

    # phi ~ exp(-q|s|): start where it is below 10^-(dps + 5)
    n = int((mpmath.mp.dps + 5) * mpmath.log(10) / q / (mpmath.pi / k)) + 1
    nodes = [(j - n) * mpmath.pi / k for j in range(n + 1)]
    h0 = mpmath.quad(sphi, nodes)
    h1 = h0 + mpmath.quad(sphi, [0, mpmath.pi / k])
    return abs(h0), abs(h1)


def _check(curve, ref_fn, idx, what):
    """The scene's own error estimate must bound |value - reference|/|reference| at the points ``idx``."""
    x, y, err = curve["x"][idx], curve["y"][idx], curve["meta"]["error"]
    assert err is not None and err > 0, f"{what}: no error estimate in the CSV"
    want = np.array([float(ref_fn(v)) for v in x])
    msg = report_bad({"x": x}, y, want, err, 0.0)
    assert np.all(np.abs(y - want) <= err * np.abs(want)), f"{what} (model {curve['meta']['model']}):\n{msg}"


# --------------------------------------------------------------------------- the built-in scenes
_QUICK = {}


def _quick(name, tmp_path_factory):
    """Each built-in scene computed once (quick mode) and rendered; shared by the tests of this module."""
    if name not in _QUICK:
        res = run(get(name), quick=True)
        out = tmp_path_factory.mktemp(name)
        png, csv = render(res, out)
        _QUICK[name] = (res, png, csv, read_csv(csv))
    return _QUICK[name]


def test_list(capsys):
    assert verify_main(["scene", "--list"]) == 0
    out = capsys.readouterr().out
    for n in names():
        assert n in out
    # the paper's Figs. 2-10 are built-in scenes, and the primary branch of any model
    assert sorted(get(n).figure for n in names()) == [f"fig{j:02d}" for j in range(2, 11)] + ["primary"]


@pytest.mark.parametrize("name", ["fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10",
                                  "primary"])
def test_builtin_renders(name, tmp_path_factory):
    res, png, csv, parsed = _quick(name, tmp_path_factory)
    with open(png, "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 20_000  # a drawn figure, not an empty canvas
    assert parsed["header"]["scene"] == name
    assert "budget" in parsed["header"]["elapsed_s"]
    assert res.elapsed > 0
    ids = [c.id for c in res.curves]
    assert len(ids) == len(set(ids)) and ids
    for cid, c in parsed["curves"].items():
        meta = c["meta"]
        assert meta["model"], f"{cid}: no model"
        assert meta["error"] is None or (meta["error"] >= 0 and math.isfinite(meta["error"])), (cid, meta)
        assert c["x"].size == meta["points"]
        assert np.all(np.isfinite(c["x"])) and np.all(np.isfinite(c["y"])), cid
    # the panels of the paper's version and of the corrected picture, where the audit found the figure wanting
    keys = [p.key for p in res.panels]
    if name in ("fig02", "fig04", "fig05", "fig08", "fig09"):
        assert any(k.startswith("paper") for k in keys) and any(not k.startswith("paper") for k in keys), keys


@pytest.mark.parametrize("name", ["fig02", "fig04", "fig09"])
def test_odd_point_and_lopsided_branch_marked(name, tmp_path_factory):
    res = _quick(name, tmp_path_factory)[0]
    ids = [c.id for c in res.curves]
    assert any(i.endswith("odd_point") for i in ids), ids
    assert any("lopsided" in i for i in ids), ids
    # the odd point comes before the even one (the toolkit's finding, here from the collocation)
    odd = next(c for c in res.curves if c.id.endswith("odd_point"))
    even = next(c for c in res.curves if c.id.endswith("even_point"))
    assert odd.x[0] < even.x[0]


def test_fig04_numbers(tmp_path_factory):
    parsed = _quick("fig04", tmp_path_factory)[3]
    L = 21 * math.pi  # L/lambda = 10.5
    per = parsed["curves"]["paper_periodic"]
    with mpmath.workdps(30):
        _check(per, lambda dl: _P_periodic_mp(dl * LAMBDA / L), [1, len(per["x"]) // 3, len(per["x"]) // 2],
               "Fig. 4 periodic P")
        # the full problem on the periodic branch (fig4_data) against the exact load
        num = parsed["curves"]["paper_numerics_periodic"]
        _check(num, lambda dl: _P_periodic_mp(dl * LAMBDA / L), [0, len(num["x"]) // 2, -1], "Fig. 4 numerics")
        # the multiple-scale fold branch: its float64 evaluation against mpmath (its *model* error is larger;
        # the generated code's bounds, tests/tolerances.py: m(Delta) then P(m), kappa ~ 1 here)
        fold = parsed["curves"]["paper_fold_ms"]
        rt_m, _ = tol("fold m(Delta)", "fold", "generated")
        rt_p, _ = tol("fold P", "fold", "generated")
        idx = [1, len(fold["x"]) // 2, -1]
        want = np.array([float(_P_fold_mp(v * LAMBDA, L)) for v in fold["x"][idx]])
        # dP/dm is O(1/L^2) while m is O(1): the m error enters P damped; 4 (rt_m + rt_p) bounds both with kappa <= 2
        bound = 4 * (rt_m + rt_p)
        assert np.all(np.abs(fold["y"][idx] - want) <= bound * np.abs(want)), report_bad(
            {"Delta/lambda": fold["x"][idx]}, fold["y"][idx], want, bound, 0.0)


def test_fig07_infinite_sheet_amplitudes(tmp_path_factory):
    parsed = _quick("fig07", tmp_path_factory)[3]
    with mpmath.workdps(25):
        for key, j in (("A0", 0), ("A1", 1)):
            c = parsed["curves"][f"{key}_infinite"]
            n = len(c["x"])
            _check({**c, "y": c["y"] * LAMBDA}, lambda dl: _breather_amplitudes_mp(dl * LAMBDA)[j],
                   [n // 4, n // 2, -1], f"Fig. 7 infinite sheet {key}")


def test_fig10_against_findroot(tmp_path_factory):
    from verify.claims.sec_appendix_b import certified_deltas

    parsed = _quick("fig10", tmp_path_factory)[3]
    for key in ("delta_Delta", "delta_P"):
        c = parsed["curves"][key]
        # the scene picks a cheap model at its tolerance (series or float64 roots), never the reference itself
        assert "mpmath" not in c["meta"]["model"]
        _check(c, lambda r: certified_deltas(float(r))[key], [0, len(c["x"]) // 2, -1], f"Fig. 10 {key}")


@pytest.mark.slow
def test_fig02_against_exact_and_shooting(tmp_path_factory):
    """The collocation on the periodic branch against the exact load; its singular points against the shooting."""
    from verify.scenes import _compute as C

    res = _quick("fig02", tmp_path_factory)[0]
    L = 7 * math.pi
    with mpmath.workdps(30):
        num = res.curve("P_periodic_numerics")
        _check({"x": num.x, "y": num.y, "meta": {"error": num.error, "model": num.model}},
               lambda dl: _P_periodic_mp(dl * LAMBDA / L), [1, len(num.x) // 2, -1], "Fig. 2 numerics")
    shot = C.shooting_points(7)
    for parity in ("odd", "even"):
        c = res.curve(f"P_{parity}_point")
        want = shot[parity][0] / LAMBDA
        assert abs(c.x[0] - want) <= c.error * want, (parity, c.x[0], want, c.error)


# --------------------------------------------------------------------------- validation
_GOOD = {"figure": "fig04", "quantities": ["P"], "x_range": [0.0, 0.3], "L_over_lambda": 7.5, "tolerance": 1e-2}


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"colour": "red"}, "unknown field"),
        ({"L_over_lambda": 0}, "'L_over_lambda' must be > 0"),
        ({"L_over_lambda": -3.5}, "'L_over_lambda' must be > 0"),
        ({"L_over_lambda": 7.3}, "N an odd integer"),
        ({"L_over_lambda": float("nan")}, "'L_over_lambda' must be finite"),
        ({"tolerance": 0}, "'tolerance' must be > 0"),
        ({"tolerance": -1e-3}, "'tolerance' must be > 0"),
        ({"tolerance": 1e-14}, "'tolerance' must lie in"),
        ({"tolerance": float("nan")}, "'tolerance' must be finite"),
        ({"x_range": [0.0, 5.0]}, "'x_range' must satisfy"),
        ({"x_range": [0.2, 0.1]}, "'x_range' must satisfy"),
        ({"x_range": [0.0, float("inf")]}, "'x_range' must be finite"),
        ({"x_range": [0.1]}, "'x_range' must be [lo, hi]"),
        ({"quantities": ["h"]}, "'quantities' for fig04"),
        ({"quantities": []}, "'quantities' must be a non-empty list"),
        ({"figure": "fig11"}, "'figure' must be one of"),
        ({"points": 3}, "'points' must be an integer in [10, 5000]"),
        ({"points": True}, "'points' must be an integer"),
        ({"numerics": "yes"}, "'numerics' must be true or false"),
        ({"name": "../evil"}, "'name' must be"),
        ({"snapshots": [0.1]}, "'snapshots' applies to the profile figures"),
        ({"L": 3.0}, "either field 'L' or field 'L_over_lambda'"),
        ({"budget_s": 0}, "'budget_s' must be > 0"),
        ({"tolerance": "1e-3"}, "'tolerance' must be a number"),
    ],
)
def test_validation_errors(change, field):
    fields = dict(_GOOD, **change)
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]").replace("(", r"\(")):
        validate(fields, where="my.toml")


def test_validation_missing_and_L_in_units():
    with pytest.raises(ValueError, match=r"missing required field\(s\) \['tolerance'\]"):
        validate({k: v for k, v in _GOOD.items() if k != "tolerance"})
    # L in units of lambda/(2 pi): L = 15 pi is L/lambda = 7.5
    s = validate({k: v for k, v in _GOOD.items() if k != "L_over_lambda"} | {"L": 15 * math.pi})
    assert s.L_over_lambda == (7.5,)
    with pytest.raises(ValueError, match="takes no field 'L_over_lambda'"):
        validate({"figure": "fig10", "quantities": ["delta_P"], "x_range": [2, 10], "tolerance": 1e-6,
                  "L_over_lambda": 3.5})
    with pytest.raises(ValueError, match="'snapshots' takes 1 to 8 distinct"):
        validate({"figure": "fig02", "quantities": ["h"], "x_range": [0, 0.3], "tolerance": 1e-6,
                  "L_over_lambda": 3.5, "snapshots": [0.5]})


def test_every_builtin_is_valid_and_within_its_figure():
    for n in names():
        s = get(n)
        spec = FIGURES[s.figure]
        assert spec.tolerance_floor <= s.tolerance <= 0.1
        assert set(s.quantities) <= set(spec.quantities)


def test_files_never_evaluated(tmp_path):
    # a TOML string that would do something if evaluated is only ever a string: rejected as a bad value
    p = tmp_path / "x.toml"
    p.write_text('figure = "fig04"\nquantities = ["__import__(\'os\').system(\'echo hi\')"]\n'
                 'x_range = [0.0, 0.3]\nL_over_lambda = 7.5\ntolerance = 1e-2\n')
    with pytest.raises(ValueError, match="'quantities' for fig04"):
        load(p)
    with pytest.raises(ValueError, match="non-finite number NaN"):
        loads('{"figure": "fig04", "quantities": ["P"], "x_range": [0, 0.3], "L_over_lambda": 7.5, '
              '"tolerance": NaN}', "json")
    with pytest.raises(ValueError, match="not valid TOML"):
        loads("figure = ", "toml")
    q = tmp_path / "x.yaml"
    q.write_text("figure: fig04\n")
    with pytest.raises(ValueError, match=r"must end in .toml or .json"):
        load(q)


# --------------------------------------------------------------------------- a user's scene, end to end
def test_user_scene_toml_end_to_end(tmp_path, capsys):
    f = tmp_path / "my_scene.toml"
    f.write_text(
        "# a sheet the paper does not draw: L/lambda = 7.5, no full-problem numerics\n"
        'figure = "fig04"\n'
        'quantities = ["P"]\n'
        "x_range = [0.0, 0.3]\n"
        "L_over_lambda = 7.5\n"
        "tolerance = 1e-2\n"
        "numerics = false\n"
        "points = 60\n"
        'title = "my scene"\n'
    )
    out = tmp_path / "out"
    assert verify_main(["scene", "--file", str(f), "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "scene my_scene:" in printed and "budget" in printed
    parsed = read_csv(out / "my_scene.csv")
    assert (out / "my_scene.png").stat().st_size > 20_000
    assert parsed["header"]["title"] == "my scene"
    per = parsed["curves"]["corrected_periodic"]
    # at tolerance 1e-2 the leading-order fold branch suffices (L/lambda = 7.5: onset error ~2e-3)
    assert "corrected_fold_ms" in parsed["curves"]
    assert "dispatch" in per["meta"]["model"]
    L = 15 * math.pi
    with mpmath.workdps(30):
        _check(per, lambda dl: _P_periodic_mp(dl * LAMBDA / L), [1, len(per["x"]) // 2, -1], "user scene P")


def test_user_scene_json_end_to_end(tmp_path):
    f = tmp_path / "amps.json"
    f.write_text(json.dumps({"figure": "fig06", "quantities": ["A"], "x_range": [0.0, 0.05],
                             "L_over_lambda": [5.5, 9.5], "tolerance": 2e-2, "points": 30}))
    out = tmp_path / "o"
    assert verify_main(["scene", "--file", str(f), "--out", str(out), "--quiet"]) == 0
    parsed = read_csv(out / "amps.csv")
    assert {"A_periodic_5.5", "A_periodic_9.5", "A0_fold_9.5", "A_odd_5.5"} <= set(parsed["curves"])


def test_cli_bad_input(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text('figure = "fig04"\nquantities = ["P"]\nx_range = [0.0, 0.3]\nL_over_lambda = -2\ntolerance = 1e-2\n')
    assert verify_main(["scene", "--file", str(f)]) == 2
    err = capsys.readouterr().err
    assert "bad.toml" in err and "'L_over_lambda' must be > 0" in err
    assert verify_main(["scene", "fig99"]) == 2
    assert "must be one of" in capsys.readouterr().err
    assert verify_main(["scene"]) == 2


def test_tolerance_below_the_cheap_model_needs_numerics():
    s = validate(dict(_GOOD, tolerance=1e-6, numerics=False))
    with pytest.raises(ValueError, match="set numerics = true"):
        run(s)


# --------------------------------------------------------------------------- figures fit for a talk
_ALL = ["fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10"]
# names of the toolkit's internals that belong in the caption and the CSV, never in the picture
_INTERNAL = ("verify.", "asymptotics.", "_data", "Numerics:", "collocation (", "nodes,", "dispatch")


def _drawn(name, tmp_path_factory):
    """The scene's matplotlib figure (kept open for the tests of this section), and its result."""
    res = _quick(name, tmp_path_factory)[0]
    key = ("fig", name)
    if key not in _QUICK:
        from verify.scenes.render import draw

        _QUICK[key] = draw(res)
    return _QUICK[key], res


def _texts(fig):
    import matplotlib.text

    return [t.get_text() for t in fig.findobj(matplotlib.text.Text) if t.get_text()]


@pytest.mark.parametrize("name", _ALL)
def test_caption_and_csv_carry_the_provenance(name, tmp_path_factory):
    from verify.scenes.render import caption_path

    res, png, csv, parsed = _quick(name, tmp_path_factory)
    cap = caption_path(png)
    assert cap.is_file() and cap.name == f"{name}.caption.md"
    text = cap.read_text()
    for section in ("## Curves", "## Provenance"):
        assert section in text, section
    assert f"scene `{name}`" in text and f"tolerance {res.scene.tolerance:g}" in text
    # every curve with its model and error, every note (the old footnotes) in the caption and in the CSV
    for c in res.curves:
        assert f"| {c.id} |" in text, c.id
    from verify.scenes.render import cite_numbers

    for n in res.notes:
        assert cite_numbers(" ".join(n.split())) in text, n[:60]
    assert parsed["header"]["caption"] == f"{name}.caption.md"
    assert [" ".join(n.split()) for n in res.notes] == parsed["notes"]
    assert "equation numbers" in parsed["header"]


@pytest.mark.parametrize("name", _ALL)
def test_figure_has_no_footnotes(name, tmp_path_factory):
    fig, res = _drawn(name, tmp_path_factory)
    texts = _texts(fig)
    for t in texts:
        assert not any(word in t for word in _INTERNAL), (name, t)
    for n in res.notes:  # the notes are in the caption only
        assert not any(n[:40] in t for t in texts), (name, n[:40])


@pytest.mark.parametrize("name", _ALL)
def test_legends_and_titles_cite_equation_numbers(name, tmp_path_factory, paper_path):
    from verify.paper_index import equation_numbers

    nums = equation_numbers(paper_path)
    fig, res = _drawn(name, tmp_path_factory)
    texts = _texts(fig)
    for t in texts:
        for lab in nums:
            assert f"({lab})" not in t, (name, lab, t)
    # every figure says its symbols in mathtext, and a legend exists where the panel asks for one
    assert any("$" in t for t in texts), name
    for ax, p in zip(fig.axes, res.panels):
        if p.legend and any(c.label and not c.style.get("nolegend") for c in res.curves if c.panel == p.key):
            assert ax.get_legend() is not None, (name, p.key)


@pytest.mark.parametrize("name", _ALL)
def test_axes_hold_their_curves(name, tmp_path_factory):
    fig, res = _drawn(name, tmp_path_factory)
    assert len(fig.axes) == len(res.panels)
    for ax, p in zip(fig.axes, res.panels):
        xlo, xhi = sorted(ax.get_xlim())
        ylo, yhi = sorted(ax.get_ylim())
        for c in (c for c in res.curves if c.panel == p.key):
            x, y = np.asarray(c.x, dtype=float), np.asarray(c.y, dtype=float) + c.offset
            ok = np.isfinite(x) & np.isfinite(y) & ((y > 0) if p.logy else True)
            assert np.all((x[ok] >= xlo) & (x[ok] <= xhi)), (name, c.id, "x", (xlo, xhi), x[ok].min(), x[ok].max())
            assert np.all((y[ok] >= ylo) & (y[ok] <= yhi)), (name, c.id, "y", (ylo, yhi), y[ok].min(), y[ok].max())
        # the legend sits outside the axes (below them): it hides no curve
        leg = ax.get_legend()
        if leg is not None:
            fig.canvas.draw()
            lb, ab = leg.get_window_extent(), ax.get_window_extent()
            assert lb.y1 <= ab.y0 + 1, (name, p.key)


def test_fig04_centre_and_edge_folds_told_apart_and_the_half_fold_law(tmp_path_factory):
    """The lopsided fold against the half-fold law, from the infinite sheet's exact fold in mpmath.

    Diamant & Witten's fold of an infinite sheet has Delta = 8 q and P = 2 - 4 q^2 (here solved for q at 30
    digits, a route apart from the scene's arithmetic); half of a fold of displacement 2 Delta carries Delta.
    """
    res = _quick("fig04", tmp_path_factory)[0]
    rt, _ = tol("fold", "half-fold law", "bvp")
    lop = res.curve("corrected_lopsided_plus")
    sel = lop.x >= 0.1
    assert sel.sum() >= 3
    with mpmath.workdps(30):
        want = []
        for dl in lop.x[sel]:
            q = mpmath.findroot(lambda q: 8 * q - 2 * mpmath.mpf(float(dl)) * 2 * mpmath.pi, 0.1)
            want.append(float(2 - 4 * q**2))
    want = np.array(want)
    assert np.all(np.abs(lop.y[sel] - want) <= rt * np.abs(want)), report_bad({"Delta/lambda": lop.x[sel]}, lop.y[sel],
                                                                              want, rt, 0.0)
    # the centre and the edge folds are drawn with different markers on alternate points
    cen, edg = res.curve("corrected_fold_centre"), res.curve("corrected_fold_edges")
    assert cen.style.get("marker") and edg.style.get("marker") and cen.style["marker"] != edg.style["marker"]
    assert cen.style.get("markevery") != edg.style.get("markevery")
    assert any("half fold" in c.label for c in res.curves if c.panel == "corrected")
    assert any("2 - Delta^2/4" in n for n in res.notes)


def test_fig06_one_legend_scheme_and_the_coinciding_wrinkles(tmp_path_factory):
    fig, res = _drawn("fig06", tmp_path_factory)
    for ax in fig.axes:
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        # colour entries name the length; the style entries name what is drawn, each once
        assert len(labels) == len(set(labels)), labels
        assert any(r"$L/\lambda$ = " in t for t in labels)
        assert sum(t.startswith("wrinkles") for t in labels) == 1, labels
    note = next(n for n in res.notes if n.startswith("Panel (a)"))
    assert "coincide" in note and "spread" in note
    # the wrinkles' P depends on Delta/L alone for L = N pi (Eq. (p-period-final) with n = N): the curves agree
    per = [c for c in res.curves if c.id.startswith("P_periodic_")]
    assert len(per) >= 2
    rt, at = tol("default", "default", "float64")
    for c in per[1:]:
        assert np.allclose(c.y, per[0].y, rtol=4 * rt, atol=at), c.id


# --------------------------------------------------------------------------- scenes on another sheet model
def test_primary_scene_on_the_winkler_sheet(tmp_path_factory):
    """The built-in scene ``primary`` (winkler-hinged, L/lambda = 5.5), quick mode.

    Expected values from independent routes: the odd singular point from the mpmath Taylor route about the
    base state integrated at 20 and 25 digits (verify.references.singular_model), against the solver's mark
    within the grid digits the scene reports; the onset load from the flat state's characteristic determinant
    (verify.references.onset); the stability index along the branch from the second variation at states the
    test solves itself at fixed Delta on either side of the point.
    """
    from asymptotics.model import builtin
    from verify.bvp.primary import primary_state
    from verify.bvp.stability import index
    from verify.references import singular_model as SM
    from verify.references.onset import onset_loads

    res, png, csv, parsed = _quick("primary", tmp_path_factory)
    sheet = builtin("winkler-hinged")
    assert res.scene.model == sheet
    assert "winkler-hinged" in res.panels[0].title
    odd = [c for c in res.curves if c.id.startswith("P_singular_") and "odd" in c.label]
    assert len(odd) == 1
    exact = SM.singular_points(sheet, "5.5", 0.02, dps=20, extra=5, dps_scan=16, scan=8)
    assert len(exact) == 1 and exact[0].parity == "odd"
    D_ex = float(exact[0].Delta_over_lambda)
    assert abs(odd[0].x[0] / D_ex - 1) <= 10 * odd[0].error  # the grid digits the scene claims, with margin 10
    on = [c for c in res.curves if c.id.startswith("P_onset_")]
    assert on[0].y[0] == pytest.approx(float(onset_loads(sheet, L_over_lambda="5.5", count=1)[0].P), rel=1e-15)
    L = 5.5 * LAMBDA
    below, above = (int(index(primary_state(sheet, L, f * D_ex * LAMBDA, ppw=32))) for f in (0.8, 1.2))
    assert (below, above) == (0, 1)
    solid = [c for c in res.curves if c.id.startswith("P_primary_") and c.style["ls"] == "-"]
    assert solid and max(c.x.max() for c in solid) < 1.2 * D_ex  # stable (solid) up to the point only
    assert any(c.id.startswith("P_threshold_") for c in res.curves)  # hinged, L = 11 pi: the envelope's marks
    assert any("winkler-hinged" in c["meta"]["model"] for c in parsed["curves"].values())


def test_model_field_and_option(tmp_path, capsys):
    from asymptotics.model import builtin
    from verify.scenes import with_model

    base = {"figure": "fig04", "quantities": ["P"], "x_range": [0, 0.3], "L_over_lambda": 7.5, "tolerance": 1e-3}
    with pytest.raises(ValueError, match=r"field 'model' for fig04 must be fluid-hinged .* \['primary'\]"):
        validate(dict(base, model="winkler-hinged"))
    assert validate(dict(base, model="fluid-hinged")).model is None  # the paper's model by name
    with pytest.raises(ValueError, match=r"^scene: field 'model': model must be one of"):
        validate(dict(base, model="no-such-model"))
    with pytest.raises(ValueError, match=r"field 'model' must be a built-in model name or a \.toml file, got 3"):
        validate(dict(base, model=3))
    # a model file beside the scene file, named relative to it
    (tmp_path / "w.toml").write_text(builtin("winkler-clamped").text())
    (tmp_path / "s.toml").write_text('figure = "primary"\nquantities = ["P"]\nx_range = [0.0, 0.3]\n'
                                     'L_over_lambda = 3.5\ntolerance = 1e-4\nmodel = "w.toml"\n')
    assert load(tmp_path / "s.toml").model == builtin("winkler-clamped")
    sc = with_model(get("primary"), builtin("fluid-clamped"))
    assert sc.name == "primary-fluid-clamped" and sc.model == builtin("fluid-clamped")
    assert with_model(get("primary"), builtin("winkler-hinged")).name == "primary"
    assert verify_main(["scene", "fig04", "--model", "winkler-hinged", "--out", str(tmp_path)]) == 2
    assert "must be fluid-hinged" in capsys.readouterr().err
    assert verify_main(["scene", "primary", "--param", "a=1", "--out", str(tmp_path)]) == 2
    assert "give --model too" in capsys.readouterr().err
