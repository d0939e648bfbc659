#!/usr/bin/python3
"""DEM against the continuum on the closure fitted to shear cells of the same particles.

Reads what run.sh wrote in OUT: sweep/ (shear cells), fit_mu/closure.json (tau/p), fit_mu_yy/closure.json
(tau/sigma_yy) and fit_phi/closure.json, chute_dem/theta_*/, chute/theta_*/ and chute_yy/theta_*/ (DEM
chutes, continuum chutes on either closure), hopper_dem/D_*/ and hopper/D_*/
(DEM and continuum silos). Writes OUT/dem_vs_continuum.{png,pdf}, OUT/dem_vs_continuum.h5 (the
numbers behind them) and OUT/summary.txt.

Chute. A uniform layer of depth H on a slope theta has p = phi rho g cos(theta) (H - z) and
tau = tan(theta) p, so mu(I) = tan(theta) fixes one inertial number through the depth,
    I_b = I_0 (tan theta - mu_s) / (mu_2 - tan theta),
and the Bagnold profile u(z) = (2/3)(I_b/d) sqrt(phi g cos theta) [H^{3/2} - (H - z)^{3/2}].
The continuum chute solves for it (its own error against the closed form is printed); the DEM
profile is compared with it at the DEM's flow height H and bulk solid fraction phi_b. The
surface velocity is proportional to I_b, so the fit's covariance C gives the prediction's relative
error d(I_b)/I_b with the gradient g = dI_b/d(mu_s, mu_2, I_0), var = g^T C g; the DEM side carries
the blocking standard error of its coarse-grained velocity.

Why they differ: the shear cells measure mu = tau/p and I with the mean pressure p = tr(sigma)/3,
while the chute's weight fixes tau/sigma_yy = tan(theta). With the normal-stress ratio
r = sigma_yy/p of the DEM bulk, the grains sit on the fitted curve at mu(I_r) = r tan(theta), and the
Bagnold profile (du/dz = I sqrt(p/rho_s)/d, p = sigma_yy/r) scales with I_r/sqrt(r): that profile,
u_cont I_r / (I_b sqrt(r)), is the comparison with the normal stresses carried. The DEM bulk's own
tau/p and I (0.2 H < z < 0.8 H) are set against the fitted law at that I.

Silo. W_DEM (kg/s) of the slot silo of depth L is W_DEM / L per metre, the continuum's unit; the
ratio's error is the DEM's standard error (the continuum's discretisation error, 0.4% between the
meshes that converge, is below it). With three widths or more, Beverloo's
W = C rho_b sqrt(g) (D - k d)^{3/2} is fitted to both (studies/beverloo.py).

usage: plot.py OUT
"""
import csv
import glob
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
from beverloo import fit_beverloo  # noqa: E402
from continuum_inputs import flow_height  # noqa: E402  (studies/chute_dem: H and phi_b of a DEM profile)
from study_data import parameter_values, save_figure, write_figure_data  # noqa: E402


def fitted_closure(path):
    c = json.load(open(path))
    names = c["parameter_order"]
    return {n: c["parameters"][n]["value"] for n in names}, {n: c["parameters"][n]["stderr"] for n in names}, \
        names, np.array(c["covariance"]), c


def mu_law(p, i):
    return p["mu_s"] + (p["mu_2"] - p["mu_s"]) / (1 + p["I_0"] / i)


def bagnold_inertial_number(p, t):
    """I_b with mu(I_b) = t, and its gradient in (mu_s, mu_2, I_0)."""
    ms, m2, i0 = p["mu_s"], p["mu_2"], p["I_0"]
    i_b = i0 * (t - ms) / (m2 - t)
    return i_b, {"mu_s": -i0 / (m2 - t), "mu_2": -i0 * (t - ms) / (m2 - t) ** 2, "I_0": (t - ms) / (m2 - t)}


def finished_pairs(out, kind, pattern):
    """(DEM results.h5, continuum summary.h5) of every run OUT/KIND_dem/PATTERN that both finished."""
    for dem_dir in sorted(glob.glob(os.path.join(out, kind + "_dem", pattern))):
        dem = os.path.join(dem_dir, "results.h5")
        cont = os.path.join(out, kind, os.path.basename(dem_dir), "summary.h5")
        if os.path.exists(dem) and os.path.exists(cont):
            yield dem, cont


