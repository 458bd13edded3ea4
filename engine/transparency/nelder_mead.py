"""Nelder-Mead over two variables on Python floats, step for step as scipy's (1.17) `minimize(...,
method="Nelder-Mead")` without bounds or adaptation, so that its result is scipy's to the bit.

Why not scipy's: a placement runs up to eight searches in one decision (next to something, a side
each), and scipy spends ~60 µs an iteration on arrays of two numbers; this spends a few. The
simplex's arithmetic is the same IEEE double operations in the same order (scipy's arrays are
float64 and its steps elementwise), its sort the same stable order, its stopping test the same;
tests/transparency/test_nelder_mead.py compares the two on drawn objectives, bit for bit.
"""

from __future__ import annotations

from typing import Callable

Point = tuple[float, float]

# scipy's constants without `adaptive`: reflection, expansion, contraction, shrink, and the
# initial simplex's steps (a coordinate times 1.05, or 0.00025 where it is zero).
_RHO, _CHI, _PSI, _SIGMA = 1, 2, 0.5, 0.5
_NONZDELT, _ZDELT = 0.05, 0.00025


def minimize(f: Callable[[Point], float], x0: Point, xatol: float, fatol: float, maxiter: int) -> Point:
    """The minimiser scipy's Nelder-Mead returns from `x0` (its `x`), with `maxiter` and no `maxfev`."""
    x0 = (float(x0[0]), float(x0[1]))
    sim = [x0, _stepped(x0, 0), _stepped(x0, 1)]
    fsim = [f(p) for p in sim]
    sim, fsim = _sorted(sim, fsim)
    iterations = 1
    while iterations < maxiter:
        best, second, worst = sim
        if (max(abs(second[0] - best[0]), abs(second[1] - best[1]), abs(worst[0] - best[0]), abs(worst[1] - best[1])) <= xatol
                and max(abs(fsim[0] - fsim[1]), abs(fsim[0] - fsim[2])) <= fatol):
            break
        xbar = ((best[0] + second[0]) / 2, (best[1] + second[1]) / 2)
        xr = _toward(xbar, worst, 1 + _RHO, _RHO)
        fxr = f(xr)
        shrink = False
        if fxr < fsim[0]:
            xe = _toward(xbar, worst, 1 + _RHO * _CHI, _RHO * _CHI)
            fxe = f(xe)
            sim[-1], fsim[-1] = (xe, fxe) if fxe < fxr else (xr, fxr)
        elif fxr < fsim[-2]:
            sim[-1], fsim[-1] = xr, fxr
        elif fxr < fsim[-1]:
            xc = _toward(xbar, worst, 1 + _PSI * _RHO, _PSI * _RHO)
            fxc = f(xc)
            if fxc <= fxr:
                sim[-1], fsim[-1] = xc, fxc
            else:
                shrink = True
        else:
            xcc = ((1 - _PSI) * xbar[0] + _PSI * worst[0], (1 - _PSI) * xbar[1] + _PSI * worst[1])
            fxcc = f(xcc)
            if fxcc < fsim[-1]:
                sim[-1], fsim[-1] = xcc, fxcc
            else:
                shrink = True
        if shrink:
            for j in (1, 2):
                sim[j] = (best[0] + _SIGMA * (sim[j][0] - best[0]), best[1] + _SIGMA * (sim[j][1] - best[1]))
                fsim[j] = f(sim[j])
        iterations += 1
        sim, fsim = _sorted(sim, fsim)
    return sim[0]


def _stepped(x0: Point, k: int) -> Point:
    p = list(x0)
    p[k] = (1 + _NONZDELT) * p[k] if p[k] != 0 else _ZDELT
    return (p[0], p[1])


def _toward(xbar: Point, worst: Point, a: float, b: float) -> Point:
    """a·xbar − b·worst, per coordinate (reflection, expansion, outside contraction)."""
    return (a * xbar[0] - b * worst[0], a * xbar[1] - b * worst[1])


def _sorted(sim: list[Point], fsim: list[float]) -> tuple[list[Point], list[float]]:
    """By value, ties in place, NaN last: numpy's argsort of three values."""
    if fsim[0] != fsim[0] or fsim[1] != fsim[1] or fsim[2] != fsim[2]:
        order = sorted(range(3), key=lambda i: (fsim[i] != fsim[i], fsim[i]))
        return [sim[i] for i in order], [fsim[i] for i in order]
    if fsim[1] < fsim[0]:  # an insertion sort: a value moves only past greater ones
        sim[0], sim[1], fsim[0], fsim[1] = sim[1], sim[0], fsim[1], fsim[0]
    if fsim[2] < fsim[1]:
        sim[1], sim[2], fsim[1], fsim[2] = sim[2], sim[1], fsim[2], fsim[1]
        if fsim[1] < fsim[0]:
            sim[0], sim[1], fsim[0], fsim[1] = sim[1], sim[0], fsim[1], fsim[0]
    return sim, fsim
