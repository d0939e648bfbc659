#!/usr/bin/python3
"""Fit Beverloo's law to the runs of sweep.sh and plot it.

    /usr/bin/python3 studies/continuum_hopper/plot_beverloo.py OUT

Reads OUT/*/summary.h5 (the discharge rate W, the orifice width D, the grain diameter d, the bulk density and
gravity, the dimension), fits Beverloo's law W = C rho_b sqrt(g) (D - k d)^n, n = 3/2 in 2D and 5/2 in 3D, by
least squares on the relative residuals (Gauss-Newton in numpy, started from the straight line
W^{1/n} = a (D - k d)), prints C and k with their standard errors, compares the runs at two fill heights, and
writes OUT/beverloo.png and OUT/beverloo_fit.txt. Runs taller than the shortest H/D (the tall run) enter the
height check, not the fit. The local exponents d ln W / d ln D between neighbouring runs are printed too.
"""
import glob
import os
import sys

import h5py
import numpy as np


def read_runs(out):
    runs = []
    for path in sorted(glob.glob(os.path.join(out, "*", "summary.h5"))):
        with h5py.File(path, "r") as f:
            s = f["summary"]
            runs.append({name: float(s[name][()]) for name in
                         ("discharge_rate", "orifice_width", "particle_diameter", "bulk_density", "gravity", "height")})
            runs[-1]["dimension"] = float(s["dimension"][()]) if "dimension" in s else 2.0
            runs[-1]["name"] = os.path.basename(os.path.dirname(path))
    return runs


EXPONENT = 1.5  # n of W ~ (D - k d)^n: set from the runs' dimension in main()


def beverloo(D, C, k, d, scale):
    return C * scale * np.clip(D - k * d, 0.0, None) ** EXPONENT


def relative_residual_and_jacobian(D, W, C, k, d, scale):
    """(W_model - W) / W and its derivatives with respect to C and k."""
    model = beverloo(D, C, k, d, scale)
    jacobian = np.column_stack([model / C, -EXPONENT * C * scale * (D - k * d) ** (EXPONENT - 1.0) * d]) / W[:, None]
    return (model - W) / W, jacobian


def fit_beverloo(D, W, d, scale):
    """C, k, their standard errors and covariance, minimising sum ((W_model - W) / W)^2 (Gauss-Newton).

    The standard errors are those of the linearised least-squares problem with the residual variance
    estimated from the fit (n - 2 degrees of freedom): they measure how well the law describes the runs, not
    the discretisation error of each run (about 0.2%, see README)."""
    # Start: W^{1/n} is linear in D, with slope (C scale)^{1/n} and root k d.
    slope, intercept = np.polyfit(D, W ** (1.0 / EXPONENT), 1)
    C, k = slope ** EXPONENT / scale, -intercept / (slope * d)
    for _ in range(50):
        residual, jacobian = relative_residual_and_jacobian(D, W, C, k, d, scale)
        step, *_ = np.linalg.lstsq(jacobian, -residual, rcond=None)
        C, k = C + step[0], k + step[1]
        if np.all(np.abs(step) < 1e-12 * np.maximum(1.0, np.abs([C, k]))):
            break
    residual, jacobian = relative_residual_and_jacobian(D, W, C, k, d, scale)
    covariance = np.linalg.inv(jacobian.T @ jacobian) * (residual @ residual) / max(len(D) - 2, 1)
    return C, k, np.sqrt(np.diag(covariance)), covariance, residual


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    runs = read_runs(out)
    if not runs:
        sys.exit(f"no */summary.h5 under {out}")
    global EXPONENT
    EXPONENT = runs[0]["dimension"] - 0.5
    shortest = min(r["height"] / r["orifice_width"] for r in runs)
    fit_runs = [r for r in runs if abs(r["height"] / r["orifice_width"] - shortest) < 1e-6]
    D = np.array([r["orifice_width"] for r in fit_runs])
    W = np.array([r["discharge_rate"] for r in fit_runs])
    order = np.argsort(D)
    D, W = D[order], W[order]
    d, rho, g = fit_runs[0]["particle_diameter"], fit_runs[0]["bulk_density"], fit_runs[0]["gravity"]
    scale = rho * np.sqrt(g)

    lines = [f"{len(D)} runs, D/d = " + ", ".join(f"{x:.0f}" for x in D / d)]
    if len(D) >= 3:
        C, k, errors, covariance, residual = fit_beverloo(D, W, d, scale)
        lines.append(f"Beverloo {EXPONENT + 0.5:.0f}D fit W = C rho_b sqrt(g) (D - k d)^{EXPONENT}:  C = {C:.4f} +- {errors[0]:.4f},  "
                     f"k = {k:.3f} +- {errors[1]:.3f}  (correlation {covariance[0, 1] / errors.prod():+.3f})")
        lines.append("largest relative residual of the fit: %.2e" % np.abs(residual).max())
    else:
        C = k = None
    unit = "kg/(m s)" if EXPONENT == 1.5 else "kg/s"
    lines.append(f"D/d      W [{unit}]   W/(rho_b sqrt(g) D^{EXPONENT})")
    lines += [f"{x / d:5.0f}   {w:12.5g}   {w / (scale * x ** EXPONENT):10.4f}" for x, w in zip(D, W)]
    if len(D) >= 2:
        lines.append("local exponents d ln W / d ln D: " +
                     ", ".join(f"{e:.3f}" for e in np.diff(np.log(W)) / np.diff(np.log(D))))
    for tall in (r for r in runs if r not in fit_runs):
        same = [r for r in fit_runs if abs(r["orifice_width"] - tall["orifice_width"]) < 1e-12]
        if same:
            ratio = tall["discharge_rate"] / same[0]["discharge_rate"]
            lines.append(f"fill height: W(H = {tall['height'] / tall['orifice_width']:.0f} D) / W(H = {shortest:.0f} D) = "
                         f"{ratio:.5f} at D/d = {tall['orifice_width'] / d:.0f}")
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(out, "beverloo_fit.txt"), "w") as f:
        f.write(text + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    left.loglog(D / d, W, "o", label="mu(I) continuum, kept-full silo")
    right.plot(D / d, W / (scale * D ** EXPONENT), "o", label="continuum")
    if C is not None:
        x = np.linspace(D.min(), D.max(), 200)
        left.loglog(x / d, beverloo(x, C, k, d, scale), "-", label=f"Beverloo fit C = {C:.3f}, k = {k:.2f}")
        right.plot(x / d, beverloo(x, C, k, d, scale) / (scale * x ** EXPONENT), "-", label="Beverloo fit")
    left.set_xlabel("D / d")
    left.set_ylabel(f"W  [{unit}]")
    left.legend()
    right.set_xlabel("D / d")
    right.set_ylabel(f"W / (rho_b sqrt(g) D^{{{EXPONENT}}})")
    right.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "beverloo.png"), dpi=120)


if __name__ == "__main__":
    main()
