#!/usr/bin/env python3
"""Glued spheres per rod against true cylinders: error against cost, from a `bagnold sweep` of
glued_spheres/sweep.prm.

At each solid fraction the flat-ended cylinder is the reference ("the true-cylinder answer"). For
every other shape the error is |tau/tau_cyl - 1| of the normalized shear stress (and of the
pressure), with the two standard errors combined; the cost is the wall time per strain unit
relative to the cylinder's, measured in the same sweep. The chart marks the cheapest glued-sphere
rod within 2% and within 5% of the cylinder. A second set of curves measures the glued rods against
the spherocylinder: a chain of n spheres of diameter d whose end spheres touch the ends of the rod
is a bumpy spherocylinder (its hemispherical ends never become flat), so as n grows the chain
converges to the spherocylinder, not to the flat-ended cylinder.
Writes DIR/glued_spheres.png/.pdf, DIR/glued_spheres.h5 and DIR/summary.txt.
Usage: plot.py DIR"""
import os
import sys

import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from study_data import point_overrides, read_sweep, save_figure, write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def shape_of(out, t, k):
    """(solid fraction, shape name, spheres per rod) that the sweep set for point k (a solid fraction
    left at the base file's value is the measured one, rounded: it is held fixed)."""
    o = point_overrides(out, k)
    nu = float(o.get("Shear cell/Solid fraction", round(float(t["solid_fraction"][k]), 3)))
    return nu, o["Particles/Shape"], int(o.get("Particles/Spheres per particle", 0))


