#!/usr/bin/env bash
# Multi-volume and multi-component benchmark: dovr-multi-bench renders the CT
# head from the front as 1 volume (with and without empty-space skipping),
# as 1, 2 and 3 overlapping volumes in one multi-volume, and as 4 independent
# or 4 dependent components, all on the same screen footprint; prints CSV
# rows: median ms/frame, ratio against 1 volume, slices.
#
# Usage: scripts/bench-multi.sh [--size N] [--frames N] [--rounds N]
# Needs a built tree (scripts/build.sh) and the CT head (scripts/fetch-data.sh).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

bench="$(dovr_build_dir)/bin/dovr-multi-bench"
[[ -x "${bench}" ]] || die "no ${bench}; run scripts/build.sh first"
need_cmd xvfb-run
DOVR_DATA_DIR="$(dovr_data_dir)"
export DOVR_DATA_DIR

echo "GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${bench}" "$@"
