#!/usr/bin/env bash
# Set everything up and run the regression tests: installs the dependencies and
# builds (scripts/build.sh), fetches all test volumes (scripts/fetch-data.sh --all),
# then runs ctest under Xvfb. Exits with ctest's exit code.
#
# Usage: scripts/run-tests.sh [extra ctest arguments, e.g. -R Name]
#   DOVR_BUILD_DIR, DOVR_DATA_DIR, DOVR_SKIP_DEPS: as for build.sh / fetch-data.sh.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

bash "${DOVR_SCRIPTS_DIR}/build.sh"
# The tests find the volumes through DOVR_DATA_DIR.
DOVR_DATA_DIR="$(bash "${DOVR_SCRIPTS_DIR}/fetch-data.sh" --all)"
export DOVR_DATA_DIR

need_cmd xvfb-run ctest
build="$(dovr_build_dir)"
cd "${build}"

# install-deps.sh installs what the ParaView plugin needs, so a tree without
# its tests means find_package(ParaView) failed: say so instead of passing.
if ! ctest -N -L paraview | grep -q "Total Tests: [1-9]"; then
  die "the ParaView plugin's tests are missing: find_package(ParaView) failed (see the CMake output; DOVR_PARAVIEW_DIR)"
fi

log "running ctest in ${build} (DOVR_DATA_DIR=${DOVR_DATA_DIR})"
rc=0
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" \
  ctest --output-on-failure -j2 --timeout 600 "$@" || rc=$?
if [[ ${rc} -eq 0 ]]; then
  log "all tests passed"
else
  log "ctest failed (exit code ${rc})"
fi
exit "${rc}"
