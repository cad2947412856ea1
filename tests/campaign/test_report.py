"""The campaign's statistics (examples/campaign/report.py) against published values."""

from __future__ import annotations

import math

import pytest

from campaign import report


def test_spearman_against_a_published_example() -> None:
    # Hours of television a week against IQ, ten people (the worked example of Spearman's rho in
    # Wikipedia's article, after Lehman 2005): rho = -29/165 = -0.175757...
    iq = [106, 100, 86, 101, 99, 103, 97, 113, 112, 110]
    tv = [7, 27, 2, 50, 28, 29, 20, 12, 6, 17]
    assert report.spearman(iq, tv) == pytest.approx(-29 / 165, abs=1e-12)
    # Without ties, the textbook formula 1 - 6 sum d^2 / (n (n^2 - 1)) gives the same.
    d = report.ranks(iq) - report.ranks(tv)
    assert report.spearman(iq, tv) == pytest.approx(1 - 6 * float(d @ d) / (10 * 99), abs=1e-12)


def test_ties_share_their_mean_rank_and_constants_have_no_correlation() -> None:
    assert list(report.ranks([10, 20, 20, 30, 20])) == [1, 3, 3, 5, 3]
    assert report.spearman([1, 2, 3], [5, 5, 5]) is None
    assert report.spearman([1, 2, 3, 4], [1, 4, 9, 16]) == pytest.approx(1.0)  # any monotonic relation
    assert report.spearman([1, 2, 3, 4], [0, 0, 1, 1]) == pytest.approx(math.sqrt(0.8))  # ties: Pearson of ranks


def test_wilson_interval_against_newcombe() -> None:
    # Newcombe (1998), Statistics in Medicine 17, 857-872, table I: 81/263 -> 0.2553 to 0.3662;
    # 15/148 -> 0.0624 to 0.1605; 0/20 -> 0 to 0.1611; 1/29 -> 0.0061 to 0.1718.
    for (x, n), (low, high) in (((81, 263), (0.2553, 0.3662)), ((15, 148), (0.0624, 0.1605)),
                                ((0, 20), (0.0, 0.1611)), ((1, 29), (0.0061, 0.1718))):
        got = report.wilson(x, n)
        assert got[0] == pytest.approx(low, abs=6e-5) and got[1] == pytest.approx(high, abs=6e-5), (x, n, got)


def test_the_interval_of_a_correlation_covers_it_and_narrows_with_n() -> None:
    low, high = report.spearman_interval(0.3, 103)
    assert low < 0.3 < high
    # Fisher's z: atanh(0.3) -+ 1.96 * 1.06 / sqrt(100)
    assert low == pytest.approx(math.tanh(math.atanh(0.3) - 1.959963984540054 * 0.106), abs=1e-12)
    assert report.spearman_interval(0.3, 1003)[1] - report.spearman_interval(0.3, 1003)[0] < high - low
    assert report.spearman_interval(0.3, 3) is None