def on_sigma_yy(out, dem_dir, closure, us_dem, us_dem_se, theta):
    """The continuum chute on the tau/sigma_yy closure (OUT/chute_yy): u_s, and the DEM / continuum ratio
    with its DEM and fit errors; None where that run is not there."""
    cont = os.path.join(out, "chute_yy", os.path.basename(dem_dir), "summary.h5")
    if closure is None or not os.path.exists(cont):
        return None
    par, names, cov = closure
    with h5py.File(cont, "r") as f:
        zc, uc = f["/profile/z"][:], f["/profile/velocity"][:]
        us = float(f["/summary/surface_velocity"][()])
    i_b, grad = bagnold_inertial_number(par, np.tan(theta))
    gvec = np.array([grad[n] for n in names])
    return dict(z_cont_yy=zc, u_cont_yy=uc, us_cont_yy=us, I_b_yy=i_b, ratio_yy=us_dem / us,
                ratio_yy_se_dem=us_dem_se / us, ratio_yy_se_fit=us_dem / us * float(np.sqrt(gvec @ cov @ gvec)) / i_b)


def read_chutes(out, mu_par, mu_names, mu_cov, yy_closure):
    rows = []
    for dem, cont in finished_pairs(out, "chute", "theta_*"):
        with h5py.File(dem, "r") as f:
            z, phi = f["/profile/height"][:], f["/profile/solid_fraction"][:]
            u, u_se = f["/profile/velocity_x"][:], f["/profile/velocity_x_stderr"][:]
            stress = f["/profile/stress"][:].reshape(-1, 3, 3)
            s = {k: f["/summary/" + k][()] for k in f["/summary"].keys()}
        with h5py.File(cont, "r") as f:
            zc, uc, ue = f["/profile/z"][:], f["/profile/velocity"][:], f["/profile/exact_velocity"][:]
            us_cont = float(f["/summary/surface_velocity"][()])
            us_exact = float(f["/summary/exact_surface_velocity"][()])
        d, g, theta = s["diameter"], s["gravity"], s["inclination"]
        h, phi_b = flow_height(z, phi, s["depth"])
        inside = (z >= 0) & (z <= h)
        i_b, grad = bagnold_inertial_number(mu_par, np.tan(theta))
        gvec = np.array([grad[n] for n in mu_names])
        i_b_se = float(np.sqrt(gvec @ mu_cov @ gvec))
        us_dem, us_dem_se = float(np.interp(h, z, u)), float(np.interp(h, z, u_se))
        u_cont_at_dem = np.interp(z[inside], zc, uc)
        shape = h ** 1.5 - np.clip(h - z, 0, None) ** 1.5
        amplitude = np.sum(u[inside] * shape[inside]) / np.sum(shape[inside] ** 2)
        bulk = (z > 0.2 * h) & (z < 0.8 * h)
        # The shear cell's mu and I take the mean pressure tr(sigma)/3; the chute's weight is carried
        # by sigma_yy = r tr(sigma)/3, so mu(I) = tan(theta) holds for tau/sigma_yy, and tau/p = r tan(theta).
        p_yy, tau, p_mean = stress[:, 1, 1], -stress[:, 0, 1], np.trace(stress, axis1=1, axis2=2) / 3
        local_i = np.gradient(u, z) * d / np.sqrt(np.maximum(p_mean, 1e-30) / s["density"])
        r = float(np.mean(p_yy[bulk] / p_mean[bulk]))
        # The fitted law with the normal-stress ratio r: mu(I_r) = r tan(theta), and the Bagnold profile,
        # du/dz = I sqrt(p / rho_s) / d with p = sigma_yy / r, scales with I_r / sqrt(r).
        i_r, grad_r = bagnold_inertial_number(mu_par, r * np.tan(theta))
        gvec_r = np.array([grad_r[n] for n in mu_names])
        us_r = us_cont * i_r / i_b / np.sqrt(r)
        mu_fit_bulk = mu_law(mu_par, float(np.mean(local_i[bulk])))
        rows.append(dict(
            theta=np.degrees(theta), tan_theta=np.tan(theta), H=h, phi_b=phi_b, d=d, g=g,
            z=z[inside], u=u[inside], u_se=u_se[inside], z_cont=zc, u_cont=uc, u_exact=ue,
            I_b=i_b, I_b_se=i_b_se,
            us_dem=us_dem, us_dem_se=us_dem_se, us_cont=us_cont, us_exact=us_exact,
            ratio=us_dem / us_cont,
            ratio_se_dem=us_dem_se / us_cont, ratio_se_fit=us_dem / us_cont * i_b_se / i_b,
            profile_error=float(np.sqrt(np.mean((u[inside] - u_cont_at_dem) ** 2)) / us_cont),
            cont_error=float(np.max(np.abs(uc - ue)) / us_exact),
            slip=float(np.interp(0.0, z, u)) / us_dem,
            I_b_dem_shape=1.5 * amplitude * d / np.sqrt(phi_b * g * np.cos(theta)),
            I_local_bulk=float(np.mean(local_i[bulk])), I_local_bulk_std=float(np.std(local_i[bulk])),
            mu_bulk=float(np.mean(tau[bulk] / p_mean[bulk])), mu_yy_bulk=float(np.mean(tau[bulk] / p_yy[bulk])),
            mu_fit_bulk=mu_fit_bulk, normal_stress_ratio=r, I_r=i_r, I_r_se=float(np.sqrt(gvec_r @ mu_cov @ gvec_r)),
            us_r=us_r, ratio_r=us_dem / us_r,
            ke_change=float(s["kinetic_energy_relative_change"])))
        yy = on_sigma_yy(out, os.path.dirname(dem), yy_closure, us_dem, us_dem_se, theta)
        if yy:
            rows[-1].update(yy)
    return rows


