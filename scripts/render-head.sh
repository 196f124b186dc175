#!/usr/bin/env bash
# Set everything up and render the CT head: installs the dependencies, builds the
# project (scripts/build.sh), fetches the CT head (scripts/fetch-data.sh), then
# runs dovr-render off-screen under Xvfb.
#
# Usage: scripts/render-head.sh [dovr-render arguments...]
#   With no arguments it runs `dovr-render -o ${DOVR_OUTPUT:-<repo>/head.png}`,
#   which renders the cached CT head. Any arguments are passed to dovr-render
#   unchanged (relative paths are relative to the current directory).
#   DOVR_BUILD_DIR, DOVR_DATA_DIR, DOVR_SKIP_DEPS: as for build.sh / fetch-data.sh.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

bash "${DOVR_SCRIPTS_DIR}/build.sh"
DOVR_DATA_DIR="$(bash "${DOVR_SCRIPTS_DIR}/fetch-data.sh")"
export DOVR_DATA_DIR

build="$(dovr_build_dir)"
renderer="${build}/bin/dovr-render"
[[ -x "${renderer}" ]] || die "the build did not produce ${renderer}"
need_cmd xvfb-run

args=("$@")
output=""
if [[ ${#args[@]} -eq 0 ]]; then
  output="$(abs_path "${DOVR_OUTPUT:-${DOVR_ROOT}/head.png}")"
  args=(-o "${output}")
else
  # Find the output file among the user's arguments, to report it afterwards.
  for ((i = 0; i < ${#args[@]}; i++)); do
    case "${args[i]}" in
      -o | --output)
        if [[ $((i + 1)) -lt ${#args[@]} ]]; then
          output="${args[i + 1]}"
        fi
        ;;
      --output=*) output="${args[i]#--output=}" ;;
    esac
  done
fi

log "running: dovr-render ${args[*]}"
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${renderer}" "${args[@]}"

if [[ -n "${output}" ]]; then
  [[ -s "${output}" ]] || die "dovr-render exited successfully but wrote no ${output}"
  log "image written to $(abs_path "${output}")"
else
  log "dovr-render finished"
fi
