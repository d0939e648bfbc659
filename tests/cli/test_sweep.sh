#!/usr/bin/env bash
# `bagnold sweep`: grid and explicit points, the table, resuming, a failed point that does not stop
# the sweep, refusal to mix two sweeps in one folder, and bad axis values caught before any run.
source "$(dirname "$0")/command_test_setup.sh"

write_cell_prm base.prm 200 1 0.3
write_prm sweep.prm "Sweep/Base=base.prm" \
  "Sweep/Axes=Shear cell/Solid fraction = 0.2, 0.3; Material/Contact model = hertz-mindlin, linear" \
  "Sweep/Points=Shear cell/Solid fraction = 0.25 & Run/Time step = 2e-5" "Sweep/Workers=2"

"$bagnold" sweep sweep.prm > out.txt 2> err.txt
rc=$?
[ $rc = 3 ] || fail "first run: exit $rc, expected 3 (one point is unstable)"
grep -q "5 points: 4 finished, 1 failed" out.txt || fail "first run summary: $(cat out.txt)"
grep -q "unstable" sweep/points/0004/failed.json || fail "failed point lacks its error"
[ -e sweep/points/0004/summary.json ] && fail "failed point has a summary"
python3 - <<'PY' || fail "sweep.csv content"
import csv
rows = [r for r in csv.DictReader(l for l in open("sweep/sweep.csv") if not l.startswith("#"))]
assert len(rows) == 5, len(rows)
# The last axis varies fastest; explicit points follow the grid.
assert [r["shear_cell.solid_fraction"] for r in rows] == ["0.2", "0.2", "0.3", "0.3", "0.25"], rows
assert [r["material.contact_model"] for r in rows[:4]] == ["hertz-mindlin", "linear"] * 2
assert [r["status"] for r in rows] == ["0", "0", "0", "0", "1"]
assert rows[4]["pressure"] == "nan"
for r in rows[:4]:
    assert float(r["pressure"]) > 0 and float(r["pressure_stderr"]) >= 0
    assert abs(float(r["solid_fraction"]) - float(r["shear_cell.solid_fraction"])) < 1e-6
PY

# Resume: finished points are kept (same files), a missing one is redone, the failed one is kept.
before=$(stat -c %Y sweep/points/0000/results.h5)
rm sweep/points/0002/summary.json
sleep 1
"$bagnold" sweep sweep.prm > out.txt 2> err.txt
grep -q "3 finished earlier, 1 failed earlier" err.txt && grep -q ", 1 to run" err.txt || fail "resume: $(head -1 err.txt)"
[ "$(stat -c %Y sweep/points/0000/results.h5)" = "$before" ] || fail "resume rewrote a finished point"
[ -e sweep/points/0002/summary.json ] || fail "resume did not redo point 2"

# A different definition into the same folder is refused and changes nothing.
"$bagnold" sweep sweep.prm --set "Sweep/Axes=Shear cell/Solid fraction = 0.1" > out.txt 2> err.txt
rc=$?
[ $rc = 2 ] && grep -q "holds a different sweep" err.txt || fail "mixed sweeps: exit $rc $(cat err.txt)"

# Bad values are caught before any point runs, naming the point and the parameter.
"$bagnold" sweep sweep.prm --output bad --set "Sweep/Axes=Shear cell/Solid fraction = 0.2, 0.9" > out.txt 2> err.txt
rc=$?
[ $rc = 2 ] && grep -q "Sweep point 1" err.txt && grep -q "Shear cell/Solid fraction" err.txt || fail "bad axis: $rc $(cat err.txt)"
[ -e bad ] && fail "a rejected sweep created its folder"
"$bagnold" sweep sweep.prm --output bad --set "Sweep/Axes=Shear cell/Solid fraction" > out.txt 2> err.txt
[ $? = 2 ] && grep -q "Section/Key = value" err.txt || fail "malformed axis: $(cat err.txt)"

[ $fails = 0 ] && echo "all sweep checks passed" || exit 1