def relative_error(value, value_err, ref, ref_err):
    return abs(value / ref - 1), np.hypot(value_err / value, ref_err / ref) * abs(value / ref)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/glued_spheres"
    t = read_sweep(out)
    n = len(t["status"])
    done = [k for k in range(n) if t["status"][k] == 0]
    cost = t["wall_time"] / np.maximum(t["strain"], 1e-300)
    rows = {key: [] for key in ("solid_fraction", "spheres_per_rod", "cost_over_cylinder", "error_vs_cylinder",
                                "error_vs_cylinder_stderr", "error_vs_spherocylinder",
                                "error_vs_spherocylinder_stderr", "pressure_error_vs_cylinder",
                                "normalized_shear_stress", "normalized_shear_stress_stderr")}
    references = {}
    shapes = {k: shape_of(out, t, k) for k in done}
    for k in done:
        nu, shape, _ = shapes[k]
        if shape in ("cylinder", "spherocylinder"):
            references[(nu, shape)] = k
    lines = ["glued spheres per rod (L/d = %g) against the flat-ended cylinder and the spherocylinder" %
             t["aspect_ratio"][done[0]] if done else "no finished point",
             "error: |tau/tau_ref - 1| of the normalized shear stress (1 standard error); cost: wall time per strain "
             "over the cylinder's"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    nus = sorted({shapes[k][0] for k in done})
    for j, nu in enumerate(nus):
        cyl, sph = references.get((nu, "cylinder")), references.get((nu, "spherocylinder"))
        if cyl is None:
            lines.append("nu %.2f: the cylinder reference failed; no errors" % nu)
            continue
        tau = t["normalized_shear_stress"]
        tau_err = t["normalized_shear_stress_stderr"]
        p, p_err = t["normalized_pressure"], t["normalized_pressure_stderr"]
        glued = sorted((shapes[k][2], k) for k in done if shapes[k][0] == nu and shapes[k][1] == "glued spheres")
        lines.append("nu = %.2f: cylinder tau* = %.4g +- %.2g, spherocylinder tau* = %s" % (
            nu, tau[cyl], tau_err[cyl], "%.4g +- %.2g" % (tau[sph], tau_err[sph]) if sph is not None else "failed"))
        if sph is not None:
            e, s = relative_error(tau[sph], tau_err[sph], tau[cyl], tau_err[cyl])
            lines.append("  spherocylinder vs cylinder: error %.3f +- %.3f, cost %.2f" % (e, s, cost[sph] / cost[cyl]))
        lines.append("  n spheres  cost/cyl  tau* err vs cylinder  err vs spherocylinder  p* err vs cylinder")
        xs, ec, ec_s, es, es_s = [], [], [], [], []
        for spheres, k in glued:
            e_c, s_c = relative_error(tau[k], tau_err[k], tau[cyl], tau_err[cyl])
            e_p, _ = relative_error(p[k], p_err[k], p[cyl], p_err[cyl])
            e_s, s_s = relative_error(tau[k], tau_err[k], tau[sph], tau_err[sph]) if sph is not None else (np.nan,) * 2
            c = cost[k] / cost[cyl]
            for column, value in ((xs, c), (ec, e_c), (ec_s, s_c), (es, e_s), (es_s, s_s)):
                column.append(value)
            lines.append("  %9d  %8.2f  %.3f +- %.3f         %.3f +- %.3f          %.3f" % (spheres, c, e_c, s_c, e_s, s_s, e_p))
            for key, value in (("solid_fraction", nu), ("spheres_per_rod", spheres), ("cost_over_cylinder", c),
                               ("error_vs_cylinder", e_c), ("error_vs_cylinder_stderr", s_c),
                               ("error_vs_spherocylinder", e_s), ("error_vs_spherocylinder_stderr", s_s),
                               ("pressure_error_vs_cylinder", e_p), ("normalized_shear_stress", tau[k]),
                               ("normalized_shear_stress_stderr", tau_err[k])):
                rows[key].append(value)
        ax = axes[0]
        color = "C%d" % j
        ax.errorbar(xs, np.maximum(ec, 1e-4), yerr=ec_s, fmt="o-", color=color, ms=4,
                    label="glued vs cylinder, $\\nu$ = %.2f" % nu)
        ax.errorbar(xs, np.maximum(es, 1e-4), yerr=es_s, fmt="s--", color=color, ms=3, mfc="none",
                    label="glued vs spherocylinder, $\\nu$ = %.2f" % nu)
        for x, e, (spheres, _) in zip(xs, ec, glued):
            ax.annotate("%d" % spheres, (x, max(e, 1e-4)), textcoords="offset points", xytext=(3, 3), fontsize=7,
                        color=color)
        for tol, marker in ((0.02, "*"), (0.05, "D")):
            within = [(x, e, sp) for x, e, (sp, _) in zip(xs, ec, glued) if e <= tol]
            if within:
                x, e, sp = min(within)
                ax.plot([x], [max(e, 1e-4)], marker, ms=12, mfc="none", mec="k")
                lines.append("  cheapest within %d%% of the cylinder: %d spheres per rod (cost %.2f)" % (tol * 100, sp, x))
            else:
                lines.append("  no glued rod within %d%% of the cylinder" % (tol * 100))
        ax = axes[1]
        ax.errorbar([sp for sp, _ in glued], [tau[k] for _, k in glued], yerr=[tau_err[k] for _, k in glued],
                    fmt="o-", color=color, ms=4, label="glued spheres, $\\nu$ = %.2f" % nu)
        ax.axhline(tau[cyl], color=color, ls="-", lw=0.8)
        ax.axhspan(tau[cyl] - tau_err[cyl], tau[cyl] + tau_err[cyl], color=color, alpha=0.12)
        if sph is not None:
            ax.axhline(tau[sph], color=color, ls="--", lw=0.8)
    ax = axes[0]
    for tol in (0.02, 0.05):
        ax.axhline(tol, color="0.5", ls=":", lw=0.8)
    ax.plot([], [], "*", mfc="none", mec="k", ms=10, label="cheapest within 2%")
    ax.plot([], [], "D", mfc="none", mec="k", ms=8, label="cheapest within 5%")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cost: wall time per strain / the cylinder's")
    ax.set_ylabel("$|\\tau^*/\\tau^*_{ref} - 1|$")
    ax.set_title("glued spheres per rod (numbers): error against cost")
    ax.legend(fontsize=6.5)
    ax = axes[1]
    ax.plot([], [], "k-", lw=0.8, label="flat-ended cylinder (band: 1 s.e.)")
    ax.plot([], [], "k--", lw=0.8, label="spherocylinder")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres per rod n")
    ax.set_ylabel("$\\tau^* = -\\sigma_{xy}/(\\rho d^2 \\dot\\gamma^2)$")
    ax.set_title("glued rods converge to the spherocylinder")
    ax.legend(fontsize=7)
    fig.tight_layout()
    for k in range(n):
        if t["status"][k] != 0:
            lines.append("point %d failed: %s" % (k, t["error"][k][:100]))
    write_figure_data(os.path.join(out, "glued_spheres.h5"), rows,
                      {"cost_over_cylinder": "wall time per strain unit over the flat-ended cylinder's, same sweep",
                       "error_vs_cylinder": "|tau*/tau*_cylinder - 1| of the normalized shear stress",
                       "error_vs_spherocylinder": "|tau*/tau*_spherocylinder - 1|", "source": os.path.abspath(out)})
    save_figure(fig, out, "glued_spheres", lines)


main()
