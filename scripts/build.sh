#!/usr/bin/env bash
# Install the dependencies (scripts/install-deps.sh), then configure and build the
# project with CMake + Ninja in Release mode.
#
# Usage: scripts/build.sh [extra CMake configure arguments...]
#   DOVR_BUILD_DIR   build folder (default: <repo>/build)
#   DOVR_SKIP_DEPS=1 skip install-deps.sh (e.g. when you manage packages yourself)
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

if [[ "${DOVR_SKIP_DEPS:-0}" == 1 ]]; then
  log "DOVR_SKIP_DEPS=1: not checking system packages"
else
  bash "${DOVR_SCRIPTS_DIR}/install-deps.sh"
fi

need_cmd cmake ninja

build="$(dovr_build_dir)"

# A build folder configured with another generator cannot be reused with Ninja.
if [[ -f "${build}/CMakeCache.txt" ]]; then
  gen="$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "${build}/CMakeCache.txt")"
  if [[ -n "${gen}" && "${gen}" != "Ninja" ]]; then
    die "${build} was configured with the '${gen}' generator; remove it or set DOVR_BUILD_DIR to another folder"
  fi
fi

log "configuring ${DOVR_ROOT} in ${build}"
cmake -S "${DOVR_ROOT}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"

jobs="$(nproc 2>/dev/null || echo 2)"
log "building with ${jobs} parallel jobs"
cmake --build "${build}" --parallel "${jobs}"

log "build finished: ${build}"
