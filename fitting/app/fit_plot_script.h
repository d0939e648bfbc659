#pragma once
// The plotting script `bagnold fit` writes next to its results: data with error bars, the fitted
// curve and its 95% confidence band per group of the other inputs, and the normalized residuals.
namespace bagnold::app {

inline constexpr const char* fit_plot_script = R"PY(#!/usr/bin/env python3
"""Draws the fit of `bagnold fit`: python3 plot_fit.py DIR writes DIR/fit-report.png and .pdf.

Reads DIR/fit-data.csv (points: abscissa, response, stderr, prediction, group) and
DIR/fit-curves.csv (group, abscissa, value, stderr of the fitted curve)."""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return {h: [float(r[k]) for r in body] for k, h in enumerate(header)}


def main(folder):
    data = read(os.path.join(folder, "fit-data.csv"))
    curves = read(os.path.join(folder, "fit-curves.csv"))
    with open(os.path.join(folder, "closure.json")) as f:
        closure = json.load(f)
    meta = {}
    with open(os.path.join(folder, "fit-data.csv")) as f:
        for line in f:
            if line.startswith("# ") and ":" in line:
                key, value = line[2:].split(":", 1)
                meta[key.strip()] = value.strip()
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
    groups = sorted(set(data["group"]))
    for g in groups:
        color = "C%d" % (int(g) % 10)
        pts = [k for k, v in enumerate(data["group"]) if v == g]
        label = meta.get("group %d" % int(g), "")
        ax.errorbar([data["x"][k] for k in pts], [data["y"][k] for k in pts],
                    yerr=[1.96 * data["stderr"][k] for k in pts], fmt="o", ms=4, color=color,
                    capsize=2, label=("data " + label).strip())
        cs = [k for k, v in enumerate(curves["group"]) if v == g]
        x = [curves["x"][k] for k in cs]
        f = [curves["value"][k] for k in cs]
        s = [curves["stderr"][k] for k in cs]
        ax.plot(x, f, "-", color=color)
        ax.fill_between(x, [a - 1.96 * b for a, b in zip(f, s)], [a + 1.96 * b for a, b in zip(f, s)],
                        color=color, alpha=0.25, lw=0)
        axr.plot([data["x"][k] for k in pts],
                 [(data["y"][k] - data["prediction"][k]) / data["stderr"][k] for k in pts], "o", ms=4, color=color)
    axr.axhline(0, color="k", lw=0.8)
    for level in (-2, 2):
        axr.axhline(level, color="k", lw=0.5, ls=":")
    params = ", ".join("%s = %.4g +- %.2g" % (n, closure["parameters"][n]["value"], closure["parameters"][n]["stderr"])
                       for n in closure["parameter_order"])
    ax.set_title("%s: %s\nchi2_red = %.3g, %d points" % (closure["law"], params, closure["chi2_reduced"],
                                                          closure["points"]), fontsize=8)
    ax.set_ylabel(meta.get("response", "response"))
    if meta.get("log_x") == "1":
        ax.set_xscale("log")
    axr.set_xlabel(meta.get("abscissa", "x"))
    axr.set_ylabel("(y - f) / stderr")
    ax.legend(fontsize=7)
    ax.text(0.01, 0.01, "error bars and band: 95%", transform=ax.transAxes, fontsize=7)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(folder, "fit-report." + ext), dpi=150)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
)PY";

}  // namespace bagnold::app
