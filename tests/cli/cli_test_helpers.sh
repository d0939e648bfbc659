# Sourced by command_test_setup.sh: what the command-line tests share beyond `expect`.
#   fail MESSAGE                      counts a failure and prints it
#   write_prm FILE "Section/Key=value"...
#                                     a parameter file setting these entries (one subsection block
#                                     each; nested sections as "A/B/Key=value")
#   write_cell_prm FILE PARTICLES MAX_STRAIN MIN_STEADY_STRAIN ["Section/Key=value"]...
#                                     a short shear-cell run
#   write_sweep_prm FILE BASE WORKERS two points over Shear cell/Solid fraction = 0.2, 0.3 of BASE
#   kill_when_exists FILE COMMAND...  runs COMMAND in the background and kills it with SIGKILL as
#                                     soon as FILE exists (at most 30 s)

fail() { echo "FAIL $*"; fails=$((fails+1)); }

write_prm() {
  local file=$1 entry path value sections key s
  shift
  : > "$file"
  for entry in "$@"; do
    path=${entry%%=*} value=${entry#*=}
    key=${path##*/} sections=${path%/*}
    [ "$sections" = "$path" ] && sections=""
    local IFS=/
    for s in $sections; do echo "subsection $s" >> "$file"; done
    unset IFS
    echo "  set $key = $value" >> "$file"
    local IFS=/
    for s in $sections; do echo "end" >> "$file"; done
    unset IFS
  done
}

write_cell_prm() {
  local file=$1 number=$2 max=$3 min=$4
  shift 4
  write_prm "$file" "Particles/Number=$number" "Run/Max strain=$max" "Run/Min steady strain=$min" "$@"
}

write_sweep_prm() {
  write_prm "$1" "Sweep/Base=$2" "Sweep/Axes=Shear cell/Solid fraction = 0.2, 0.3" "Sweep/Workers=$3"
}

kill_when_exists() {
  local file=$1
  shift
  "$@" > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 600); do [ -e "$file" ] && break; sleep 0.05; done
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
}
