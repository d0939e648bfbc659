# Sourced by the command-line tests: $bagnold from the first argument, a scratch folder that is
# removed on exit as the working directory, a failure counter, the helpers of cli_test_helpers.sh
# (fail, write_prm, ...), and `expect`, which runs bagnold and checks its exit code and the phrases
# its output must contain:
#   expect NAME CODE PATTERN... -- ARGS...
set -u
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_helpers.sh"  # before the cd: the path may be relative
bagnold=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fails=0

expect() {
  local name=$1 code=$2; shift 2
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  "$bagnold" "$@" > out.txt 2> err.txt
  local rc=$?
  if [ $rc != "$code" ]; then echo "FAIL $name: exit $rc, expected $code"; cat err.txt; fails=$((fails+1)); return; fi
  for p in "${patterns[@]}"; do
    grep -qF -- "$p" err.txt out.txt || { echo "FAIL $name: output lacks \"$p\""; cat err.txt; fails=$((fails+1)); return; }
  done
  echo "ok   $name"
}
