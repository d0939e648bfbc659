#!/usr/bin/env python3
"""The review's Fig. 6: snapshots of sheared disks and rods at nu = 0.5, each cylinder drawn as a
shaded, oriented cylinder (side surface and two end caps) from the last particle snapshot of each
point of a `bagnold sweep` of fig6/sweep.prm.

The view looks along the vorticity axis z (flow x to the right, gradient y up), slightly from above,
as the review's snapshots do. Each particle's colour is the angle between its long dimension and the
flow direction (the axis for a rod, the in-plane direction of the face for a disk is not unique, so
for disks the angle of the face normal from the gradient direction): aligned particles are dark.
Writes DIR/fig6.png/.pdf, DIR/fig6.h5 (per panel: aspect ratio, order parameter S, the angle of the
director from the flow direction) and DIR/summary.txt.
Usage: render.py DIR"""
import glob
import os
import sys

import h5py
import matplotlib
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from study_data import read_sweep, save_figure, summary_scalar, write_figure_data  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

SIDES = 20                                   # facets of a cylinder's side surface
LIGHT = np.array([-0.4, 0.5, 0.75])          # light direction in plot axes (x, z, y)
LIGHT /= np.linalg.norm(LIGHT)


def last_snapshot(point_folder):
    """Positions, axes, radii and lengths of the last snapshot (particles/NNNNNN.h5) of a point."""
    files = sorted(glob.glob(os.path.join(point_folder, "particles", "*.h5")))
    if not files:
        raise SystemExit("render.py: %s has no particle snapshot (Output/Snapshot interval = 0?)" % point_folder)
    with h5py.File(files[-1], "r") as f:
        return {k: f[k][()] for k in ("position", "axis", "radius", "length", "box_lengths")}, \
            float(f.attrs["strain"])


def cylinder_polygons(center, axis, radius, length):
    """The side facets (quads) and two end caps (SIDES-gons) of one cylinder, with outward normals."""
    helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    theta = np.linspace(0, 2 * np.pi, SIDES, endpoint=False)
    rim = radius * (np.outer(np.cos(theta), u) + np.outer(np.sin(theta), v))   # SIDES x 3
    top, bottom = center + 0.5 * length * axis + rim, center - 0.5 * length * axis + rim
    polygons, normals = [], []
    for k in range(SIDES):
        j = (k + 1) % SIDES
        polygons.append([bottom[k], bottom[j], top[j], top[k]])
        mid = 0.5 * (rim[k] + rim[j])
        normals.append(mid / np.linalg.norm(mid))
    polygons += [top, bottom[::-1]]
    normals += [axis, -axis]
    return polygons, normals


def misalignment(axes, aspect_ratio):
    """Angle (degrees) of each particle's long dimension from the flow direction: a rod's axis from
    x; a disk's face normal from the gradient direction y (a disk in the flow-vorticity plane has 0)."""
    component = np.abs(axes[:, 0] if aspect_ratio >= 1 else axes[:, 1])
    return np.degrees(np.arccos(np.clip(component, 0, 1)))


