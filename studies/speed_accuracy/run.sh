#!/usr/bin/env bash
# Driver of `bagnold study speed-accuracy`: one sweep per numerical knob, then the error-cost charts.
source "$(dirname "$0")/../study_driver.sh"
if [ "$mode" = quick ]; then
  # Seconds: two time steps, two skins and the two contact laws, 200 spheres, 3 strain units (skins: 15).
  small="Particles/Number = 200; Run/Max strain = 3; Run/Min steady strain = 1.5"
  "$bagnold" sweep "$here/sweep_time_step.prm" --output "$out/time_step" \
    --set "Sweep/Axes=Run/Time step factor = 0.02, 0.1; $small"
  # The skin check compares two statistically equal runs at 3 standard errors: it needs windows long
  # enough for blocking to see the correlation time (3 strain units gave errors half the run-to-run scatter).
  "$bagnold" sweep "$here/sweep_skin.prm" --output "$out/skin" \
    --set "Sweep/Axes=Run/Neighbor skin = 0.1, 0.4; Particles/Number = 200; Run/Max strain = 15; Run/Min steady strain = 10"
  "$bagnold" sweep "$here/sweep_contact_model.prm" --output "$out/contact_model" \
    --set "Sweep/Axes=Material/Contact model = hertz-mindlin, linear; Run/Time step factor = 0.05; $small"
else
  for knob in time_step number skin stiffness contact_model; do
    echo "==== speed-accuracy: $knob ($(($(date +%s) - study_start)) s) ===="
    # Points too soft for their shear rate fail (overlap above 5% of a diameter): data, not an error.
    sweep_allowing_failures "$here/sweep_$knob.prm" --output "$out/$knob"
  done
fi
"$python" "$here/plot.py" "$out"
finish
