# Sourced by the command-line tests: $bagnold from the first argument, a scratch folder that is
# removed on exit as the working directory, and a failure counter.
set -u
bagnold=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fails=0
