"""The dense local check of a mitigation limit (nes_repro.simulate.local_check)."""

import math

import numpy as np
import pytest

from nes_repro.simulate.limit_search import LimitSettings, search_limit
from nes_repro.simulate.local_check import (
    MAX_ZONE_CELLS,
    ROUNDOFF,
    decide_band,
    dense_points,
    probe_points,
    zone_points,
)
from nes_repro.simulate.seeded_search import grid_step

Q = grid_step(1e-3)


def _cells(k0, pattern):
    """rho on the search grid from cell k0 on, with the verdicts of ``pattern`` (1 = harmful)."""
    return [math.exp((k0 + i) * Q) for i in range(len(pattern))], [bool(int(c)) for c in pattern]


def test_a_clean_transition_is_its_bracket():
    r, h = _cells(100, "00001111")
    check = decide_band(r, h, r[3], r[4], Q)
    assert check.band == (r[3], r[4]) and not check.non_monotone and not check.roundoff_sensitive


def test_an_island_just_above_the_limit_widens_the_band_to_the_cells_around_it():
    # the verdicts measured at eps 0.1: limit x (1 + k 1e-3), k = -1..6 -> 0 0 1 0 0 0 1 1
    r, h = _cells(100, "00100011")
    check = decide_band(r, h, r[1], r[2], Q)
    assert check.non_monotone and check.band == (r[1], r[6])


def test_an_end_that_flips_under_round_off_is_ambiguous_and_flagged():
    r, h = _cells(100, "000111")
    lo, hi = r[2], r[3]
    probes = probe_points(lo, hi)
    check = decide_band(r + probes, h + [True, True], lo, hi, Q)
    assert check.roundoff_sensitive and not check.non_monotone
    assert check.band == (r[1], hi)  # one cell below the ambiguous lower end
    check = decide_band(r + probes, h + [False, False], lo, hi, Q)
    assert check.roundoff_sensitive and check.band == (lo, r[4])


def test_dense_points_skip_what_the_bracket_simulated():
    lo, hi = math.exp(100 * Q), math.exp(101 * Q)
    pts = dense_points(lo, hi, Q, 3, [math.exp(99 * Q), lo, hi])
    assert len(pts) == 5 and all(abs(p / math.exp(99 * Q) - 1) > 1e-9 for p in pts)
    assert probe_points(1.0, 2.0) == [1 + ROUNDOFF, 2 * (1 - ROUNDOFF)]


class _Islands:
    """Harmful above 1.0003 (off the search grid) except on narrow harmless islands, and a
    verdict that a round-off perturbation flips just above one point."""

    def __init__(self, holes=(), fuzzy=None):
        self.holes, self.fuzzy = holes, fuzzy

    def __call__(self, rhos):
        out = []
        for r in rhos:
            h = r > 1.0003 and not any(a < r < b for a, b in self.holes)
            if self.fuzzy is not None and 0 < self.fuzzy - r < 2 * ROUNDOFF * self.fuzzy:
                h = not h
            out.append(h)
        return np.array(out)


def test_the_search_sees_an_island_the_coarse_verification_misses():
    st = LimitSettings(n_verify=8)
    out = search_limit(_Islands(holes=[(1.0018, 1.0048)]), 0.1, 3.0, st, seed=1.0)
    # whichever edge of the island the bisection ends on, the band holds both transitions
    assert out.non_monotone and out.band[0] < 1.0003 and out.band[1] > 1.0048
    plain = search_limit(_Islands(), 0.1, 3.0, st, seed=1.0)
    assert not plain.non_monotone and plain.band == (plain.rho_limit, plain.rho_harmful)


def test_the_search_flags_a_limit_whose_end_flips_under_round_off():
    st = LimitSettings()
    plain = search_limit(_Islands(), 0.1, 3.0, st, seed=1.0)
    fuzzy = search_limit(_Islands(fuzzy=plain.rho_harmful), 0.1, 3.0, st, seed=1.0)
    assert fuzzy.roundoff_sensitive and not plain.roundoff_sensitive
    assert fuzzy.band[1] == pytest.approx(plain.rho_harmful * math.exp(grid_step(st.rtol)), rel=1e-12)


def test_a_clean_transition_needs_no_zone_cells():
    r, h = _cells(100, "0000111")
    dense = dense_points(r[3], r[4], Q, 3, [])
    r2, h2 = r + dense, h + [False] * 3 + [True] * 3
    assert zone_points(r2, h2, r[3], r[4], Q, 3) == []


def test_the_zone_of_an_interleaving_is_closed_by_clean_cells_on_both_sides():
    # harmful at cell 2 below the bracket end and harmless 3 cells above the first harmful:
    # the zone needs 3 clean cells under the lowest harmful and over the highest harmless
    lo, hi = math.exp(100 * Q), math.exp(101 * Q)
    r = [math.exp(k * Q) for k in range(97, 105)]
    h = [bool(int(c)) for c in "01001101"]  # cells 97..104
    need = zone_points(r, h, lo, hi, Q, 3)
    assert [round(math.log(x) / Q) for x in need] == [95, 96, 105, 106]


def test_the_search_closes_an_interleaving_zone_farther_than_the_dense_cells():
    # harmless islands up to 10 cells above the transition, each less than 3 cells from the
    # next: the three dense cells alone would stop inside them
    holes = [(1.0018, 1.0048), (1.0060, 1.0075), (1.0090, 1.0105)]
    st = LimitSettings(n_verify=8)
    out = search_limit(_Islands(holes=holes), 0.1, 3.0, st, seed=1.0)
    seen = sorted(zip(out.scan_rho, out.scan_harmful))
    first_harmful = min(r for r, h in seen if h)
    last_harmless = max(r for r, h in seen if not h)
    assert out.non_monotone and out.band[0] < first_harmful and out.band[1] > last_harmless
    assert last_harmless > 1.0090 and out.band[1] > 1.0105
    # closed by three clean cells on each side
    assert all(h for r, h in seen if last_harmless < r <= out.band[1])
    below = [h for r, h in seen if out.band[0] * 0.996 < r < first_harmful]
    assert below[-3:] == [False, False, False]


def test_the_zone_stops_at_its_cap():
    lo, hi = 1.0, math.exp(Q)
    far = math.exp((MAX_ZONE_CELLS + 5) * Q)
    below = [math.exp(-j * Q) for j in (1, 2)]
    need = zone_points([lo, hi, far, *below], [False, True, False, False, False], lo, hi, Q, 3)
    assert need == []  # the harmless point lies beyond the cap above: nothing more to run
