# Sourced by the drivers of the shape studies (fig4, fig5, fig7), after study_driver.sh: spheres
# beside a grid of cylinders. A sweep's grid is one shape (the base file's cylinders over aspect
# ratio, solid fraction and friction); spheres, whose aspect ratio must be 1, join as explicit points,
# one per (solid fraction, friction). A grid's single-valued axes (a smaller N, fewer strain units)
# do not reach explicit points, so the same settings are passed to both.

# sphere_points "NU..." "MU..." ["Section/Key = v; ..."] -> the Sweep/Points text of spheres at every
# pair of the two lists, each with the settings of the third argument.
sphere_points() {
  local nu mu points="" extra=""
  [ -z "${3:-}" ] || extra=" & ${3//; / \& }"
  for nu in $1; do
    for mu in $2; do
      points+="${points:+; }Particles/Shape = sphere & Particles/Aspect ratio = 1 & Shear cell/Solid fraction = $nu"
      points+=" & Material/Friction = $mu$extra"
    done
  done
  echo "$points"
}

# comma_list "A B C" -> "A, B, C" (the Sweep/Axes value syntax).
comma_list() { echo "${1// /, }"; }
