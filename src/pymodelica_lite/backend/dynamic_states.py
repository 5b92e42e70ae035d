"""Numeric state selection among the structurally valid dummy-derivative choices.

Consumes the structural state selection (`StateSelection.levels`: for each level of
differentiated equations, the candidate derivatives and the structural choice) and the
residuals as CasADi expressions of every graph variable; produces, at a given point of
the solution, the dummy derivatives whose Jacobian block is best conditioned.

Mattsson & Söderlind (1993) choose the dummies of each level as columns of the Jacobian
of that level's equations with respect to its candidates that form a nonsingular block;
this is done here by pivoted Gram–Schmidt (largest remaining column first), column norms
scaled by stateSelect (a `prefer` variable is kept as a state unless the alternative is
much better conditioned; `always` never becomes a dummy). The simulator asks for the best
choice after initialization and along the solution, and switches the state set when the
current one degrades (as for the pendulum, whose good states change along a swing).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from ..structure.graph import DummyLevel, IncidenceGraph, StateSelection

_WEIGHT = {0: 1e6, 1: 10.0, 2: 1.0, 3: 0.1, 4: 0.0}  # by StateSelect: never .. always


class StateSelector:
    def __init__(self, graph: IncidenceGraph, selection: StateSelection, residual: ca.SX,
                 var_syms: list, p_sym: ca.SX, c_sym: ca.SX, t: ca.SX) -> None:
        self.graph = graph
        self.structural = selection
        self.levels = selection.levels
        v = ca.vertcat(*var_syms)
        self.f_jac = ca.Function("selection_jacobian", [v, p_sym, c_sym, t],
                                 [ca.jacobian(residual, v)])
        self.der_to_var = graph.der_to_var()

    @property
    def switchable(self) -> bool:
        return any(len(lv.candidates) > len(lv.dummies) for lv in self.levels)

    def _weight(self, d: int) -> float:
        """How much a candidate derivative d should become a dummy (the variable whose
        derivative it is stops being a state)."""
        j = self.der_to_var[d]
        pr = self.graph.priority(j) if j is not None and self.graph.state_priority else 2
        w = _WEIGHT.get(int(pr), 1.0)
        if j is not None and self.der_to_var[j] is not None:
            # d is the derivative of a derivative variable: making it the dummy keeps the
            # original variables as states (x, vx rather than x, der(x))
            w *= 10.0
        return w

    def valid(self, dummies: tuple[int, ...]) -> bool:
        """States must be variables of the model, not derivatives of them: the integrator
        form x' = xd cannot have der(x) both as a state and as x's derivative."""
        return all(self.der_to_var[j] is None for j in self.selection(dummies).states)

    def choose(self, values: np.ndarray, p, c, t) -> tuple[tuple[int, ...], float]:
        """The best dummies at this point and the worst pivot ratio of that choice."""
        jac = np.array(self.f_jac(values, p, c, t).full())
        chosen_levels: list[tuple[int, ...]] = []
        quality = 1.0
        prev: tuple[int, ...] | None = None
        for lv in self.levels:
            if prev is None:
                cands = list(lv.candidates)
            else:
                # the candidates of a lower level: the integrals of the chosen dummies above
                cands = [self.der_to_var[d] for d in prev if self.der_to_var[d] is not None]
                cands = [c_ for c_ in cands if c_ in lv.candidates] or list(lv.candidates)
            block = jac[np.ix_(list(lv.eqs), cands)]
            picked, q = _pivoted(block, [self._weight(d) for d in cands], len(lv.dummies))
            chosen = tuple(sorted(cands[k] for k in picked))
            chosen_levels.append(chosen)
            quality = min(quality, q)
            prev = chosen
        return tuple(sorted(d for lv in chosen_levels for d in lv)), quality

    def quality_of(self, dummies: tuple[int, ...], values, p, c, t) -> float:
        """The pivot quality (0: singular, 1: orthogonal) of a given choice."""
        jac = np.array(self.f_jac(values, p, c, t).full())
        q = 1.0
        ds = set(dummies)
        for lv in self.levels:
            cols = [d for d in lv.candidates if d in ds]
            if len(cols) != len(lv.eqs):
                return 0.0
            cands = list(lv.candidates)
            block = jac[np.ix_(list(lv.eqs), cands)]
            _, qq = _pivoted(block, [1.0] * len(cands), len(cols),
                             forced=[cands.index(d) for d in cols])
            q = min(q, qq)
        return q

    def selection(self, dummies: tuple[int, ...]) -> StateSelection:
        """The StateSelection with these dummies (states follow from them)."""
        g = self.graph
        is_dummy = [False] * g.n_vars
        for d in dummies:
            is_dummy[d] = True
        states = tuple(j for j, k in enumerate(g.var_to_der)
                       if k is not None and not is_dummy[k] and not is_dummy[j])
        levels = tuple(DummyLevel(lv.eqs, lv.candidates,
                                  tuple(d for d in lv.candidates if is_dummy[d]))
                       for lv in self.levels)
        return StateSelection(states=states, dummies=tuple(sorted(dummies)), levels=levels)


def _pivoted(block: np.ndarray, weights: list[float], k: int,
             forced: list[int] | None = None) -> tuple[list[int], float]:
    """Pick k columns of `block` by pivoted Gram-Schmidt on the weighted columns (or take
    the `forced` ones in order); the quality is the smallest pivot norm of a pick relative
    to the largest remaining column at that step: 1 when each pick was the best available,
    near 0 when a pick is nearly dependent on the earlier ones while another was not."""
    a = np.array(block, dtype=float)
    if a.size == 0 or k == 0:
        return [], 1.0
    w = np.array(weights, dtype=float)
    picked: list[int] = []
    quality = 1.0
    r = a.copy()
    for step in range(k):
        norms = np.linalg.norm(r, axis=0)
        avail = norms.copy()
        avail[picked] = -1.0
        best = float(avail.max()) if avail.size else 0.0
        if forced is not None:
            j = forced[step]
        else:
            score = norms * w
            score[picked] = -1.0
            score[w == 0.0] = -0.5  # 'always': only if nothing else is left
            j = int(np.argmax(score))
        if norms[j] <= 1e-300 or best <= 1e-300:
            return picked + [j], 0.0
        quality = min(quality, norms[j] / best)
        q = r[:, j] / norms[j]
        r = r - np.outer(q, q @ r)
        picked.append(j)
    return picked, quality
