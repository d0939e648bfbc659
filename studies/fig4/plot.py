#!/usr/bin/env python3
"""Guo & Curtis (2015), Fig. 4: normalized shear stress -sigma_xy/(rho d_v^2 gamma^2) against solid
fraction for cylinders of several aspect ratios and spheres, without friction and with friction 0.5,
in the review's style (log y, one curve per aspect ratio, one panel per friction).

Reads DIR/sweep (bagnold sweep). Writes DIR/fig4.png/.pdf, the data behind it to DIR/fig4.h5 and
DIR/summary.txt: the stresses with their standard errors, and the review's three statements
checked on them (shape against spheres in the dilute and in the dense frictionless flow, and the
stress rise friction gives at the densest solid fraction run).
Usage: plot.py DIR"""
import os
import sys

import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from shape_data import curves, shape_points, style  # noqa: E402
from study_data import write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "out/fig4"
r = shape_points(os.path.join(out, "sweep"))
if len(r["label"]) == 0:
    sys.exit("plot.py: no finished point in %s/sweep" % out)
# The imposed solid fraction (the steady mean of a rigid box carries rounding in its last digits).
tau, dtau, nu, mu = (r["normalized_shear_stress"], r["normalized_shear_stress_stderr"], np.round(r["solid_fraction"], 6),
                     r["friction"])
frictions = sorted(set(mu))
fig, axes = plt.subplots(1, len(frictions), figsize=(5.2 * len(frictions), 4.4), squeeze=False, sharey=True)
for ax, m in zip(axes[0], frictions):
    for label, ks in curves(r, "solid_fraction", mu == m).items():
        ax.errorbar(nu[ks], tau[ks], yerr=dtau[ks], ms=4, lw=1, capsize=2, label=label, **style(label))
    ax.set_yscale("log")
    ax.set_xlabel("solid fraction $\\nu$")
    ax.set_title("$\\mu$ = %g, e = %.2f, E = %.2g Pa" % (m, r["restitution"][0], 8.7e9), fontsize=10)
    ax.legend(fontsize=7)
axes[0][0].set_ylabel("$|\\sigma_{xy}|/(\\rho d_v^2 \\dot\\gamma^2)$")
fig.suptitle("cylinders in simple shear (Guo & Curtis 2015, Fig. 4)", fontsize=10)
fig.tight_layout()
for ext in ("png", "pdf"):
    fig.savefig(os.path.join(out, "fig4." + ext), dpi=150)

lines = ["Fig. 4: normalized shear stress tau* = -sigma_xy/(rho d_v^2 gamma^2) (+- standard error)",
         "friction  nu     shape      tau*          +-      p*            A_eff   steady from strain"]
for k in np.lexsort((r["aspect_ratio"], ~r["sphere"], nu, mu)):
    lines.append("%-8g  %-5g  %-9s  %-12.5g  %-6.2g  %-12.5g  %-6.3f  %.3g%s" % (
        mu[k], nu[k], r["label"][k], tau[k], dtau[k], r["normalized_pressure"][k], r["a_eff"][k],
        r["steady_from_strain"][k], "" if r["converged"][k] else "  (error target not reached)"))
for point, error in r["failed"].items():
    lines.append("point %04d failed: %s" % (point, error))


def against_spheres(m, n):
    """tau*(shape)/tau*(spheres) and its standard error at friction m and solid fraction n."""
    at = [k for k in range(len(nu)) if mu[k] == m and abs(nu[k] - n) < 1e-9]
    sphere = [k for k in at if r["sphere"][k]]
    if not sphere:
        return {}
    s = sphere[0]
    return {r["label"][k]: (tau[k] / tau[s], tau[k] / tau[s] * np.hypot(dtau[k] / tau[k], dtau[s] / tau[s]))
            for k in at if k != s}


lines.append("")
lines.append("review: dilute flow, 'the stress in dilute flow is reduced as the particles are elongated'")
lines.append("review: frictionless dense flow, 'smaller stresses ... for the more elongated or flatter particles'")
lines.append("review: friction, 'sharp stress increases at higher solid volume fractions ... at lower solid")
lines.append("        volume fraction values for more elongated or flatter particles'")
for m in frictions:
    for n in sorted(set(nu[mu == m])):
        ratios = against_spheres(m, n)
        if ratios:
            lines.append("tau*/tau*_spheres at mu = %g, nu = %g: %s" % (m, n, ", ".join(
                "%s %.3f +- %.3f" % (label, v, e) for label, (v, e) in ratios.items())))
if len(frictions) > 1:
    for n in sorted(set(nu)):
        gains = []
        for label in dict.fromkeys(r["label"]):
            k0 = [k for k in range(len(nu)) if r["label"][k] == label and mu[k] == frictions[0] and abs(nu[k] - n) < 1e-9]
            k1 = [k for k in range(len(nu)) if r["label"][k] == label and mu[k] == frictions[-1] and abs(nu[k] - n) < 1e-9]
            if k0 and k1:
                g = tau[k1[0]] / tau[k0[0]]
                gains.append("%s %.3g +- %.2g" % (label, g, g * np.hypot(dtau[k0[0]] / tau[k0[0]], dtau[k1[0]] / tau[k1[0]])))
        if gains:
            lines.append("friction's rise tau*(mu = %g)/tau*(mu = %g) at nu = %g: %s" % (frictions[-1], frictions[0], n,
                                                                                        ", ".join(gains)))
summary = "\n".join(lines) + "\n"
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write(summary)
print(summary, end="")
write_figure_data(os.path.join(out, "fig4.h5"),
                  dict(aspect_ratio=r["aspect_ratio"], sphere=r["sphere"].astype(int), friction=mu, solid_fraction=nu,
                       normalized_shear_stress=tau, normalized_shear_stress_stderr=dtau,
                       normalized_pressure=r["normalized_pressure"],
                       normalized_pressure_stderr=r["normalized_pressure_stderr"], a_eff=r["a_eff"],
                       converged=r["converged"]),
                  {"figure": "Guo & Curtis 2015, Annu. Rev. Fluid Mech. 47:21, Fig. 4 (after Guo et al. 2012, 2013c)",
                   "normalized_shear_stress": "-sigma_xy / (rho d_v^2 gamma_dot^2), d_v the equal-volume diameter",
                   "source": os.path.abspath(os.path.join(out, "sweep"))})
print("figure  %s/fig4.png, .pdf; data %s/fig4.h5" % (out, out))
