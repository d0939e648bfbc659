#!/usr/bin/env python3
"""The review's Fig. 8b: polar distributions of the mean normal and tangential branch lengths,
<l_n>(theta) and <l_t>(theta), in the flow-gradient plane for particles of increasing platyness in
quasi-static shear, from a `bagnold sweep` of fig8/sweep.prm.

theta is the angle of the contact normal from the flow direction x; the engine bins it over
[0, pi) (a contact and its reverse are the same contact), so each distribution is drawn over the
full circle by symmetry, theta + pi. Lengths are in equivalent diameters. The curves are the
second-order Fourier forms whose amplitudes the engine fits (Azema & Radjai 2010):
<l_n> = <l> [1 + a_ln cos 2(theta - theta_ln)] and <l_t> = -<l> a_lt sin 2(theta - theta_lt);
a polar plot draws |<l_t>|, as the review's figure does (a four-leaved rose).
Writes DIR/fig8.png/.pdf, DIR/fig8.h5 (distributions, a_ln, a_lt per shape) and DIR/summary.txt;
the finished points of further sweep folders (e.g. a point rerun with other settings) join DIR's.
Usage: plot.py DIR [MORE_SWEEP_DIRS...]"""
import os
import re
import sys

import h5py
import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from study_data import read_sweep, save_figure, write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def point_data(out, k):
    """Branch-length distributions and the fitted anisotropies of point k (None if it has none)."""
    path = os.path.join(out, "points", "%04d" % k, "results.h5")
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        c = f["distributions/contacts"]
        d = {key: c[key][:] for key in ("angle", "mean_normal_branch", "mean_tangential_branch",
                                        "mean_normal_branch_stderr", "mean_tangential_branch_stderr",
                                        "contact_density")}
        a, a_err = f["summary/anisotropies"][:], f["summary/anisotropies_stderr"][:]
        directions = f["summary/anisotropy_directions"][:]
        d["inertial_number"] = float(f["summary/inertial_number"][()])
        parameters = f.attrs["parameters"]
        parameters = parameters.decode() if isinstance(parameters, bytes) else str(parameters)
        d["sphere"] = re.search(r"set Shape\s*=\s*sphere\b", parameters) is not None
        modulus = float(re.search(r"set Young modulus\s*=\s*([0-9.eE+-]+)", parameters).group(1))
        pressure = float(re.search(r"set Pressure\s*=\s*([0-9.eE+-]+)", parameters).group(1))
        d["stiffness"] = modulus / pressure
    d["a_ln"], d["a_lt"], d["a_ln_stderr"], d["a_lt_stderr"] = a[3], a[4], a_err[3], a_err[4]
    d["theta_ln"], d["theta_lt"] = directions[3], directions[4]
    return d


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/fig8"
    sweeps = [(folder, read_sweep(folder)) for folder in [out] + sys.argv[2:]]
    points = [(folder, t, k) for folder, t in sweeps for k in range(len(t["status"])) if t["status"][k] == 0]
    failed = [(folder, t, k) for folder, t in sweeps for k in range(len(t["status"])) if t["status"][k] != 0]
    if not points:
        raise SystemExit("plot.py: no finished point in %s" % out)
    diameter = float(points[0][1]["diameter"][points[0][2]])
    fig, axes = plt.subplots(2, len(points), subplot_kw={"projection": "polar"},
                             figsize=(3.1 * len(points), 6.6), squeeze=False)
    lines = ["Fig. 8: branch-length fabric in quasi-static shear (mu = %.2f, fixed pressure)" % points[0][1]["friction"][points[0][2]],
             "shape          L/d    eta=1-L/d   I        nu      a_ln            a_lt            <l>/d   E/p"]
    rows = {k: [] for k in ("aspect_ratio", "platyness", "is_sphere", "inertial_number", "solid_fraction", "a_ln",
                            "a_ln_stderr", "a_lt", "a_lt_stderr", "mean_branch", "E_over_p", "angle", "normal_branch",
                            "tangential_branch")}
    for j, (folder, t, k) in enumerate(points):
        d = point_data(folder, k)
        ar = float(t["aspect_ratio"][k])
        sphere = d["sphere"]
        eta = 0.0 if sphere else 1 - ar
        theta = np.concatenate([d["angle"], d["angle"] + np.pi])
        ln = np.tile(d["mean_normal_branch"], 2) / diameter
        lt = np.tile(d["mean_tangential_branch"], 2) / diameter
        mean_l = float(np.mean(d["mean_normal_branch"])) / diameter
        fine = np.linspace(0, 2 * np.pi, 361)
        # Top row <l_n>, bottom row |<l_t>|, each on its own radial scale (|<l_t>| is a few per cent of d).
        for ax, values, fit, style, color, label in (
                (axes[0][j], ln, mean_l * (1 + d["a_ln"] * np.cos(2 * (fine - d["theta_ln"]))), "o", "C0",
                 r"$\langle\ell_n\rangle/d$"),
                (axes[1][j], np.abs(lt), np.abs(mean_l * d["a_lt"] * np.sin(2 * (fine - d["theta_lt"]))), "s", "C3",
                 r"$|\langle\ell_t\rangle|/d$")):
            ax.plot(np.append(theta, theta[0]), np.append(values, values[0]), style, ms=2.5, color=color)
            ax.plot(fine, fit, "-", color=color, label=label)
            top = max(values.max(), fit.max())
            if top < 1e-6:  # a sphere's <l_t>: zero up to round-off, drawn at the centre
                top = 0.0
                ax.set_title("(zero: branch along the normal)", fontsize=7, y=-0.12)
            ax.set_rmax(1.2 * top if top > 0 else 1.0)
            ax.set_rticks([round(0.5 * top, 3)] if top > 0 else [])
            ax.tick_params(axis="y", labelsize=6)
            ax.set_xticks(np.radians([0, 90, 180, 270]))
            ax.set_xticklabels(["x", "y", "", ""], fontsize=8)
        ax = axes[0][j]
        name = "spheres" if sphere else "disks L/d = %g" % ar
        ax.set_title("%s\n$\\eta$ = %.2f: $a_{ln}$ = %.3f, $a_{lt}$ = %.3f" % (name, eta, d["a_ln"], d["a_lt"]),
                     fontsize=8)
        lines.append("%-14s %-6g %-10.2f  %-8.3g %-7.3f %.3f +- %.3f   %.3f +- %.3f   %.3f   %.0e" % (
            "sphere" if sphere else "cylinder", ar, eta, d["inertial_number"], t["solid_fraction"][k], d["a_ln"],
            d["a_ln_stderr"], d["a_lt"], d["a_lt_stderr"], mean_l, d["stiffness"]))
        for key, value in (("aspect_ratio", ar), ("platyness", eta), ("is_sphere", int(sphere)),
                           ("inertial_number", d["inertial_number"]), ("solid_fraction", t["solid_fraction"][k]),
                           ("a_ln", d["a_ln"]), ("a_ln_stderr", d["a_ln_stderr"]), ("a_lt", d["a_lt"]),
                           ("a_lt_stderr", d["a_lt_stderr"]), ("mean_branch", mean_l), ("E_over_p", d["stiffness"]), ("angle", d["angle"]),
                           ("normal_branch", d["mean_normal_branch"] / diameter),
                           ("tangential_branch", d["mean_tangential_branch"] / diameter)):
            rows[key].append(value)
    for row in axes:
        row[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(-0.3, 1.12))
    fig.suptitle("branch-length fabric, quasi-static shear (I = %.2g): flatter particles, larger anisotropy"
                 % np.median(rows["inertial_number"]), fontsize=9)
    fig.tight_layout()
    for folder, t, k in failed:
        reason = re.search(r"bagnold: (.*?)\. The time step", t["error"][k])
        lines.append("%s point %d (L/d %g) failed: %s" % (folder, k, t["aspect_ratio"][k],
                                                          reason.group(1) if reason else t["error"][k][:80]))
    write_figure_data(os.path.join(out, "fig8.h5"), rows,
                      {"platyness": "eta = 1 - L/d for disks (flat cylinders), 0 for spheres",
                       "normal_branch": "<l_n>(angle) / d_eq, angle of the contact normal from x in [0, pi)",
                       "tangential_branch": "<l_t>(angle) / d_eq (signed)",
                       "a_ln": "<l_n> ~ <l> [1 + a_ln cos 2(t - t_ln)] (engine's fit)",
                       "a_lt": "<l_t> ~ -<l> a_lt sin 2(t - t_lt) (engine's fit)", "source": os.path.abspath(out)})
    save_figure(fig, out, "fig8", lines)


main()