def read_silos(out):
    rows = []
    for dem, cont in finished_pairs(out, "hopper", "D_*"):
        with h5py.File(dem, "r") as f:
            p = parameter_values(f.attrs["parameters"])
            s = {k: f["/summary/" + k][()] for k in ("discharge_rate", "discharge_rate_stderr", "bulk_density",
                                                       "gravity", "steady", "max_overlap")}
        with h5py.File(cont, "r") as f:
            w_cont = float(f["/summary/discharge_rate"][()])
            converged = bool(f["/solver/converged"][()])
        d = float(p["Particles/Equivalent diameter"])
        depth = float(p["Hopper/Depth"]) * d
        w_dem, w_dem_se = s["discharge_rate"] / depth, s["discharge_rate_stderr"] / depth
        rows.append(dict(D=float(p["Hopper/Orifice width"]) * d, d=d, width=float(p["Hopper/Width"]),
                         rho_b=s["bulk_density"], g=s["gravity"], steady=bool(s["steady"]),
                         max_overlap=float(s["max_overlap"]), W_dem=w_dem, W_dem_se=w_dem_se, W_cont=w_cont,
                         converged=converged, ratio=w_dem / w_cont, ratio_se=w_dem_se / w_cont))
    rows.sort(key=lambda r: r["D"])
    return rows


