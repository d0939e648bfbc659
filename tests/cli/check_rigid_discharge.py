"""The checks of a rigid-body silo's results.h5 that the rigid hopper command tests share: mass
conserved (inserted = in the scene + removed, to round-off), at least 50 bodies poured, and a
discharge (the discharged mass never falls and passes a fifth of the fill). Returns the file open,
for the caller's own checks."""
import h5py
import numpy as np


def check_rigid_discharge(name):
    f = h5py.File(name)
    s = f["summary"]
    inserted, inside, removed = s["inserted_mass"][()], s["mass_in_scene"][()], s["removed_mass"][()]
    assert abs(inserted - inside - removed) <= 1e-12 * inserted, (name, inserted, inside, removed)
    assert s["inserted_particles"][()] >= 50, (name, s["inserted_particles"][()])
    m = f["timeseries/discharged_mass"][()]
    assert np.all(np.diff(m) >= 0) and m[-1] > 0.2 * s["fill_mass"][()], (name, "the silo did not discharge", m[-1], s["fill_mass"][()])
    return f