def draw_panel(ax, snap, aspect_ratio, title):
    """All cylinders of one snapshot, shaded (ambient + Lambert) and coloured by misalignment."""
    # Plot axes (x, z, y): flow to the right, vorticity into the screen, gradient up.
    swap = [0, 2, 1]
    box = snap["box_lengths"]
    angle = misalignment(snap["axis"], aspect_ratio)
    cmap = plt.get_cmap("viridis")
    polys, colors = [], []
    for p in range(len(snap["radius"])):
        # Wrap the centre into the box (positions are periodic; Lees-Edwards shifts images in x).
        c = np.mod(snap["position"][p], box) if len(box) == 3 else snap["position"][p]
        facets, normals = cylinder_polygons(c[swap], snap["axis"][p][swap], snap["radius"][p], snap["length"][p])
        base = np.array(cmap(angle[p] / 90.0)[:3])
        for facet, n in zip(facets, normals):
            polys.append(facet)
            colors.append(np.clip(base * (0.45 + 0.7 * max(0.0, float(np.dot(n, LIGHT)))), 0, 1))
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colors, edgecolors="none", linewidths=0))
    ax.facet_count = len(polys)
    lx, ly, lz = (box[0], box[1], box[2]) if len(box) == 3 else (box[0], box[1], box[0])
    for a in (0, lx):                       # the periodic box's edges
        for b in (0, ly):
            ax.plot([a, a], [0, lz], [b, b], color="0.6", lw=0.6)
    for b in (0, ly):
        for c in (0, lz):
            ax.plot([0, lx], [c, c], [b, b], color="0.6", lw=0.6)
    for a in (0, lx):
        for c in (0, lz):
            ax.plot([a, a], [c, c], [0, ly], color="0.6", lw=0.6)
    ax.set_xlim(0, lx)
    ax.set_ylim(0, lz)
    ax.set_zlim(0, ly)
    ax.set_box_aspect((lx, lz, ly))
    ax.view_init(elev=12, azim=-78)          # along the vorticity axis, a little from above
    ax.set_axis_off()
    ax.set_title(title, fontsize=10)
    return angle


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/fig6"
    t = read_sweep(out)
    points = [k for k in range(len(t["status"])) if t["status"][k] == 0]
    if not points:
        raise SystemExit("render.py: no finished point in %s" % out)
    fig = plt.figure(figsize=(5.2 * len(points), 5.0))
    fig.subplots_adjust(left=0, right=0.86, bottom=0.04, top=0.92, wspace=0)
    rows = {"aspect_ratio": [], "order_parameter": [], "order_parameter_stderr": [], "director_angle": [],
            "mean_misalignment": [], "strain": [], "facets": []}
    lines = ["Fig. 6: sheared cylinders at nu = %.2f, mu = %.2f, e = %.2f" % (
        t["solid_fraction"][points[0]], t["friction"][points[0]], t["restitution"][points[0]]),
        "L/d     N     strain  S (order parameter)  director angle from flow (deg)  mean misalignment (deg)"]
    for j, k in enumerate(points):
        ar = float(t["aspect_ratio"][k])
        folder = os.path.join(out, "points", "%04d" % k)
        snap, strain = last_snapshot(folder)
        s, s_err = float(t["order_parameter"][k]), summary_scalar(out, k, "order_parameter_stderr")
        director = float(np.degrees(t["director_angle"][k]))  # the table holds radians
        ax = fig.add_subplot(1, len(points), j + 1, projection="3d")
        kind = "disks" if ar < 1 else "rods"
        angle = draw_panel(ax, snap, ar, "(%s) %s, AR = L/d = %g\nS = %.2f, strain %.1f" % (
            "abcdefgh"[j], kind, ar, s, strain))
        for key, value in (("aspect_ratio", ar), ("order_parameter", s), ("order_parameter_stderr", s_err),
                           ("director_angle", director), ("mean_misalignment", angle.mean()), ("strain", strain),
                           ("facets", ax.facet_count)):
            rows[key].append(value)
        lines.append("%-6g %5d   %5.1f   %.3f +- %.3f       %8.1f                     %8.1f" % (
            ar, len(snap["radius"]), strain, s, s_err, director, angle.mean()))
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0, 90))
    bar = fig.colorbar(sm, ax=fig.axes, shrink=0.5, pad=0.02)
    bar.set_label("misalignment (deg): rod axis from flow x, disk normal from gradient y", fontsize=8)
    fig.text(0.02, 0.03, "view along the vorticity axis z: flow x to the right, gradient y up", fontsize=8)
    write_figure_data(os.path.join(out, "fig6.h5"), rows,
                      {"director_angle": "angle (deg) of the order tensor's director from the flow direction",
                       "mean_misalignment": "mean angle (deg) of rod axes from x, or of disk normals from y",
                       "facets": "polygons drawn per panel: %d side facets and 2 caps per cylinder" % SIDES,
                       "source": os.path.abspath(out)})
    save_figure(fig, out, "fig6", lines)


main()
