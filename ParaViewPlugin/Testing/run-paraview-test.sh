#!/usr/bin/env bash
# Driver of the ParaView plugin's ctest tests (ParaViewPlugin/Testing/CMakeLists.txt).
# Every step has a timeout, so a hung pvserver or MPI job fails the test instead
# of blocking ctest.
#
# Usage: run-paraview-test.sh MODE PLUGIN DATA OUTDIR [BASELINE]
#   DATA: a path, or a file name in the data folder (scripts/common.sh's dovr_data_dir)
#   MODE convert      write DATA (the CT head .mhd) as OUTDIR/cranium_ct.vti
#   MODE pvpython     render in pvpython (built-in server), compare with BASELINE
#   MODE blend        every DOBlendMode against the Volume representation's
#                     (TestDirectionalOcclusionBlendModes.py)
#   MODE lights       the Light Kit and a Light Inspector light reach the shading
#   MODE mpi          render DATA in pvbatch on 1 rank and under mpirun on 2 ranks
#                     (the image must be split over both), compare 2 ranks with 1
#   MODE cs           start a pvserver on a free loopback port, render from a
#                     pvpython client connected to it, compare with BASELINE
#   MODE cs-mpi       the same with the pvserver on 2 MPI ranks and DATA split
#                     over both (the .vti), compared with BASELINE
#   MODE distributed  TestDistributedScenes.py: 2, 3, 4 ranks each drawing its
#                     own piece against 1 rank and the gather, memory per rank
#   MODE limit        TestDistributedScenes.py --mode limit: TextureMemoryLimit
#                     refuses the volume on 1 rank, 4 ranks draw it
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
  # shellcheck source-path=SCRIPTDIR source=../../scripts/common.sh
  source "${here}/../../scripts/common.sh"
  data="$(dovr_data_dir)/${data}"
fi

run() { timeout -k 10 "${limit}" "$@"; }

# Open MPI refuses to run as root without --allow-run-as-root, and with more
# ranks than cores without --oversubscribe. Shared-memory transport without
# the CMA single-copy mechanism (often denied in containers).
mpi_args=(--oversubscribe)
if [[ "$(id -u)" -eq 0 ]]; then
  mpi_args+=(--allow-run-as-root)
fi
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=1

# Starts a pvserver (on `ranks` MPI ranks when > 1) on a free loopback port;
# sets `port`, and stops it when the script exits.
start_server() {
  local ranks="$1" log="${outdir}/pvserver-${1}.log"
  port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"
  local server_cmd=("${pvserver}")
  if [[ "${ranks}" -gt 1 ]]; then
    server_cmd=("${mpiexec}" "${mpi_args[@]}" -np "${ranks}" "${pvserver}" --mpi)
  fi
  timeout -k 10 "${limit}" "${server_cmd[@]}" --force-offscreen-rendering \
    --hostname=localhost --server-port="${port}" >"${log}" 2>&1 &
  server=$!
  trap 'kill "${server}" 2>/dev/null || true; wait "${server}" 2>/dev/null || true' EXIT
  for _ in $(seq 1 150); do
    grep -q "Accepting connection" "${log}" && break
    kill -0 "${server}" 2>/dev/null || { cat "${log}"; echo "pvserver exited early"; exit 1; }
    sleep 0.2
  done
  grep -q "Accepting connection" "${log}" || { cat "${log}"; echo "pvserver did not start"; exit 1; }
  echo "pvserver (${ranks} rank(s)) listening on localhost:${port}"
}

case "${mode}" in
  convert)
    run "${pvpython}" "${script}" --convert "${data}" "${outdir}/cranium_ct.vti"
    ;;
  pvpython)
    run "${pvpython}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/pvpython.png" --baseline "${baseline}" --frames 5
    ;;
  blend)
    run "${pvpython}" --force-offscreen-rendering "${here}/TestDirectionalOcclusionBlendModes.py" \
      --plugin "${plugin}" --data "${data}" --output "${outdir}"
    ;;
  lights)
    run "${pvpython}" --force-offscreen-rendering "${here}/TestDirectionalOcclusionLights.py" \
      --plugin "${plugin}" --data "${data}" --output "${outdir}"
    ;;
  mpi)
    run "${pvbatch}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/pvbatch-1rank.png" --frames 5
    run "${mpiexec}" "${mpi_args[@]}" -np 2 "${pvbatch}" --mpi --force-offscreen-rendering \
      "${script}" --plugin "${plugin}" --data "${data}" --output "${outdir}/pvbatch-2ranks.png" \
      --frames 5 --require-split --baseline "${outdir}/pvbatch-1rank.png" \
      --max-rmse 3.0 --max-diff 96
    ;;
  cs)
    start_server 1
    run "${pvpython}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/client-server.png" --baseline "${baseline}" \
      --connect "localhost:${port}" --frames 5
    ;;
  cs-mpi)
    start_server 2
    run "${pvpython}" --force-offscreen-rendering "${script}" --plugin "${plugin}" \
      --data "${data}" --output "${outdir}/client-server-2ranks.png" --baseline "${baseline}" \
      --connect "localhost:${port}" --frames 5 --require-split --max-rmse 3.0 --max-diff 96
    ;;
  distributed)
    # Some 36 program runs, each under its own DOVR_TEST_TIMEOUT.
    timeout -k 10 1100 python3 "${here}/TestDistributedScenes.py" --plugin "${plugin}" --data "${data}" \
      --outdir "${outdir}/distributed"
    ;;
  limit)
    timeout -k 10 1100 python3 "${here}/TestDistributedScenes.py" --mode limit --plugin "${plugin}" \
      --data "${data}" --outdir "${outdir}/distributed"
    ;;
  *)
    echo "unknown mode '${mode}'" >&2
    exit 2
    ;;
esac
