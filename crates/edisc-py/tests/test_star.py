"""Star discrepancies: exact values against independent derivations and scipy."""

from fractions import Fraction

import numpy as np
import pytest

import edisc


def l2_star_squared_exact(pts):
    """Warnock's formula in exact rationals: T^2 = 1/9 - (1/2N) sum (1-x^2)(1-y^2)
    + (1/N^2) sum_ij (1 - max(x_i, x_j))(1 - max(y_i, y_j))."""
    fr = [(Fraction(float(x)), Fraction(float(y))) for x, y in pts]
    n = len(fr)
    single = sum((1 - x * x) * (1 - y * y) for x, y in fr)
    pair = sum((1 - max(a[0], b[0])) * (1 - max(a[1], b[1])) for a in fr for b in fr)
    return Fraction(1, 9) - single / (2 * n) + pair / (n * n)


@pytest.mark.parametrize("pattern,n", [("uniform", 25), ("zaremba", 16), ("grid", 16)])
def test_l2_star_square_is_exact(pattern, n):
    pts = edisc.generate(pattern, n, seed=2)
    got = edisc.star(pts, measures="l2-star")["l2-star"]
    assert got["squared"] == l2_star_squared_exact(pts)


def test_l2_star_of_zaremba_16_is_the_papers_table_1_value():
    got = edisc.star(edisc.generate("zaremba", 16), "l2-star")["l2-star"]
    assert f"{got['value_f64']:.4f}" == "0.0358"


@pytest.mark.parametrize("pattern,n", [("uniform", 2000), ("halton", 1500), ("jittered", 1024)])
def test_l2_star_agrees_with_scipy_within_its_float_error(pattern, n):
    qmc = pytest.importorskip("scipy.stats.qmc")
    pts = edisc.generate(pattern, n, seed=4)
    ours = edisc.star(pts, "l2-star")["l2-star"]
    theirs = qmc.discrepancy(pts, method="L2-star")
    # scipy returns T in floating point: its square sums O(N^2) terms of size <= 1, so its
    # error is a few units of 1e-16 per term after pairwise summation; 1e-12 on T^2 is a
    # generous bound, still far below T^2 itself (about 1e-4 to 1e-6 here).
    assert abs(Fraction(theirs) ** 2 - ours["squared"]) < Fraction(1, 10**12)
    assert ours["squared"] > Fraction(1, 10**8)
    # Ours: the float nearest the exact root.
    assert abs(ours["value_f64"] ** 2 - float(ours["squared"])) <= 4e-16 * float(ours["squared"])


@pytest.mark.parametrize("a", [0.5, 0.25, 0.625, 0.6180339887498949])
def test_linf_star_of_one_point_is_max_a_one_minus_a_squared(a):
    # One point (a, a): D* = max(a, 1 - a^2) (notes, section 6).
    got = edisc.star([(a, a)], "linf-star")["linf-star"]
    fa = Fraction(a)
    assert got["value"] == max(fa, 1 - fa * fa)
    w = got["worst_box"]
    assert w["area"] == Fraction(w["x"]) * Fraction(w["y"])
    assert abs(w["area"] - w["count"]) == got["value"]


def wd_squared_exact(pts):
    """SciPy's wrap-around L2 in exact rationals (notes, section 6):
    WD^2 = -(4/3)^2 + (1/N^2) sum_ij prod_k (3/2 - |d_k| (1 - |d_k|)), d = x_i - x_j."""
    fr = [(Fraction(float(x)), Fraction(float(y))) for x, y in pts]
    n = len(fr)
    total = Fraction(0)
    for a in fr:
        for b in fr:
            p = Fraction(1)
            for k in range(2):
                d = abs(a[k] - b[k])
                p *= Fraction(3, 2) - d * (1 - d)
            total += p
    return -Fraction(16, 9) + total / (n * n)


def test_wraparound_square_is_exact():
    pts = edisc.generate("uniform", 20, seed=6)
    assert edisc.star(pts, "wraparound")["wraparound"]["squared"] == wd_squared_exact(pts)


@pytest.mark.parametrize("name,method", [("centered", "CD"), ("wraparound", "WD"), ("mixture", "MD")])
def test_l2_family_agrees_with_scipy_within_its_float_error(name, method):
    qmc = pytest.importorskip("scipy.stats.qmc")
    pts = edisc.generate("halton", 1500)
    ours = edisc.star(pts, name)[name]
    theirs = qmc.discrepancy(pts, method=method)  # the square, in floating point
    assert abs(Fraction(theirs) - ours["squared"]) < Fraction(1, 10**12)
    assert ours["squared_f64"] == float(ours["squared"])
    assert abs(ours["value_f64"] ** 2 - ours["squared_f64"]) <= 4e-16 * ours["squared_f64"]


def test_all_measures_by_default_and_in_the_order_asked():
    pts = edisc.generate("sobol", 64)
    assert list(edisc.star(pts)) == edisc.STAR_MEASURES
    assert list(edisc.star(pts, ["linf-star", "l2-star"])) == ["linf-star", "l2-star"]
    assert list(edisc.star(pts, "all")) == edisc.STAR_MEASURES
    assert edisc.STAR_MEASURES == ["l2-star", "linf-star", "centered", "wraparound", "mixture"]


def test_unknown_measures_are_refused():
    with pytest.raises(ValueError, match="not known"):
        edisc.star([(0.5, 0.5)], measures="L2")
    with pytest.raises(ValueError, match="no measure"):
        edisc.star([(0.5, 0.5)], measures=[])
