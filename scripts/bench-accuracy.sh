#!/usr/bin/env bash
# Run time against error: builds the project, fetches the CT head and MRI
# head, and runs dovr-accuracy-bench under Xvfb. It writes, in the output
# folder (default benchmark-results/ in the repository): accuracy.csv, one
# plot of error against ms/frame per scene (accuracy-<scene>.png), the
# reference images and error maps of the default settings. References are
# cached in ${DOVR_REFERENCE_CACHE:-~/.cache/dovr/reference}; the first run
# computes them (minutes), later runs reuse them.
#
# Usage: scripts/bench-accuracy.sh [dovr-accuracy-bench options: --out DIR --size N
#        --frames F --scenes ct,mri,ml --quick]
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi

bash "${DOVR_SCRIPTS_DIR}/build.sh"
bash "${DOVR_SCRIPTS_DIR}/fetch-data.sh" --all >/dev/null
DOVR_DATA_DIR="$(dovr_data_dir)"
export DOVR_DATA_DIR
args=("$@")
if [[ " ${args[*]-} " != *" --out "* ]]; then
  args+=(--out "${DOVR_ROOT}/benchmark-results")
fi
exec xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "$(dovr_build_dir)/bin/dovr-accuracy-bench" "${args[@]}"
