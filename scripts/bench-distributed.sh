#!/usr/bin/env bash
# Distributed directional occlusion benchmark (docs/distributed.md): pvbatch
# on 1, 2 and 4 MPI ranks, each rank drawing its own piece with the occlusion
# shared, against the same ranks gathering every piece onto rank 0, for the CT
# head and a synthetic 512^3 volume; CSV rows of ms/frame, largest per-rank
# texture, the exchange's bytes, messages and share of the frame, then a model
# of the exchange at 64 and 256 ranks.
#
# Usage: scripts/bench-distributed.sh [--synthetic N] [--frames N] [--ranks 1 2 4]
# Needs a built tree with the ParaView plugin (scripts/build.sh) and the CT head
# (scripts/fetch-data.sh); writes the head as .vti into the build tree.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

build="$(dovr_build_dir)"
plugin="${build}/lib/paraview-5.11/plugins/DirectionalOcclusionPlugin/DirectionalOcclusionPlugin.so"
[[ -f "${plugin}" ]] || die "no ${plugin}; run scripts/build.sh first"
need_cmd xvfb-run
need_cmd mpirun
out="${build}/Testing/Temporary/paraview"
mkdir -p "${out}"
vti="${out}/cranium_ct.vti"
if [[ ! -f "${vti}" ]]; then
  pvpython "${DOVR_ROOT}/ParaViewPlugin/Testing/TestDirectionalOcclusionRepresentation.py" \
    --convert "$(dovr_data_dir)/cranium_ct.mhd" "${vti}"
fi
echo "GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" python3 "${DOVR_ROOT}/Benchmarks/dovr-distributed-bench.py" \
  --plugin "${plugin}" --data "${vti}" --outdir "${out}" "$@"
