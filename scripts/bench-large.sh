#!/usr/bin/env bash
# Large-volume benchmark: dovr-large-bench on a 512^3 and a 1024x1024x512
# unsigned short volume (one process each, so each peak memory is its own):
# first frame (uploads into bricks and derived volumes), median later frame,
# brick grid, peak resident memory.
#
# Usage: scripts/bench-large.sh [--frames N] [--size W H] [--brick-limit MiB]
# Needs a built tree (scripts/build.sh); about 4 GiB of memory for the larger.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --frames | --brick-limit) args+=("$1" "$2"); shift 2 ;;
    --size) args+=("$1" "$2" "$3"); shift 3 ;;
    -h | --help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done

bench="$(dovr_build_dir)/bin/dovr-large-bench"
[[ -x "${bench}" ]] || die "no ${bench}; run scripts/build.sh first"
need_cmd xvfb-run

echo "GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
for dims in "512 512 512" "1024 1024 512"; do
  # shellcheck disable=SC2086 # dims holds three numbers
  xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${bench}" --dims ${dims} "${args[@]}"
done
