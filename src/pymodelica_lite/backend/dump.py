"""Text dumps of the intermediate forms for `pml dump --stage=...` and the notebook.

Consumes a `CompileTrace`; produces text: `structure` (the continuous system after alias
elimination, the incidence, Pantelides' differentiated equations, the state selection) and
`dae` (the states, algebraic unknowns, residuals and initial conditions given to CasADi).
"""

from __future__ import annotations

from .compile import CompileTrace


def dump_structure(tr: CompileTrace) -> str:
    sysm, red, sel = tr.system, tr.reduction, tr.selection
    g = red.graph
    names = sysm.graph_names(g)
    out = [f"structure of {tr.flat.name}",
           f"  {len(tr.flat.variables)} flat variables, {len(tr.aliases.aliases)} eliminated as "
           f"aliases, {len(sysm.unknowns)} continuous unknowns, {len(sysm.equations)} equations",
           "aliases:"]
    for n, a in sorted(tr.aliases.aliases.items()):
        rhs = repr(a.constant) if a.target is None else \
            (a.target if a.sign == 1.0 else f"-{a.target}")
        out.append(f"  {n} = {rhs}")
    if tr.aliases.derivatives:  # v = der(x): v is x's derivative, not an equation
        out.append("derivative aliases:")
        out.extend(f"  {v} = der({x})" for x, v in tr.aliases.derivatives.items())
    out.append("equations (index: variables):")
    for i in range(g.n_eqs):
        if i < len(sysm.equations):
            text = sysm.equations[i].text
        else:
            src = next(k for k, d in enumerate(g.eq_to_diff) if d == i)
            text = f"d/dt of equation {src}"
        vs = ", ".join(names[j] for j in g.eq_vars[i])
        out.append(f"  [{i}] {text}    {{{vs}}}")
    diffs = [(i, d) for i, d in enumerate(g.eq_to_diff) if d is not None]
    out.append(f"index reduction (Pantelides): {len(diffs)} equation(s) differentiated")
    for i, d in diffs:
        out.append(f"  equation {i} -> {d}")
    out.append("states: " + ", ".join(names[j] for j in sel.states))
    out.append("dummy derivatives: " + (", ".join(names[j] for j in sel.dummies) or "none"))
    if tr.timings:
        out.append("timings: " + ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in tr.timings.items()))
    return "\n".join(out) + "\n"


def dump_dae(tr: CompileTrace) -> str:
    d = tr.dae
    out = [f"DAE of {d.name}: x' = xd, 0 = F(x, xd, z, p, c, t)",
           f"states x ({len(d.x)}): " + ", ".join(d.x),
           f"algebraic z ({len(d.z)}): " + ", ".join(d.z),
           f"parameters p ({len(d.p)})",
           f"event conditions c ({len(d.relations)}): " + ", ".join(r.text for r in d.relations),
           "residuals F:"]
    for k in range(d.residual.shape[0]):
        row = d.rows[k]
        note = f"  (differentiated {row.differentiated}x)" if row.differentiated else ""
        out.append(f"  [{k}] 0 = {d.residual[k]}    from: {row.text}{note}")
    out.append("initial conditions:")
    for ic in d.initial_conditions:
        out.append(f"  {ic.kind}: {ic.text}")
    if d.initial_unknowns:
        out.append("computed at initialization: " + ", ".join(d.initial_unknowns))
    return "\n".join(out) + "\n"
