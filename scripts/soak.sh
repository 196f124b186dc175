#!/usr/bin/env bash
# Soak run: dovr-soak renders thousands of randomized frames with the
# directional-occlusion mapper under Xvfb (camera, transfer functions, clipping
# planes, window size, Shade, occlusion mode, cone angle, sample distance, new
# inputs, ReleaseGraphicsResources) and checks glGetError after every frame,
# the heap in use, VmRSS and the live OpenGL objects. It exits 1 on an OpenGL
# or VTK error or on growth beyond the limits (docs/soak.md). Builds only the
# dovr-soak target (Testing/Soak/, built with DOVR_BUILD_TESTING).
#
# Usage: scripts/soak.sh [dovr-soak options: --frames N --seed S --size N
#        --warmup N --every N --csv FILE --names N --heap-limit MIB
#        --rss-limit MIB --object-slack N --trace]
# Needs a configured build tree (scripts/build.sh); DOVR_BUILD_DIR as there.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi

need_cmd cmake xvfb-run
build="$(dovr_build_dir)"
[[ -f "${build}/CMakeCache.txt" ]] || die "no configured build in ${build}; run scripts/build.sh first"
log "building dovr-soak in ${build}"
cmake --build "${build}" --target dovr-soak >/dev/null || die "building dovr-soak failed"

log "GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
exec xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${build}/bin/dovr-soak" "$@"
