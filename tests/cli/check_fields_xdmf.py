"""Checks DIR/fields.xmf and the coarse-grained fields of a shear-cell run in DIR/results.h5 (used by
test_coarse_grained_fields.sh): the XDMF parses as XML and describes one 3DCoRectMesh whose sizes,
origin and spacing are the grid's; every DataItem names a dataset of results.h5 with the declared
dimensions and number type; and the node averages of the fields are the run's bulk values over the
same window (nodes hold cell averages, so this is exact up to rounding): the mean density is the
solid fraction times the material density, and the mean kinetic and contact stresses are
/summary/stress_kinetic and /summary/stress_collisional. Usage: check_fields_xdmf.py DIR AXES."""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

folder, axes = sys.argv[1], sys.argv[2]
root = ET.parse(os.path.join(folder, "fields.xmf")).getroot()
grids = root.findall("Domain/Grid")
assert len(grids) == 1 and grids[0].get("GridType") == "Uniform"
grid = grids[0]
topology = grid.find("Topology")
assert topology.get("TopologyType") == "3DCoRectMesh"
mesh = tuple(int(n) for n in topology.get("Dimensions").split())
origin, spacing = (np.array(item.text.split(), float) for item in grid.findall("Geometry/DataItem"))

with h5py.File(os.path.join(folder, "results.h5"), "r") as f:
    fields = f["fields"]
    written_axes = fields.attrs["grid_axes"]
    written_axes = written_axes.decode() if isinstance(written_axes, bytes) else written_axes
    assert written_axes == axes, written_axes
    lengths = f["summary/box_lengths"][()].ravel()  # x, y, z
    for a, name in enumerate("xyz"):
        slot = 2 - a  # the mesh lists z, y, x
        if name in axes.split():
            assert mesh[slot] > 1
            assert np.isclose(spacing[slot] * mesh[slot], lengths[a], rtol=1e-12), (name, spacing, lengths)
            assert np.isclose(origin[slot], 0.5 * spacing[slot], rtol=1e-12)
        else:
            assert mesh[slot] == 1
    items = 0
    for attribute in grid.findall("Attribute"):
        item = attribute.find("DataItem")
        file_name, dataset = item.text.strip().split(":")
        assert file_name == "results.h5", file_name
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        assert dataset in f, f"{dataset} missing"
        assert f[dataset].shape == dims, (dataset, f[dataset].shape, dims)
        assert dims[:3] == mesh, (dataset, dims, mesh)
        assert (item.get("NumberType"), item.get("Precision")) == ("Float", "8") and f[dataset].dtype == np.float64
        assert f[dataset].attrs["unit"], dataset
        items += 1
    assert items == 12, items  # six fields and their standard errors

    # Node averages against the bulk values of the same window.
    def mean(name):
        return fields[name][()].reshape(-1, *fields[name].shape[3:]).mean(axis=0)
    material = mean("density") / f["summary/solid_fraction"][()]  # the spheres' density, 2500 kg/m^3
    stress_kinetic = f["summary/stress_kinetic"][()]
    stress_contact = f["summary/stress_collisional"][()]
    assert np.allclose(mean("kinetic_stress").reshape(3, 3), stress_kinetic, rtol=1e-9,
                       atol=1e-9 * np.abs(stress_kinetic).max()), (mean("kinetic_stress"), stress_kinetic)
    assert np.allclose(mean("contact_stress").reshape(3, 3), stress_contact, rtol=1e-9,
                       atol=1e-9 * np.abs(stress_contact).max()), (mean("contact_stress"), stress_contact)
    assert np.isclose(material, 2500.0, rtol=1e-9), material
print(f"{items} data items consistent with results.h5; node averages are the bulk values")
