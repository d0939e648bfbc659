#!/usr/bin/env bash
# Smoke version of studies/speed_accuracy (`bagnold study speed-accuracy --quick`): 200 spheres at
# nu = 0.5. The Verlet skin must not change the physics (skins 0.1 and 0.4 agree within three
# standard errors); a five times longer step (factor 0.1 against 0.02) takes five times fewer steps
# per strain and keeps the pressure within 5% plus three standard errors (the stability map finds
# the error below a few per cent up to 0.2 t_c). The contact-law chart has its two curves, Hertz
# (the reference) and linear, at nearly the same steps per strain (contact times pi against 2.94
# delta_max/v at the speed scale, within 10%).
source "$(dirname "$0")/command_test_setup.sh"
expect smoke 0 "physics unchanged by the skin" -- study speed-accuracy --quick --output sa
for f in speed_accuracy.png speed_accuracy.pdf speed_accuracy.h5 summary.txt; do
  [ -s "sa/$f" ] || { echo "FAIL: sa/$f missing"; exit 1; }
done
/usr/bin/python3 - sa/speed_accuracy.h5 <<'PY' || exit 1
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f["skin"].attrs["physics_unchanged"] == 1
    g = f["time_step"]
    value, steps = list(g["value"][:]), g["steps_per_strain"][:]
    coarse, fine = value.index(0.1), value.index(0.02)
    err, sigma = g["pressure_error"][coarse], g["pressure_error_sigma"][coarse]
    law = f["contact_model"]
    levels = [v.strip() for v in law.attrs["series_levels"].split(",")]
    series, law_steps, law_err = list(law["series"][:]), law["steps_per_strain"][:], law["pressure_error"][:]
print("factor 0.1: |p/p_ref - 1| = %.3f +- %.3f, steps per strain %.0f against %.0f" % (err, sigma, steps[coarse], steps[fine]))
assert abs(steps[fine] / steps[coarse] - 5) < 0.1, steps
assert err < 0.05 + 3 * sigma, (err, sigma)
assert levels == ["hertz-mindlin", "linear"], levels
hertz, linear = series.index(0), series.index(1)
print("steps per strain: Hertz %.0f, linear %.0f" % (law_steps[hertz], law_steps[linear]))
assert law_err[hertz] == 0 and abs(law_steps[linear] / law_steps[hertz] - 1) < 0.1, law_steps
PY
[ $fails = 0 ] && echo "speed-accuracy study smoke run passed" || exit 1
