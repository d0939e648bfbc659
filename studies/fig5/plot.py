#!/usr/bin/env python3
"""Guo & Curtis (2015), Fig. 5 (after Guo et al. 2012): dilute normalized shear stress against
A_eff^-2, the inverse square of the body's mean projected area across the flow over the
equal-volume sphere's, with the fitted law sigma* = sigma*_sphere,KT(nu, e) c A_eff^(-n).

Why A_eff^-2: in a dilute gas the mean free path is lambda ~ d_v/(nu A_eff), the fluctuation speed
the shear sustains is ~ gamma lambda, and the kinetic stress rho nu T ~ rho nu (gamma lambda)^2, so at
fixed nu the stress falls as A_eff^-2 (physics-references.md section 3). Collisional stress, which
grows with nu, breaks this by nu = 0.2 (the review).

Reads DIR/sweep (bagnold sweep), DIR/fit_dilute (one fit over nu <= 0.1) and
DIR/fit_by_solid_fraction (one fit per nu). Left panel: tau* against A_eff^-2 with the fits (lines,
their 1-sigma bands from the covariance); right: tau*/tau*_spheres at the same nu against A_eff^-2,
where the law with n = 2 is the diagonal. Writes DIR/fig5.png/.pdf, DIR/fig5.h5 and DIR/summary.txt
(the fitted exponents and the review's statement checked).
Usage: plot.py DIR"""
import csv
import json
import os
import sys

import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from shape_data import shape_points, style  # noqa: E402
from study_data import write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "out/fig5"
r = shape_points(os.path.join(out, "sweep"))
tau, dtau, nu, a, da = (r["normalized_shear_stress"], r["normalized_shear_stress_stderr"], r["solid_fraction"],
                        r["a_eff"], r["a_eff_stderr"])
x, dx = a ** -2, 2 * a ** -3 * da  # A_eff^-2 and its standard error


def read_fit(folder):
    """(parameters {name: (value, stderr)}, covariance, chi2_reduced, {nu: baseline}) of one
    `bagnold fit` folder. The baseline sigma*_sphere,KT(nu) c of each fitted nu is recovered from
    the fit's own predictions (prediction A_eff^n), so that the curves are the law bagnold fitted."""
    with open(os.path.join(folder, "closure.json")) as f:
        fit = json.load(f)
    p = {k: (v["value"], v["stderr"]) for k, v in fit["parameters"].items()}
    with open(os.path.join(folder, "fit-data.csv")) as f:
        data = list(csv.DictReader(line for line in f if not line.startswith("#")))
    baseline = {}
    for row in data:
        k = int(np.argmin(np.abs(tau - float(row["y"]))))  # the sweep point of this fitted row
        baseline[round(float(nu[k]), 6)] = float(row["prediction"]) * float(row["x"]) ** p["n"][0] / p["c"][0]
    return p, np.array(fit["covariance"]), fit["chi2_reduced"], baseline


def law(p, cov, baseline, a_grid):
    """The fitted law on a grid of A_eff and its standard error: ln f = ln(KT c) - n ln A, so
    var(ln f) = (s_c/c)^2 + (ln A s_n)^2 - 2 ln A cov(c, n)/c."""
    c, n = p["c"][0], p["n"][0]
    f = baseline * c * a_grid ** -n
    la = np.log(a_grid)
    var = cov[0, 0] / c ** 2 + la ** 2 * cov[1, 1] - 2 * la * cov[0, 1] / c
    return f, f * np.sqrt(np.maximum(var, 0))


fits = {"nu <= 0.1": read_fit(os.path.join(out, "fit_dilute"))}
by_nu = os.path.join(out, "fit_by_solid_fraction")
for entry in sorted(os.listdir(by_nu)):
    if entry.startswith("shear_cell.solid_fraction=") and os.path.exists(os.path.join(by_nu, entry, "closure.json")):
        fits["nu = " + entry.split("=")[1]] = read_fit(os.path.join(by_nu, entry))

fractions = sorted(set(np.round(nu, 6)))
a_grid = np.linspace(min(a.min(), 1.0) * 0.98, a.max() * 1.02, 80)
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
for j, n in enumerate(fractions):
    colour = "C%d" % j
    at = np.flatnonzero(np.abs(nu - n) < 1e-6)
    for k in at:
        left.errorbar(x[k], tau[k], xerr=dx[k], yerr=dtau[k], color=colour, marker=style(r["label"][k])["marker"],
                      ms=5, capsize=2, ls="none")
    sphere = [k for k in at if r["sphere"][k]]
    if sphere:
        s = sphere[0]
        ratio = tau[at] / tau[s]
        right.errorbar(x[at], ratio, xerr=dx[at], yerr=ratio * np.hypot(dtau[at] / tau[at], dtau[s] / tau[s]),
                       color=colour, ls="none", marker="o", ms=4, capsize=2, label="$\\nu$ = %g" % n)
    name = "nu <= 0.1" if n <= 0.1 + 1e-9 else "nu = %g" % n
    if name in fits and n in fits[name][3]:
        p, cov, _, baseline = fits[name]
        f, df = law(p, cov, baseline[n], a_grid)
        left.plot(a_grid ** -2, f, "-" if n <= 0.1 + 1e-9 else "--", color=colour,
                  label="$\\nu$ = %g: fit over %s, n = %.2f $\\pm$ %.2f" % (
                      n, name.replace("nu <=", "$\\nu \\leq$").replace("nu =", "$\\nu$ ="), p["n"][0], p["n"][1]))
        left.fill_between(a_grid ** -2, f - df, f + df, color=colour, alpha=0.2, lw=0)
