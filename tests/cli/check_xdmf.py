"""Checks DIR/particles.xmf against the HDF5 files it points to (used by test_particle_snapshots.sh):
it parses as XML, is a temporal collection with one Polyvertex grid per snapshot listed in
DIR/particles.h5, with increasing times, and every DataItem names a dataset that exists with the
declared dimensions and number type. Rigid bodies: unit quaternions and unit axes, the axis being the
body e_z rotated by the quaternion. Usage: check_xdmf.py DIR EXPECTED_SHAPE MIN_SNAPSHOTS."""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

folder, shape, min_snapshots = sys.argv[1], sys.argv[2], int(sys.argv[3])
root = ET.parse(os.path.join(folder, "particles.xmf")).getroot()
collection = root.find("Domain/Grid")
assert collection.get("GridType") == "Collection" and collection.get("CollectionType") == "Temporal"
grids = collection.findall("Grid")
with h5py.File(os.path.join(folder, "particles.h5"), "r") as index:
    written_shape = index.attrs["shape"]
    assert (written_shape.decode() if isinstance(written_shape, bytes) else written_shape) == shape, written_shape
    names = sorted(k for k in index if k.startswith("snapshot_"))
    assert len(names) == len(grids) == len(index["time"]) >= min_snapshots, (len(names), len(grids))
    for name in names:  # the index links reach every snapshot file
        assert index[name]["position"].shape[1] == 3
times = [float(g.find("Time").get("Value")) for g in grids]
assert all(b > a for a, b in zip(times, times[1:])), times

kinds = {("Float", "8"): "f8", ("Int", "8"): "i8", ("UInt", "4"): "u4"}
items = 0
for g in grids:
    topology = g.find("Topology")
    assert topology.get("TopologyType") == "Polyvertex"
    n = int(topology.get("NumberOfElements"))
    data = {}
    for item in g.iter("DataItem"):
        file_name, dataset = item.text.strip().split(":")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        with h5py.File(os.path.join(folder, file_name), "r") as f:
            assert dataset in f, f"{file_name}:{dataset} missing"
            d = f[dataset]
            assert d.shape == dims, (item.text, d.shape, dims)
            assert d.shape[0] == n
            kind = kinds[(item.get("NumberType"), item.get("Precision"))]
            assert d.dtype.kind == kind[0] or (kind[0] == "i" and d.dtype.kind == "u"), (dataset, d.dtype, kind)
            assert d.dtype.itemsize == int(kind[1]), (dataset, d.dtype)
            data[dataset.strip("/")] = d[()]
        items += 1
    assert g.find("Geometry/DataItem").text.endswith(":/position")
    if shape != "sphere":
        q, axis = data["orientation"], data["axis"]
        assert np.allclose(np.linalg.norm(q, axis=1), 1, atol=1e-9)
        w, x, y, z = q.T  # R e_z for the unit quaternion (w, x, y, z)
        ez = np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], axis=1)
        assert np.allclose(ez, axis, atol=1e-9)
    else:
        assert "orientation" not in data
print(f"{len(grids)} snapshots, {items} data items consistent with the HDF5 files")
