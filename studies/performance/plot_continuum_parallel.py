"""Table and plot of continuum_parallel.sh's runs.csv: for each scene, size and process count, the unknowns, the
median solve time and CPU time over the rounds with their spread ((max - min) / median: the noise of the shared
machine), the FGMRES iterations per linear system (median and largest), and where both process counts ran, the
speed-up t1/t2 (the median of the per-round ratios, with their smallest and largest value) and the CPU time of
the 2 processes over that of 1; then the exponent b of a least-squares fit t ~ unknowns^b of the solve time and of
the CPU time (over all sizes, and over the sizes from 1e4 unknowns, where the fixed costs no longer dominate).
Usage: plot_continuum_parallel.py RUNS.csv PLOT.png"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

runs = defaultdict(dict)  # (scene, r) -> {(processes, round): row}
for row in csv.DictReader(open(sys.argv[1])):
    runs[(row["scene"], int(row["r"]))][(int(row["processes"]), int(row["round"]))] = row


def spread(values):
    return (values.max() - values.min()) / np.median(values)


figure, axes = plt.subplots(1, 3, figsize=(15, 4))
for scene, marker in (("chute", "o"), ("hopper", "s")):
    sizes = sorted(r for s, r in runs if s == scene)
    if not sizes:
        continue
    print(f"\n{scene}: median over rounds; spread = (max - min) / median; FGMRES iterations per linear system")
    print(f"{'r':>2} {'np':>2} {'unknowns':>9} {'rounds':>6} {'solve [s]':>9} {'spread':>6} {'cpu [s]':>9} "
          f"{'spread':>6} {'systems':>7} {'per system':>13} {'load':>9}")
    series = defaultdict(lambda: defaultdict(list))  # processes -> quantity -> list over sizes
    for r in sizes:
        rows = runs[(scene, r)]
        for np_ in sorted({p for p, k in rows}):
            rounds = sorted(k for p, k in rows if p == np_)
            pick = lambda key: np.array([float(rows[(np_, k)][key]) for k in rounds])
            t, c, loads = pick("solve_s"), pick("cpu_s"), pick("load")
            first = rows[(np_, rounds[0])]
            n = float(first["unknowns"])
            for key, value in (("unknowns", n), ("solve", np.median(t)), ("cpu", np.median(c)),
                               ("max_per_system", float(first["max_per_system"])),
                               ("median_per_system", float(first["median_per_system"]))):
                series[np_][key].append(value)
            print(f"{r:2d} {np_:2d} {n:9.0f} {len(rounds):6d} {np.median(t):9.3f} {spread(t):6.2f} {np.median(c):9.2f} "
                  f"{spread(c):6.2f} {first['systems']:>7} {first['median_per_system'] + ' / ' + first['max_per_system']:>13} "
                  f"{loads.min():4.1f}-{loads.max():4.1f}")
        both = sorted(k for p, k in rows if p == 1 and (2, k) in rows)
        if both:
            ratio = np.array([float(rows[(1, k)]["solve_s"]) / float(rows[(2, k)]["solve_s"]) for k in both])
            cpu = np.array([float(rows[(2, k)]["cpu_s"]) / float(rows[(1, k)]["cpu_s"]) for k in both])
            print(f"   t1/t2 = {np.median(ratio):.2f} ({ratio.min():.2f} - {ratio.max():.2f}) over {len(both)} rounds, "
                  f"cpu2/cpu1 = {np.median(cpu):.2f}")
    for np_, s in sorted(series.items()):
        unknowns = np.array(s["unknowns"])
        for label, mask in (("all sizes", unknowns > 0), ("from 1e4 unknowns", unknowns >= 1e4)):
            if mask.sum() >= 2:
                for quantity in ("solve", "cpu"):
                    b = np.polyfit(np.log(unknowns[mask]), np.log(np.array(s[quantity])[mask]), 1)[0]
                    print(f"  {np_} process(es): exponent of {quantity} time ~ unknowns^b, {label}: b = {b:.2f}")
        style = "-" if np_ == 1 else "--"
        axes[0].loglog(unknowns, s["cpu"], marker + style, label=f"{scene}, {np_} process(es)")
        axes[2].semilogx(unknowns, s["max_per_system"], marker + style, label=f"{scene}, {np_}: largest")
        axes[2].semilogx(unknowns, s["median_per_system"], marker + ":", label=f"{scene}, {np_}: median")
    if 1 in series and 2 in series and len(series[1]["solve"]) == len(series[2]["solve"]):
        axes[1].semilogx(series[1]["unknowns"], np.array(series[1]["solve"]) / np.array(series[2]["solve"]),
                         marker + "-", label=scene)
if axes[0].lines:
    n = np.array(axes[0].get_xlim())
    t = axes[0].lines[0].get_ydata()[0] * n / axes[0].lines[0].get_xdata()[0]
    axes[0].loglog(n, t, "k:", label="linear")
axes[0].set_xlabel("unknowns")
axes[0].set_ylabel("CPU time [s] (median over rounds)")
axes[0].legend(fontsize=7)
axes[1].axhline(1.7, color="k", ls=":", label="target 1.7")
axes[1].set_xlabel("unknowns")
axes[1].set_ylabel("t(1 process) / t(2 processes)")
axes[1].legend(fontsize=7)
axes[2].set_xlabel("unknowns")
axes[2].set_ylabel("FGMRES iterations per linear system")
axes[2].legend(fontsize=7)
figure.tight_layout()
figure.savefig(sys.argv[2], dpi=120)
print(f"\nplot: {sys.argv[2]}")
