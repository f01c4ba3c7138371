"""Every figure of the book, one function each, and the command that regenerates them.

Each function returns a :class:`matplotlib.figure.Figure` of fixed size and
computes nothing itself: the numbers come from the library. The figures are
made without pyplot, so no global figure registry is touched; in a notebook
they display through the inline backend's formatter. Regenerate all figures as
PNG files with

    python -m cartilage.figures OUTDIR
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from . import zero_order
from .loads import PiecewiseLinearLoad, RampLoad, StepLoad
from .model import ContactModel

__all__ = [
    "DEFAULT_MODEL",
    "DEFAULT_STEP",
    "DEFAULT_RAMP",
    "beta0_curve",
    "growing_ellipse",
    "pressure_profiles",
    "approach_and_semi_axis",
    "zero_order_explorer",
]

#: The book's default dimensionless case: a moderately elongated gap (e1 = 0.6).
DEFAULT_MODEL = ContactModel(e1=0.6, e2=0.8, mu=2.0, chi=1.0)
DEFAULT_STEP = StepLoad(1.0)
#: A ramp that reaches the step's force at t = 2 and then holds it.
DEFAULT_RAMP = RampLoad(0.5, t_hold=2.0)


def beta0_curve(n: int = 200):
    """beta0 against e1 (``beta_0_sol``), with the small-e1 asymptote sqrt(3) e1 and the line beta0 = e1."""
    e1 = np.linspace(1e-3, 1.0, n)
    fig = Figure(figsize=(5.5, 4.0), layout="constrained")
    ax = fig.subplots()
    ax.plot(e1, zero_order.beta0(e1), label=r"$\beta_0(e_1)$")
    ax.plot(e1, np.sqrt(3) * e1, "--", lw=1, label=r"$\sqrt{3}\,e_1$ (small $e_1$)")
    ax.plot(e1, e1, ":", lw=1, color="grey", label=r"$e_1$")
    ax.set(xlabel=r"$e_1=\sqrt{B/A}$", ylabel=r"$\beta_0$", xlim=(0, 1), ylim=(0, 1.05))
    ax.legend()
    return fig


def _ellipse(b, beta, n=200):
    angle = np.linspace(0, 2 * np.pi, n)
    return b * np.cos(angle), b / beta * np.sin(angle)


def growing_ellipse(model: ContactModel = DEFAULT_MODEL, load: PiecewiseLinearLoad = DEFAULT_STEP,
                    times=(0.0, 1.0, 3.0, 10.0)):
    """The zero-order contact ellipse ``contact_0`` at several times."""
    sol = zero_order.solve(model, load, times)
    fig = Figure(figsize=(5.5, 4.5), layout="constrained")
    ax = fig.subplots()
    for t, b in zip(sol.t, sol.b, strict=True):
        ax.plot(*_ellipse(b, sol.beta[0]), label=f"$t={t:g}$, $b_0={b:.3f}$")
    ax.set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal")
    ax.legend(loc="upper right", fontsize="small")
    return fig


def pressure_profiles(model: ContactModel = DEFAULT_MODEL, load: PiecewiseLinearLoad = DEFAULT_STEP,
                      times=(0.0, 1.0, 3.0, 10.0), n: int = 301):
    """P^(0) along the x1 and x2 axes at several times (``P_0_fin1``, ``P_0_fin2``)."""
    sol = zero_order.solve(model, load, times)
    b_max, beta = sol.b[-1], sol.beta[0]
    x1 = np.linspace(-1.05, 1.05, n) * b_max
    x2 = x1 / beta
    P1 = sol.pressure(x1, 0.0)
    P2 = sol.pressure(0.0, x2)
    fig = Figure(figsize=(9.0, 3.8), layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    for k, t in enumerate(sol.t):
        axes[0].plot(x1, P1[k], label=f"$t={t:g}$")
        axes[1].plot(x2, P2[k])
    axes[0].set(xlabel="$x_1$ ($x_2=0$)", ylabel=r"$P^{(0)}$")
    axes[1].set(xlabel="$x_2$ ($x_1=0$)")
    axes[0].legend(fontsize="small")
    return fig


def approach_and_semi_axis(model: ContactModel = DEFAULT_MODEL, loads=None, t_max: float = 10.0, n: int = 400):
    """delta0(t) (``delta_0``) and b0(t) (``b_0(t)``) for several load histories."""
    loads = {"step": DEFAULT_STEP, "ramp and hold": DEFAULT_RAMP} if loads is None else loads
    t = np.linspace(0.0, t_max, n)
    fig = Figure(figsize=(9.0, 3.6), layout="constrained")
    axes = fig.subplots(1, 2)
    for name, load in loads.items():
        sol = zero_order.solve(model, load, t)
        axes[0].plot(t, sol.delta, label=name)
        axes[1].plot(t, sol.b, label=name)
    axes[0].set(xlabel="$t$", ylabel=r"$\delta^{(0)}(t)$")
    axes[1].set(xlabel="$t$", ylabel=r"$b_0(t)$")
    axes[0].legend()
    return fig


def zero_order_explorer(e1: float = DEFAULT_MODEL.e1, chi: float = DEFAULT_MODEL.chi, load: str = "step",
                        t: float = 3.0, mu: float = DEFAULT_MODEL.mu, F: float = 1.0, n: int = 121):
    """The explorer's view: the pressure map at time t with the ellipse, and both axial profiles.

    ``load`` is ``"step"`` (F(t) = F) or ``"ramp"`` (F reached at t = 2, then held).
    """
    model = ContactModel(e1=e1, e2=DEFAULT_MODEL.e2, mu=mu, chi=chi)
    history = StepLoad(F) if load == "step" else RampLoad(F / 2.0, t_hold=2.0)
    sol = zero_order.solve(model, history, [t])
    b, beta = sol.b[0], sol.beta[0]
    extent = 1.1 * max(b, b / beta, 1e-12)
    x = np.linspace(-extent, extent, n)
    X1, X2 = np.meshgrid(x, x)
    P = sol.pressure(X1, X2)[0]
    fig = Figure(figsize=(9.5, 4.0), layout="constrained")
    axes = fig.subplots(1, 2)
    image = axes[0].pcolormesh(X1, X2, P, shading="auto", cmap="viridis")
    axes[0].plot(*_ellipse(b, beta), "w--", lw=1)
    axes[0].set(xlabel="$x_1$", ylabel="$x_2$", aspect="equal",
                title=f"$P^{{(0)}}$ at $t={t:g}$ ({load}), $e_1={e1:g}$, $\\chi={chi:g}$")
    fig.colorbar(image, ax=axes[0])
    axes[1].plot(x, sol.pressure(x, 0.0)[0], label="along $x_1$")
    axes[1].plot(x, sol.pressure(0.0, x)[0], label="along $x_2$")
    axes[1].set(xlabel="coordinate", ylabel=r"$P^{(0)}$",
                title=rf"$b_0={b:.3f}$, $\beta_0={beta:.3f}$, $\delta_0={sol.delta[0]:.3f}$")
    axes[1].legend()
    return fig


FIGURES = {
    "beta0_curve": beta0_curve,
    "growing_ellipse": growing_ellipse,
    "pressure_profiles": pressure_profiles,
    "approach_and_semi_axis": approach_and_semi_axis,
    "zero_order_explorer": zero_order_explorer,
}


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "figures")
    out.mkdir(parents=True, exist_ok=True)
    for name, make in FIGURES.items():
        fig = make()
        fig.savefig(out / f"{name}.png", dpi=120)
        print(out / f"{name}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