for label in dict.fromkeys(r["label"]):  # marker legend
    left.plot([], [], ls="none", color="grey", marker=style(label)["marker"], label=label)
left.set_yscale("log")
left.set_xlabel("$A_{eff}^{-2}$")
left.set_ylabel("$|\\sigma_{xy}|/(\\rho d_v^2 \\dot\\gamma^2)$")
left.set_title("frictionless cylinders, dilute flow: fitted $\\sigma^*_{KT}(\\nu)\\,c\\,A_{eff}^{-n}$", fontsize=9)
left.legend(fontsize=6)
lim = [min(0.95, x.min() * 0.97), 1.02]
right.plot(lim, lim, "k:", lw=1, label="$\\propto A_{eff}^{-2}$ (review)")
right.set_xlabel("$A_{eff}^{-2}$")
right.set_ylabel("$\\tau^*/\\tau^*_{spheres}$ at the same $\\nu$")
right.set_title("the review's law: a line through (1, 1)", fontsize=9)
right.legend(fontsize=7)
fig.tight_layout()
for ext in ("png", "pdf"):
    fig.savefig(os.path.join(out, "fig5." + ext), dpi=150)

lines = ["Fig. 5: dilute shear stress against A_eff^-2 (frictionless cylinders and spheres)",
         "nu     shape      A_eff           tau*          +-        tau*/tau*_spheres"]
for n in fractions:
    at = [k for k in np.flatnonzero(np.abs(nu - n) < 1e-6)]
    s = [k for k in at if r["sphere"][k]]
    for k in at:
        lines.append("%-5g  %-9s  %.3f +- %.3f  %-12.5g  %-8.2g  %s%s" % (
            n, r["label"][k], a[k], da[k], tau[k], dtau[k], "%.3f" % (tau[k] / tau[s[0]]) if s else "-",
            "" if r["converged"][k] else "  (error target not reached)"))
for point, error in r["failed"].items():
    lines.append("point %04d failed: %s" % (point, error))
lines.append("")
lines.append("fits of sigma* = sigma*_sphere,Lun(nu, e) c A_eff^(-n) (bagnold fit, weighted by the standard errors):")
for name, (p, cov, chi2, _) in fits.items():
    z = (p["n"][0] - 2) / p["n"][1] if p["n"][1] > 0 else float("inf")
    lines.append("  %-10s c = %.4g +- %.2g, n = %.3f +- %.3f (n - 2 = %.1f sigma), chi2_reduced %.2f" % (
        name, p["c"][0], p["c"][1], p["n"][0], p["n"][1], z, chi2))
lines.append("")
lines.append("review: 'the stress in dilute flow is reduced as the particles are elongated' (A_eff > 1):")
for n in fractions:
    at = [k for k in np.flatnonzero(np.abs(nu - n) < 1e-6)]
    s = [k for k in at if r["sphere"][k]]
    if not s:
        continue
    lower = [k for k in at if not r["sphere"][k] and tau[k] + 2 * dtau[k] < tau[s[0]]]
    others = [k for k in at if not r["sphere"][k] and k not in lower]
    lines.append("  nu = %g: below the spheres by more than 2 standard errors: %s; not resolved: %s" % (
        n, ", ".join(r["label"][k] for k in lower) or "none", ", ".join(r["label"][k] for k in others) or "none"))
summary = "\n".join(lines) + "\n"
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write(summary)
print(summary, end="")
write_figure_data(os.path.join(out, "fig5.h5"),
                  dict(aspect_ratio=r["aspect_ratio"], sphere=r["sphere"].astype(int), solid_fraction=nu, a_eff=a,
                       a_eff_stderr=da, a_eff_inverse_square=x, normalized_shear_stress=tau,
                       normalized_shear_stress_stderr=dtau,
                       fit_names=np.array(list(fits), dtype="S"),
                       fit_c=[v[0]["c"][0] for v in fits.values()], fit_c_stderr=[v[0]["c"][1] for v in fits.values()],
                       fit_n=[v[0]["n"][0] for v in fits.values()], fit_n_stderr=[v[0]["n"][1] for v in fits.values()]),
                  {"figure": "Guo & Curtis 2015, Annu. Rev. Fluid Mech. 47:21, Fig. 5 (after Guo et al. 2012, JFM 713:1)",
                   "law": "normalized_shear_stress = sigma*_sphere,Lun(nu, e) c A_eff^(-n)",
                   "source": os.path.abspath(out)})
print("figure  %s/fig5.png, .pdf; data %s/fig5.h5" % (out, out))
