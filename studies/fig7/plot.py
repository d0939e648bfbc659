#!/usr/bin/env python3
"""Guo & Curtis (2015), Fig. 7 (after Guo et al. 2013c): the order parameter S against the largest
dimension ratio max(L/d, d/L) of frictionless cylinders in dense shear (nu = 0.5).

S is the largest eigenvalue of Q = (1/N) sum (3/2 u u - I/2) over the bodies' symmetry axes u (rod
axes, disk normals): 0 for isotropic orientations, 1 for perfect alignment; each run's S is its
steady-window mean with the blocking standard error (/summary/order_parameter). A finite cell has a
floor: N isotropic axes give S ~ 1/sqrt(N) by chance alone, printed beside the data.

Reads DIR/sweep (bagnold sweep). Writes DIR/fig7.png/.pdf, DIR/fig7.h5 and DIR/summary.txt (S with
its standard error per aspect ratio, and the review's statement checked for rods and for disks).
Usage: plot.py DIR"""
import os
import sys

import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from shape_data import dimension_ratio, shape_points, style  # noqa: E402
from study_data import write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "out/fig7"
r = shape_points(os.path.join(out, "sweep"))
bodies = ~r["sphere"]  # spheres have no axis
ar, s, ds = r["aspect_ratio"][bodies], r["order_parameter"][bodies], r["order_parameter_stderr"][bodies]
labels, nu, number = r["label"][bodies], r["solid_fraction"][bodies], r["number"][bodies]
ratio = dimension_ratio(ar)
floor = 1 / np.sqrt(number.min()) if len(number) else float("nan")

fig, ax = plt.subplots(figsize=(5.4, 4.4))
for family, mask, line in (("disks (L/d < 1)", ar < 1, "--"), ("rods (L/d > 1)", ar > 1, "-")):
    ks = np.flatnonzero(mask | (ar == 1))
    ks = ks[np.argsort(ratio[ks])]
    if len(ks) > 1:
        ax.plot(ratio[ks], s[ks], line, color="grey", lw=0.8, label=family)
for k in range(len(ar)):
    ax.errorbar(ratio[k], s[k], yerr=ds[k], ms=6, capsize=3, ls="none", label=labels[k], **style(labels[k]))
ax.axhline(floor, color="grey", ls=":", lw=0.8, label="isotropic, N = %d: $1/\\sqrt{N}$" % number.min())
ax.set_xlabel("max($L/d$, $d/L$)")
ax.set_ylabel("order parameter $S$")
ax.set_ylim(0, 1)
ax.set_title("frictionless cylinders, $\\nu$ = %s, e = %.2f (Guo & Curtis 2015, Fig. 7)" % (
    ", ".join("%g" % v for v in sorted(set(np.round(nu, 6)))), r["restitution"][0]), fontsize=8)
ax.legend(fontsize=7)
fig.tight_layout()
for ext in ("png", "pdf"):
    fig.savefig(os.path.join(out, "fig7." + ext), dpi=150)

lines = ["Fig. 7: order parameter S at nu = %s, friction %s" % (", ".join("%g" % v for v in sorted(set(np.round(nu, 6)))),
                                                                 ", ".join("%g" % v for v in sorted(set(np.round(r["friction"], 6))))),
         "AR      max(L/d,d/L)  S        +-       director angle (deg)   steady from strain"]
angle = np.degrees(r["director_angle"][bodies])
for k in np.argsort(ar):
    lines.append("%-6g  %-12g  %-7.4f  %-7.4f  %-21.1f  %.3g%s" % (
        ar[k], ratio[k], s[k], ds[k], angle[k], r["steady_from_strain"][bodies][k],
        "" if r["converged"][bodies][k] else "  (error target not reached)"))
for point, error in r["failed"].items():
    lines.append("point %04d failed: %s" % (point, error))
lines.append("isotropic floor 1/sqrt(N) = %.3f" % floor)
lines.append("")
lines.append("review: 'S increases as the maximum dimensional ratio increases' (rods and disks)")
for family, mask in (("rods", ar >= 1), ("disks", ar <= 1)):
    ks = np.flatnonzero(mask)
    ks = ks[np.argsort(ratio[ks])]
    if len(ks) < 2:
        continue
    steps = []
    for j0, j1 in zip(ks[:-1], ks[1:]):
        diff, sigma = s[j1] - s[j0], np.hypot(ds[j0], ds[j1])
        verdict = "rises" if diff > 2 * sigma else ("falls" if diff < -2 * sigma else "not resolved (2 sigma)")
        steps.append("%g -> %g: %+.3f +- %.3f %s" % (ratio[j0], ratio[j1], diff, sigma, verdict))
    lines.append("  %s: %s" % (family, "; ".join(steps)))
summary = "\n".join(lines) + "\n"
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write(summary)
print(summary, end="")
write_figure_data(os.path.join(out, "fig7.h5"),
                  dict(aspect_ratio=ar, dimension_ratio=ratio, order_parameter=s, order_parameter_stderr=ds,
                       director_angle=r["director_angle"][bodies], solid_fraction=nu, number=number),
                  {"figure": "Guo & Curtis 2015, Annu. Rev. Fluid Mech. 47:21, Fig. 7 (after Guo et al. 2013c)",
                   "order_parameter": "largest eigenvalue of Q = <3/2 u u - I/2> over the symmetry axes",
                   "source": os.path.abspath(os.path.join(out, "sweep"))})
print("figure  %s/fig7.png, .pdf; data %s/fig7.h5" % (out, out))
