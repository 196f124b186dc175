#!/usr/bin/env bash
# Driver of the ParaView plugin's ctest tests (ParaViewPlugin/Testing/CMakeLists.txt).
# Every step has a timeout, so a hung pvserver or MPI job fails the test instead
# of blocking ctest.
#
# Usage: run-paraview-test.sh MODE PLUGIN DATA OUTDIR [BASELINE]
#   DATA: a path, or a file name in $DOVR_DATA_DIR (default ~/.cache/dovr)
#   MODE convert      write DATA (the CT head .mhd) as OUTDIR/cranium_ct.vti
#   MODE pvpython     render in pvpython (built-in server), compare with BASELINE
#   MODE mpi          render DATA in pvbatch on 1 rank and under mpirun on 2 ranks
#                     (the image must be split over both), compare 2 ranks with 1
#   MODE cs           start a pvserver on a free loopback port, render from a
#                     pvpython client connected to it, compare with BASELINE
# Environment: DOVR_PVPYTHON, DOVR_PVBATCH, DOVR_PVSERVER, DOVR_MPIEXEC override
# the programs; DOVR_TEST_TIMEOUT (default 240) is the limit of one program run.
set -euo pipefail

mode="$1" plugin="$2" data="$3" outdir="$4" baseline="${5:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
script="${here}/TestDirectionalOcclusionRepresentation.py"
pvpython="${DOVR_PVPYTHON:-pvpython}"
pvbatch="${DOVR_PVBATCH:-pvbatch}"
pvserver="${DOVR_PVSERVER:-pvserver}"
mpiexec="${DOVR_MPIEXEC:-mpirun}"
limit="${DOVR_TEST_TIMEOUT:-240}"
mkdir -p "${outdir}"
# A relative DATA is looked up where scripts/fetch-data.sh puts the volumes.
if [[ "${data}" != /* ]]; then
  data="${DOVR_DATA_DIR:-${XDG_CACHE_HOME:-${HOME}/.cache}/dovr}/${data}"
fi

run() { timeout -k 10 "${limit}" "$@"; }

case "${mode}" in
  convert)
    run "${pvpython}" "${script}" --convert "${data}" "${outdir}/cranium_ct.vti"
    ;;
  pvpython)
    run "${pvpython}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/pvpython.png" --baseline "${baseline}" --frames 5
    ;;
  mpi)
    # Open MPI refuses to run as root without --allow-run-as-root, and with
    # more ranks than cores without --oversubscribe. Shared-memory transport
    # without the CMA single-copy mechanism (often denied in containers).
    mpi_args=(--oversubscribe)
    if [[ "$(id -u)" -eq 0 ]]; then
      mpi_args+=(--allow-run-as-root)
    fi
    export OMPI_MCA_btl_vader_single_copy_mechanism=none
    export OMPI_MCA_rmaps_base_oversubscribe=1
    run "${pvbatch}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/pvbatch-1rank.png" --frames 5
    run "${mpiexec}" "${mpi_args[@]}" -np 2 "${pvbatch}" --mpi --force-offscreen-rendering \
      "${script}" --plugin "${plugin}" --data "${data}" --output "${outdir}/pvbatch-2ranks.png" \
      --frames 5 --require-split --baseline "${outdir}/pvbatch-1rank.png" \
      --max-rmse 3.0 --max-diff 96
    ;;
  cs)
    port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"
    log="${outdir}/pvserver.log"
    timeout -k 10 "${limit}" "${pvserver}" --force-offscreen-rendering \
      --hostname=localhost --server-port="${port}" >"${log}" 2>&1 &
    server=$!
    trap 'kill "${server}" 2>/dev/null || true; wait "${server}" 2>/dev/null || true' EXIT
    for _ in $(seq 1 100); do
      grep -q "Accepting connection" "${log}" && break
      kill -0 "${server}" 2>/dev/null || { cat "${log}"; echo "pvserver exited early"; exit 1; }
      sleep 0.2
    done
    grep -q "Accepting connection" "${log}" || { cat "${log}"; echo "pvserver did not start"; exit 1; }
    echo "pvserver listening on localhost:${port}"
    run "${pvpython}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/client-server.png" --baseline "${baseline}" \
      --connect "localhost:${port}" --frames 5
    ;;
  *)
    echo "unknown mode '${mode}'" >&2
    exit 2
    ;;
esac
