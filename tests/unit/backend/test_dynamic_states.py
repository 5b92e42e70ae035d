"""`backend.dynamic_states`: the quality of a choice of dummies is measured the way the
choice itself is made, and a block whose structural dummies are solved with constant
pivots is not re-chosen along the run."""

from __future__ import annotations

import numpy as np

from pymodelica_lite.backend.dynamic_states import (
    SelectionBlock,
    _block_choice,
    _block_quality,
    _unit_triangular,
)
from pymodelica_lite.structure.graph import DummyLevel


def _dense_block(a: np.ndarray, weights: np.ndarray) -> tuple[SelectionBlock, np.ndarray]:
    """One level: equations 0..m-1, candidates 10..10+n-1, every entry a nonzero."""
    m, n = a.shape
    rows, cols = np.nonzero(np.ones_like(a))
    level = DummyLevel(eqs=tuple(range(m)), candidates=tuple(range(10, 10 + n)),
                       dummies=tuple(range(10, 10 + m)))
    block = SelectionBlock(levels=(level,), weights=(weights,), static=False,
                           entries=((rows, cols, np.arange(len(rows))),))
    return block, a[rows, cols]


def test_the_best_choice_rates_as_the_quality_it_was_chosen_with():
    rng = np.random.default_rng(7)
    der_to_var = [None] * 20
    for trial in range(20):
        a = rng.normal(size=(3, 6))
        weights = rng.choice([1.0, 4.0, 10.0], size=6)
        block, nz = _dense_block(a, weights)
        best, q = _block_choice(block, set(), nz, der_to_var)
        again = _block_quality(block, best, nz[:, None], der_to_var)[0]
        # the same number: a fresh choice is never below the switching threshold at once
        assert again == q, trial


def test_a_worse_choice_rates_lower():
    a = np.array([[1.0, 0.0, 0.01], [0.0, 1.0, 0.0]])
    block, nz = _dense_block(a, np.ones(3))
    der_to_var = [None] * 20
    best, q = _block_choice(block, set(), nz, der_to_var)
    assert best == {10, 11} and q == 1.0
    assert _block_quality(block, {10, 12}, nz[:, None], der_to_var)[0] < 0.02


def test_unit_pivots_in_triangular_order_make_a_fixed_choice():
    # equations 0: R - cos(phi) (R: coefficient 1), 1: r0 - R*l (r0: 1, R: -l),
    # 2: b - a - r0 (b: 1, r0: -1); dummies R, r0, b (variables 5, 6, 7)
    level = DummyLevel(eqs=(0, 1, 2), candidates=(4, 5, 6, 7), dummies=(5, 6, 7))
    nz_of = {0: [(4, 0), (5, 1)], 1: [(5, 2), (6, 3)], 2: [(6, 4), (7, 5)]}
    pivot = np.array([False, True, False, True, False, True])  # the coefficients 1
    assert _unit_triangular([level], nz_of, pivot)
    # the coefficient of r0 a parameter (not a number): no longer known to be nonzero
    pivot[3] = False
    assert not _unit_triangular([level], nz_of, pivot)
    # a loop between two equations: the diagonal alone does not give the determinant
    loop = {0: [(5, 0), (6, 1)], 1: [(5, 2), (6, 3)]}
    two = DummyLevel(eqs=(0, 1), candidates=(5, 6), dummies=(5, 6))
    assert not _unit_triangular([two], loop, np.array([True, False, False, True]))