def main(out):
    with h5py.File(os.path.join(out, "sweep", "sweep.h5"), "r") as f:
        pts = f["points"]
        ok = pts["status"][:] == 0
        sweep = {k: pts[k][:][ok] for k in ("inertial_number", "inertial_number_stderr", "friction_coefficient",
                                             "friction_coefficient_stderr", "solid_fraction", "solid_fraction_stderr")}
    ratios = []
    for path in sorted(glob.glob(os.path.join(out, "sweep", "points", "*", "results.h5"))):
        with h5py.File(path, "r") as f:
            stress = f["/summary/stress"][()].reshape(3, 3)
        ratios.append(stress[1, 1] / (np.trace(stress) / 3))
    mu_par, mu_se, mu_names, mu_cov, mu_doc = fitted_closure(os.path.join(out, "fit_mu", "closure.json"))
    phi_par, phi_se, _, _, _ = fitted_closure(os.path.join(out, "fit_phi", "closure.json"))
    curve = list(csv.DictReader(open(os.path.join(out, "fit_mu", "fit-curves.csv"))))
    yy_path = os.path.join(out, "fit_mu_yy", "closure.json")
    yy = fitted_closure(yy_path) if os.path.exists(yy_path) else None
    chutes = read_chutes(out, mu_par, mu_names, mu_cov, yy and (yy[0], yy[2], yy[3]))
    silos = read_silos(out)

    lines = ["DEM against the continuum on the closure fitted to shear cells of the same particles",
             "", "1. Shear cells (%d points, I = %.3g-%.3g): mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I)"
             % (len(sweep["inertial_number"]), sweep["inertial_number"].min(), sweep["inertial_number"].max())]
    lines += ["   %-5s = %.4f +- %.4f" % (n, mu_par[n], mu_se[n]) for n in mu_names]
    lines += ["   chi2_reduced = %.2f; phi(I) = phi_c - a I: phi_c = %.4f +- %.4f, a = %.4f +- %.4f"
              % (mu_doc["chi2_reduced"], phi_par["phi_c"], phi_se["phi_c"], phi_par["a"], phi_se["a"]),
              "   mu = tau / p and I with the mean pressure p = tr(sigma)/3; sigma_yy / p = %.3f-%.3f in the cells"
              % (min(ratios), max(ratios))]
    lines += ["", "2. Chute: DEM against the continuum chute on the fitted closure (same theta, H, phi_b)",
              "   theta  H/d   phi_b  phi(I_b)  I_b(fit)          u_s/sqrt(gd): DEM     continuum  "
              "ratio DEM/cont (+- DEM, +- fit)  profile err  slip   cont vs exact  KE change"]
    for c in chutes:
        unit = np.sqrt(c["g"] * c["d"])
        lines.append("   %5.1f %5.2f %6.4f %7.4f  %6.4f +- %6.4f  %7.3f +- %5.3f  %7.3f    %6.3f (+- %5.3f, +- %5.3f)"
                     "         %6.3f  %5.3f  %9.1e   %+6.3f" % (
                         c["theta"], c["H"] / c["d"], c["phi_b"], phi_par["phi_c"] - phi_par["a"] * c["I_b"],
                         c["I_b"], c["I_b_se"], c["us_dem"] / unit, c["us_dem_se"] / unit, c["us_cont"] / unit,
                         c["ratio"], c["ratio_se_dem"], c["ratio_se_fit"], c["profile_error"], c["slip"],
                         c["cont_error"], c["ke_change"]))
    lines += ["   (profile err: rms of u_DEM - u_cont over 0 <= z <= H over u_s,cont; slip: u_DEM(0)/u_s,DEM;"
              " cont vs exact: max |u_cont - u_Bagnold| / u_s)",
              "   Why: the DEM bulk against the fitted law, both with p = tr(sigma)/3; r = sigma_yy / p",
              "   theta  tau/sigma_yy  tan(theta)  r      I_bulk (DEM)     tau/p   mu_fit(I_bulk)  I_b(DEM shape)"
              "  I_r (mu(I_r) = r tan)  u_s,r/sqrt(gd)  ratio DEM/(cont with r)"]
    for c in chutes:
        lines.append("   %5.1f  %7.4f      %7.4f    %6.4f  %6.4f +- %5.3f  %6.4f  %6.4f          %6.4f          "
                     "%6.4f +- %6.4f       %7.3f         %6.3f +- %5.3f" % (
                         c["theta"], c["mu_yy_bulk"], c["tan_theta"], c["normal_stress_ratio"], c["I_local_bulk"],
                         c["I_local_bulk_std"], c["mu_bulk"], c["mu_fit_bulk"], c["I_b_dem_shape"], c["I_r"],
                         c["I_r_se"], c["us_r"] / np.sqrt(c["g"] * c["d"]), c["ratio_r"],
                         c["ratio_r"] * np.hypot(c["us_dem_se"] / c["us_dem"], c["I_r_se"] / c["I_r"])))
    if yy:
        lines += ["   The closure fitted on sigma_yy instead (tau/sigma_yy against I = gamma d / sqrt(sigma_yy / rho_s)): "
                  + ", ".join("%s = %.4f +- %.4f" % (n, yy[0][n], yy[1][n]) for n in yy[2])
                  + "; chi2_reduced = %.2f" % yy[4]["chi2_reduced"],
                  "   theta  I_b(fit yy)  u_s continuum (yy)/sqrt(gd)  ratio DEM/cont (+- DEM, +- fit)"]
        for c in chutes:
            if "ratio_yy" in c:
                lines.append("   %5.1f  %8.4f     %10.3f                  %6.3f (+- %5.3f, +- %5.3f)" % (
                    c["theta"], c["I_b_yy"], c["us_cont_yy"] / np.sqrt(c["g"] * c["d"]), c["ratio_yy"],
                    c["ratio_yy_se_dem"], c["ratio_yy_se_fit"]))
    lines += ["", "3. Silo: W per metre of slot, DEM (W / L) against the continuum silo on the fitted closure",
              "   D/d   rho_b   W_DEM (kg/m/s)      W_cont    ratio DEM/cont     DEM steady  converged"]
    for s in silos:
        lines.append("   %4.1f  %6.1f  %7.4f +- %6.4f  %8.4f   %6.3f +- %5.3f    %-5s       %s" % (
            s["D"] / s["d"], s["rho_b"], s["W_dem"], s["W_dem_se"], s["W_cont"], s["ratio"], s["ratio_se"],
            s["steady"], s["converged"]))
    beverloo = {}
    if len(silos) >= 3:
        D = np.array([s["D"] for s in silos])
        scale = np.array([s["rho_b"] * np.sqrt(s["g"]) for s in silos])
        d = silos[0]["d"]
        W_dem = np.array([s["W_dem"] for s in silos])
        W_cont = np.array([s["W_cont"] for s in silos])
        beverloo["DEM"] = fit_beverloo(D, W_dem, [s["W_dem_se"] for s in silos], scale, d, 1.5)
        # The continuum's W carry their discretisation error: 0.4% between the meshes that converge at
        # D = 4 d (Refinement 0-1, Orifice refinement 2-3; finer ones stall, studies/continuum_hopper).
        beverloo["continuum"] = fit_beverloo(D, W_cont, 4e-3 * W_cont, scale, d, 1.5)
        for name, b in beverloo.items():
            lines.append("   Beverloo (slot, per metre) %-9s C = %.3f +- %.3f, k = %.2f +- %.2f, chi2/dof = %.2f"
                         % (name, b["C"], b["C_stderr"], b["k"], b["k_stderr"], b["chi2_reduced"]))

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    ax[0].errorbar(sweep["inertial_number"], sweep["friction_coefficient"], xerr=sweep["inertial_number_stderr"],
                   yerr=sweep["friction_coefficient_stderr"], fmt="o", color="k", ms=4, label="DEM shear cells")
    cx = np.array([float(r["x"]) for r in curve])
    cy, cs = np.array([float(r["value"]) for r in curve]), np.array([float(r["stderr"]) for r in curve])
    ax[0].plot(cx, cy, "-", color="C0", label="fit: $\\mu_s$ = %.3f, $\\mu_2$ = %.3f, $I_0$ = %.3f"
               % (mu_par["mu_s"], mu_par["mu_2"], mu_par["I_0"]))
    ax[0].fill_between(cx, cy - 1.96 * cs, cy + 1.96 * cs, color="C0", alpha=0.25, lw=0, label="95% band")
    for k, c in enumerate(chutes):
        ax[0].errorbar([c["I_local_bulk"]], [c["mu_bulk"]], xerr=[c["I_local_bulk_std"]], fmt="s", color="C%d" % (k + 1),
                       ms=5, label="DEM chute %.0f deg (bulk)" % c["theta"])
    ax[0].set_xscale("log")
    ax[0].set_xlabel("inertial number I")
    ax[0].set_ylabel(r"$\mu = \tau / p$")
    ax[0].legend(fontsize=7)
    for k, c in enumerate(chutes):
        col, scale = "C%d" % (k + 1), np.sqrt(c["g"] * c["d"])
        ax[1].fill_betweenx(c["z"] / c["d"], (c["u"] - 2 * c["u_se"]) / scale, (c["u"] + 2 * c["u_se"]) / scale,
                            color=col, alpha=0.3, lw=0)
        ax[1].plot(c["u"] / scale, c["z"] / c["d"], "-", color=col, label="DEM %.0f deg" % c["theta"])
        ax[1].plot(c["u_cont"] / scale, c["z_cont"] / c["d"], "--", color=col, label="continuum, fitted closure")
        ax[1].plot(c["u_exact"] / scale, c["z_cont"] / c["d"], ":", color="k", lw=1)
        ax[1].plot(c["u_exact"] * c["us_r"] / c["us_exact"] / scale, c["z_cont"] / c["d"], "-.", color=col, lw=1)
        if "u_cont_yy" in c:
            ax[1].plot(c["u_cont_yy"] / scale, c["z_cont_yy"] / c["d"], ls=(0, (5, 1, 1, 1)), color=col, lw=1.5)
    ax[1].plot([], [], ":", color="k", lw=1, label="exact Bagnold profile")
    ax[1].plot([], [], "-.", color="grey", lw=1, label=r"Bagnold with $\mu(I) = r \tan\theta$, $r = \sigma_{yy}/p$")
    if any("u_cont_yy" in c for c in chutes):
        ax[1].plot([], [], ls=(0, (5, 1, 1, 1)), color="grey", lw=1.5,
                   label=r"continuum, closure fitted on $\tau/\sigma_{yy}$")
    ax[1].set_xlabel(r"$u / \sqrt{g d}$")
    ax[1].set_ylabel("z / d")
    ax[1].legend(fontsize=7)
    if silos:
        Dd = np.array([s["D"] / s["d"] for s in silos])
        ax[2].errorbar(Dd, [s["W_dem"] for s in silos], yerr=[2 * s["W_dem_se"] for s in silos], fmt="o", color="k",
                       label="DEM (W / L), 2 s.e.")
        ax[2].plot(Dd, [s["W_cont"] for s in silos], "s", color="C3", label="continuum, fitted closure")
        Ds = np.linspace(Dd.min(), Dd.max(), 50)
        for (name, b), col in zip(beverloo.items(), ("k", "C3")):
            rho_b = np.mean([s["rho_b"] for s in silos])
            ax[2].plot(Ds, rho_b * np.sqrt(silos[0]["g"]) * np.clip(b["a"] * Ds * silos[0]["d"] + b["b"], 0, None) ** 1.5,
                       "-", color=col, lw=1, label="Beverloo %s: C = %.2f, k = %.2f" % (name, b["C"], b["k"]))
        ax[2].set_xlabel("orifice width D / d")
        ax[2].set_ylabel("W per metre of slot (kg/(m s))")
        ax[2].legend(fontsize=7)
    fig.tight_layout()

    datasets = {"sweep/" + k: v for k, v in sweep.items()}
    for c in chutes:
        for k in ("z", "u", "u_se", "z_cont", "u_cont", "u_exact"):
            datasets["chute/theta_%g/%s" % (c["theta"], k)] = c[k]
        for k in ("H", "phi_b", "I_b", "I_b_se", "us_dem", "us_dem_se", "us_cont", "ratio", "ratio_se_dem",
                  "ratio_se_fit", "profile_error", "slip", "cont_error", "normal_stress_ratio", "I_local_bulk",
                  "mu_bulk", "mu_fit_bulk", "I_r", "I_r_se", "us_r", "ratio_r", "us_cont_yy", "I_b_yy", "ratio_yy",
                  "ratio_yy_se_dem", "ratio_yy_se_fit"):
            if k in c:
                datasets["chute/theta_%g/%s" % (c["theta"], k)] = c[k]
    for k in ("D", "W_dem", "W_dem_se", "W_cont", "ratio", "ratio_se", "rho_b"):
        datasets["silo/" + k] = [s[k] for s in silos]
    for name, b in beverloo.items():
        for k in ("C", "C_stderr", "k", "k_stderr", "chi2_reduced"):
            datasets["beverloo/%s/%s" % (name, k)] = b[k]
    write_figure_data(os.path.join(out, "dem_vs_continuum.h5"), datasets, {
        "source": "studies/dem_vs_continuum/plot.py " + out,
        "units": "SI: z, H, D in m; u in m/s; W in kg/(m s) per metre of slot",
        "definitions": "ratio = DEM / continuum; chute ratio_se_dem from the DEM blocking error, ratio_se_fit from "
                       "the fit covariance; profile_error = rms(u_DEM - u_cont) / u_s,cont over 0 <= z <= H"})
    save_figure(fig, out, "dem_vs_continuum", lines)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
