#!/usr/bin/python3
"""DEM chute depth profiles against the Bagnold profile of mu(I).

Reads DIR/results.h5 of `bagnold dem` (Scene/Preset = chute) and writes DIR/chute_dem.png and
DIR/comparison.txt. With x down the slope, z = y - base the height above the base and H the flow
height, a uniform mu(I) flow has (continuum/include/bagnold/continuum/bagnold_profile.h)
    p(z) = phi rho g cos(theta) (H - z),   tau(z) = tan(theta) p(z),   I uniform = I_b,
    u(z) = (2/3) (I_b / d) sqrt(phi g cos(theta)) [H^(3/2) - (H - z)^(3/2)].
H is the height where the solid fraction has fallen to half its bulk value phi_b (the mean over the
middle half of the layer); I_b is fitted to the DEM velocity by least squares over 0 <= z <= H (one
parameter, closed form), so the comparison tests the shape of the profile.
Usage: plot.py DIR
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def flow_height(z, phi, nominal):
    """Height where phi falls to half its bulk value, and the bulk value."""
    bulk = np.mean(phi[(z > 0.25 * nominal) & (z < 0.75 * nominal)])
    above = np.nonzero((z > 0.5 * nominal) & (phi < 0.5 * bulk))[0]
    k = above[0]
    # linear interpolation between the last node above and the first below half the bulk value
    h = z[k - 1] + (0.5 * bulk - phi[k - 1]) * (z[k] - z[k - 1]) / (phi[k] - phi[k - 1])
    return h, bulk


def main(folder):
    with h5py.File(f"{folder}/results.h5", "r") as f:
        z = f["/profile/height"][:]
        phi = f["/profile/solid_fraction"][:]
        u = f["/profile/velocity_x"][:]
        stress = f["/profile/stress"][:].reshape(-1, 3, 3)
        zb = f["/profile/binned/height"][:]
        ub = f["/profile/binned/velocity_x"][:]
        nb = f["/profile/binned/particles"][:]
        t = f["/timeseries/time"][:]
        vx = f["/timeseries/mean_velocity_x"][:]
        s = {k: f["/summary/" + k][()] for k in f["/summary"].keys()}
    d, rho, g, theta = s["diameter"], s["density"], s["gravity"], s["inclination"]
    h, phi_b = flow_height(z, phi, s["depth"])
    inside = (z >= 0) & (z <= h)

    # One-parameter least squares: u = A shape(z), A = sum(u shape) / sum(shape^2).
    shape = h**1.5 - np.clip(h - z, 0, None) ** 1.5
    a = np.sum(u[inside] * shape[inside]) / np.sum(shape[inside] ** 2)
    i_b = 1.5 * a * d / np.sqrt(phi_b * g * np.cos(theta))
    u_fit = a * shape
    rms = np.sqrt(np.mean((u[inside] - u_fit[inside]) ** 2)) / np.max(u[inside])

    p = stress[:, 1, 1]  # sigma_yy, compressive positive
    tau = -stress[:, 0, 1]  # shear stress carried across planes of constant y, positive down the slope
    lithostatic = phi_b * rho * g * np.cos(theta) * np.clip(h - z, 0, None)
    bulk = (z > 0.2 * h) & (z < 0.8 * h)
    mu_eff = np.mean(tau[bulk] / p[bulk])
    shear_rate = np.gradient(u, z)
    inertial = shear_rate * d / np.sqrt(np.maximum(p, 1e-30) / rho)
    base_ratio = np.interp(0.1 * h, z, p) / np.interp(0.1 * h, z, lithostatic)

    lines = [
        f"inclination                 {np.degrees(theta):.2f} deg   tan(theta) = {np.tan(theta):.4f}",
        f"flow height H               {h / d:.2f} d (nominal {s['depth'] / d:.1f} d)",
        f"bulk solid fraction phi_b   {phi_b:.4f}   (std over the middle half {np.std(phi[bulk]):.4f})",
        f"Bagnold fit                 I_b = {i_b:.4f}, rms misfit {100 * rms:.2f}% of the surface velocity",
        f"surface velocity            {np.interp(h, z, u) / np.sqrt(g * d):.3f} sqrt(g d)",
        f"tau/p in the bulk           {mu_eff:.4f}   (uniform flow: tan(theta) = {np.tan(theta):.4f})",
        f"local I in the bulk         {np.mean(inertial[bulk]):.4f} +- {np.std(inertial[bulk]):.4f}",
        f"p(0.1 H) / lithostatic      {base_ratio:.4f}",
        f"steadiness                  kinetic energy change over the window {s['kinetic_energy_relative_change']:.3f}",
        f"flowing / base spheres      {int(s['flowing_particles'])} / {int(s['base_particles'])}",
    ]
    text = "\n".join(lines)
    print(text)
    with open(f"{folder}/comparison.txt", "w") as out:
        out.write(text + "\n")

    fig, ax = plt.subplots(1, 5, figsize=(17, 4.2), sharey=False)
    zd = z / d
    ax[0].plot(u / np.sqrt(g * d), zd, label="DEM (coarse-grained)")
    keep = nb > 0.5 * nb.max()
    ax[0].plot(ub[keep] / np.sqrt(g * d), zb[keep] / d, "o", ms=3, label="DEM (binned)")
    ax[0].plot(u_fit[inside] / np.sqrt(g * d), zd[inside], "k--", label=f"Bagnold, I_b = {i_b:.3f}")
    ax[0].set_xlabel("u / sqrt(g d)")
    ax[1].plot(phi, zd)
    ax[1].axvline(phi_b, color="k", ls=":", label=f"phi_b = {phi_b:.3f}")
    ax[1].set_xlabel("solid fraction")
    ax[2].plot(p / (rho * g * d), zd, label="sigma_yy")
    ax[2].plot(tau / (rho * g * d), zd, label="tau_xy")
    ax[2].plot(lithostatic / (rho * g * d), zd, "k--", label="phi_b rho g cos(theta) (H - z)")
    ax[2].plot(np.tan(theta) * lithostatic / (rho * g * d), zd, "k:", label="tan(theta) times that")
    ax[2].set_xlabel("stress / (rho g d)")
    ax[3].plot(np.where(inside, tau / np.maximum(p, 1e-30), np.nan), zd, label="tau / p")
    ax[3].axvline(np.tan(theta), color="k", ls="--", label="tan(theta)")
    ax[3].plot(np.where(inside, inertial, np.nan), zd, label="I")
    ax[3].set_xlabel("mu and I")
    ax[4].plot(t / np.sqrt(d / g), vx / np.sqrt(g * d))
    ax[4].set_xlabel("t / sqrt(d/g)")
    ax[4].set_ylabel("mean u / sqrt(g d)")
    for k in range(4):
        ax[k].set_ylim(-1, 1.3 * h / d)
        ax[k].axhline(h / d, color="grey", lw=0.5)
        ax[k].legend(fontsize=7)
    ax[0].set_ylabel("z / d")
    fig.suptitle(f"DEM chute, theta = {np.degrees(theta):.1f} deg, H = {h / d:.1f} d")
    fig.tight_layout()
    fig.savefig(f"{folder}/chute_dem.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
