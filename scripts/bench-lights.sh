#!/usr/bin/env bash
# Frame-time benchmark of occlusion toward a light (docs/lights.md):
# dovr-render --frames N (the camera turns 1 degree a frame) on the CT head,
# same window and sample distance, each round running in turn:
#   head    the mapper's defaults: the headlight, the eye cone only
#   key     a key light 45 degrees right of the view (a camera light, so its
#           visibility volume is filled again every frame as the camera turns)
#   fixed   the same light fixed in the scene (--light-fixed: filled once)
#   vtk     VTK's GPU ray caster with volumetric shadows toward the key light
# The script prints the median over rounds of each one's median frame time,
# and the ratios the issue sets targets for.
#
# Usage: scripts/bench-lights.sh [--rounds R] [--frames N] [--size W H] [--azimuth A] [-- dovr-render args]
# Needs a built tree (scripts/build.sh) and the CT head (scripts/fetch-data.sh).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

rounds=3
frames=10
size=(512 512)
azimuth=45
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --size) size=("$2" "$3"); shift 3 ;;
    --azimuth) azimuth="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h | --help) sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done

dovr_bench_setup

runs=(head key fixed vtk)
declare -A times
for ((r = 0; r < rounds; ++r)); do
  for ((k = 0; k < 4; ++k)); do
    run="${runs[$(((k + r) % 4))]}"
    case "${run}" in
      head) args=(--mapper do) ;;
      key) args=(--mapper do --light-azimuth "${azimuth}") ;;
      fixed) args=(--mapper do --light-azimuth "${azimuth}" --light-fixed) ;;
      vtk) args=(--mapper raycast-shadows --light-azimuth "${azimuth}") ;;
    esac
    dovr_bench_run "${args[@]}" --frames "${frames}" --size "${size[0]}" "${size[1]}" "${extra[@]}"
    times[${run}]+="${BENCH_MEDIAN} "
    echo "round $((r + 1)) ${run}: ${BENCH_LINE}"
  done
done

head_ms="$(median_of "${times[head]}")"
key_ms="$(median_of "${times[key]}")"
fixed_ms="$(median_of "${times[fixed]}")"
vtk_ms="$(median_of "${times[vtk]}")"
echo
echo "size ${size[0]}x${size[1]}, light azimuth ${azimuth}, ${frames} frames x ${rounds} rounds; GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
printf 'head  (headlight)               median %8.2f ms/frame\n' "${head_ms}"
printf 'key   (camera light, refilled)  median %8.2f ms/frame\n' "${key_ms}"
printf 'fixed (scene light, kept)       median %8.2f ms/frame\n' "${fixed_ms}"
printf 'vtk   (ray caster, shadows)     median %8.2f ms/frame\n' "${vtk_ms}"
awk -v h="${head_ms}" -v k="${key_ms}" -v f="${fixed_ms}" -v v="${vtk_ms}" 'BEGIN {
  printf "key / head   = %.2f (target <= 1.60)\n", k / h
  printf "fixed / head = %.2f (target <= 1.60)\n", f / h
  printf "vtk / key    = %.2f (target >= 5.00)\n", v / k
  printf "vtk / fixed  = %.2f (target >= 5.00)\n", v / f }'
