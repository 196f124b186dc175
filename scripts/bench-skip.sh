#!/usr/bin/env bash
# Skipping benchmark: dovr-skip-bench renders the CT head (skin preset; the
# same with a clipping plane removing half; an opaque preset) and dense
# Marschner-Lobb with all skipping on, each switch off in turn, and all off;
# prints CSV rows: ms/frame, speedup against all off, pixel-slices, slices,
# and the error against the all-off picture.
#
# Usage: scripts/bench-skip.sh [--size N] [--frames N]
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

bench="$(dovr_build_dir)/bin/dovr-skip-bench"
[[ -x "${bench}" ]] || die "no ${bench}; run scripts/build.sh first"
need_cmd xvfb-run
DOVR_DATA_DIR="$(dovr_data_dir)"
export DOVR_DATA_DIR

echo "GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${bench}" "$@"
