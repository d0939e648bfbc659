#!/usr/bin/env python3
"""Speed against accuracy, one chart per numerical knob, from the sweeps `run.sh` writes to
DIR/<knob>/ (time_step, number, skin, stiffness; those present are drawn).

Accuracy: |p/p_ref - 1| and |tau/tau_ref - 1| of the normalized stresses against the knob's
converged end (smallest time step, largest N, the default skin 0.2, stiffest grains), with the two
points' standard errors combined. Cost: wall-clock seconds per strain unit of each point, measured
with one worker per sweep; on a shared machine only the points of one sweep compare, and steps per
strain (machine-independent) are printed beside them. Each chart marks the cheapest setting within
2% and within 5% of the reference (pressure). For the skin, which must not change the physics, the
summary states whether every point agrees with the reference within three standard errors.
Writes DIR/speed_accuracy.png/.pdf, DIR/speed_accuracy.h5 and DIR/summary.txt.
Usage: plot.py DIR"""
import os
import sys

import h5py
import matplotlib
import matplotlib.ticker
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from study_data import read_sweep, summary_scalar  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# knob folder: (sweep column, label, how the reference point is chosen)
KNOBS = {
    "time_step": ("run.time_step_factor", "time step factor $\\Delta t/t_c$", min),
    "number": ("particles.number", "number of spheres N", max),
    "skin": ("run.neighbor_skin", "Verlet skin / d", lambda values: 0.2 if 0.2 in values else sorted(values)[len(values) // 2]),
    "stiffness": ("material.young_modulus", "Young's modulus E (Pa)", max),
    "contact_model": ("run.time_step_factor", "Hertz vs linear law, over $\\Delta t/t_c$", min),
}
# Knobs whose points form one curve per level of a second, text-valued column. The reference is
# chosen among the first level's points: for the contact law, Hertz (the elastic law of spheres)
# at its smallest time step, so that the linear law's error includes its departure from Hertz.
SERIES = {"contact_model": "material.contact_model"}

out = sys.argv[1] if len(sys.argv) > 1 else "out/speed-accuracy"
present = [k for k in KNOBS if os.path.exists(os.path.join(out, k, "sweep.h5"))]
if not present:
    sys.exit("plot.py: no knob sweep under %s (expected %s)" % (out, ", ".join(k + "/sweep.h5" for k in KNOBS)))
lines = ["speed against accuracy: error of the normalized stresses against each knob's reference;",
         "cost in wall seconds per strain (compare within one knob only) and steps per strain"]
fig, axes = plt.subplots(1, len(present), figsize=(4.6 * len(present), 4.2), squeeze=False)
data = h5py.File(os.path.join(out, "speed_accuracy.h5"), "w")
for ax, knob in zip(axes[0], present):
    column, label, choose = KNOBS[knob]
    folder = os.path.join(out, knob)
    t = read_sweep(folder)
    ok = np.flatnonzero(t["status"] == 0)
    value = t[column][ok]
    series, levels = np.zeros(len(ok), dtype=int), [""]
    if knob in SERIES:
        with h5py.File(os.path.join(folder, "sweep.h5"), "r") as f:
            levels = [v.strip() for v in f["points/" + SERIES[knob]].attrs["levels"].decode().split(",")]
        series = t[SERIES[knob]][ok].astype(int)
    first = [j for j in range(len(ok)) if series[j] == 0]
    ref = ok[first[[value[j] for j in first].index(choose([value[j] for j in first]))]]
    setting = ["%s%g" % (levels[series[j]] + " " if levels[series[j]] else "", value[j]) for j in range(len(ok))]
    cost = t["wall_time"][ok] / t["strain"][ok]
    steps = np.array([summary_scalar(folder, k, "steps") for k in ok]) / t["strain"][ok]
    err = {}
    for key in ("normalized_pressure", "normalized_shear_stress"):
        rel = t[key + "_stderr"] / t[key]
        err[key] = np.abs(t[key][ok] / t[key][ref] - 1)
        err[key + "_sigma"] = np.hypot(rel[ok], rel[ref]) * (ok != ref)
    g = data.create_group(knob)
    for name, v in (("value", value), ("seconds_per_strain", cost), ("steps_per_strain", steps),
                    ("pressure_error", err["normalized_pressure"]), ("pressure_error_sigma", err["normalized_pressure_sigma"]),
                    ("shear_stress_error", err["normalized_shear_stress"]),
                    ("shear_stress_error_sigma", err["normalized_shear_stress_sigma"])):
        g.create_dataset(name, data=v)
    g.attrs["knob"], g.attrs["reference"] = column, float(t[column][ref])
    if knob in SERIES:
        g.create_dataset("series", data=series)
        g.attrs["series"], g.attrs["series_levels"] = SERIES[knob], ", ".join(levels)
    lines.append("")
    lines.append("%s (reference %s)" % (label.replace("$", "").replace("\\Delta t/t_c", "dt/t_c"),
                                        setting[list(ok).index(ref)]))
    lines.append("  value        s/strain   steps/strain  |p/p_ref-1|  |tau/tau_ref-1|  +-sigma(p)")
    for j in np.argsort(cost):
        lines.append("  %-10s  %9.3g   %10.4g     %8.4f     %8.4f        %.4f" % (
            setting[j], cost[j], steps[j], err["normalized_pressure"][j], err["normalized_shear_stress"][j],
            err["normalized_pressure_sigma"][j]))
    for tol in (0.02, 0.05):
        within = [j for j in np.argsort(cost) if err["normalized_pressure"][j] < tol]
        if within:
            j = within[0]
            lines.append("  cheapest within %d%%: %s (%.3g s/strain)" % (100 * tol, setting[j], cost[j]))
            ax.scatter(cost[j], max(err["normalized_pressure"][j], 1e-4), s=160, facecolors="none",
                       edgecolors="C%d" % (3 if tol == 0.02 else 1), label="cheapest within %d%%" % (100 * tol))
    if knob == "skin":
        unchanged = all(err["normalized_pressure"][j] <= 3 * err["normalized_pressure_sigma"][j] and
                        err["normalized_shear_stress"][j] <= 3 * err["normalized_shear_stress_sigma"][j]
                        for j in range(len(ok)) if ok[j] != ref)
        g.attrs["physics_unchanged"] = int(unchanged)
        lines.append("  physics unchanged by the skin (all within 3 standard errors): %s" % ("yes" if unchanged else "NO"))
    for level, (fmt, line) in zip(range(len(levels)), (("o", "-"), ("s", "--"), ("^", "-."))):
        o = [j for j in np.argsort(cost) if series[j] == level]
        for key, color, name in (("normalized_pressure", "C0", "p"), ("normalized_shear_stress", "C2", "$\\tau$")):
            shown = np.maximum(err[key][o], 1e-4)  # the reference itself (error 0) drawn at the axis floor
            ax.errorbar(cost[o], shown, yerr=err[key + "_sigma"][o], fmt=fmt + line, ms=4, color=color,
                        label=name + (" " + levels[level] if levels[level] else ""))
    for j in range(len(ok)):
        ax.annotate("%g" % value[j], (cost[j], max(err["normalized_pressure"][j], 1e-4)), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    for tol in (0.02, 0.05):
        ax.axhline(tol, color="grey", lw=0.6, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    # A sweep's costs often span less than a decade: short plain labels on the minor ticks.
    ax.xaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%.2g"))
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.2g"))
    ax.tick_params(axis="x", which="both", labelsize=7)
    ax.set_xlabel("cost: wall seconds per strain")
    ax.set_ylabel("relative error against the reference")
    ax.set_title(label, fontsize=10)
    ax.legend(fontsize=7)
data.close()
fig.tight_layout()
for ext in ("png", "pdf"):
    fig.savefig(os.path.join(out, "speed_accuracy." + ext), dpi=150)
summary = "\n".join(lines) + "\n"
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write(summary)
print(summary, end="")
print("figure  %s/speed_accuracy.png, .pdf; data %s/speed_accuracy.h5" % (out, out))
