"""What the shape studies' plot scripts (fig4, fig5, fig7) share: the finished points of a sweep of
cylinders and spheres, each labelled by its shape, and the review's dimension ratio."""
import numpy as np

from study_data import read_sweep


def shape_points(folder):
    """The finished points (status 0) of the `bagnold sweep` in `folder` as {column: array}, plus
    'sphere' (True for spheres: the Particles/Shape level of the point, else the base file's
    cylinders) and 'label' ("spheres" or "AR 2"), sorted by aspect ratio."""
    t = read_sweep(folder)
    ok = t["status"] == 0
    if "particles.shape" in t:
        import h5py  # the levels of a text-valued column are an attribute of sweep.h5
        with h5py.File(folder + "/sweep.h5", "r") as f:
            levels = [s.strip() for s in f["points/particles.shape"].attrs["levels"].decode().split(",")]
        sphere = np.array([levels[int(k)] == "sphere" for k in t["particles.shape"]])
    else:
        sphere = np.zeros(len(ok), dtype=bool)
    rows = {k: (np.asarray(v)[ok]) for k, v in t.items()}
    rows["sphere"] = sphere[ok]
    rows["label"] = np.array(["spheres" if s else "AR %g" % a for s, a in zip(rows["sphere"], rows["aspect_ratio"])])
    order = np.lexsort((rows["solid_fraction"], rows["aspect_ratio"], ~rows["sphere"]))
    rows = {k: v[order] for k, v in rows.items()}
    rows["failed"] = {int(p): t["error"][int(p)] for p in np.flatnonzero(~ok)}
    return rows


def dimension_ratio(aspect_ratio):
    """max(L/d, d/L): rods (L/d > 1) and disks (L/d < 1) on one axis, as in the review's Fig. 7."""
    a = np.asarray(aspect_ratio, dtype=float)
    return np.maximum(a, 1 / a)


def curves(rows, key, mask=None):
    """{label: (indices sorted by solid fraction)} of the rows selected by `mask`, spheres first."""
    mask = np.ones(len(rows["label"]), dtype=bool) if mask is None else mask
    result = {}
    for k in np.flatnonzero(mask):
        result.setdefault(rows["label"][k], []).append(k)
    return {label: sorted(ks, key=lambda k: rows[key][k]) for label, ks in result.items()}


# One colour and marker per aspect ratio in every shape figure: disks squares and pentagons, rods
# triangles, the equant cylinder a diamond, spheres black circles.
_STYLES = {0.25: ("C0", "p"), 0.5: ("C1", "s"), 1.0: ("C2", "D"), 2.0: ("C3", "^"), 4.0: ("C4", "v"), 6.0: ("C5", ">")}


def style(label):
    """matplotlib keyword arguments (colour, marker) of a curve labelled by `shape_points`."""
    if label == "spheres":
        return dict(color="k", marker="o")
    colour, marker = _STYLES.get(float(label.split()[1]), ("C7", "x"))
    return dict(color=colour, marker=marker)
