#!/usr/bin/env bash
# Frame-time benchmark: dovr-render --frames N with the directional-occlusion
# mapper (its defaults, and its defaults before issue 12 with --old-defaults)
# beside VTK's plain and shadowed GPU ray casters, same volume, window and
# sample distance. Each round runs the four in turn (rotating the order), each
# reporting the median of its N frames; the script prints the median over
# rounds and the ratios.
#
# Usage: scripts/bench-frames.sh [--rounds R] [--frames N] [--size W H] [-- dovr-render args]
# Needs a built tree (scripts/build.sh) and the CT head (scripts/fetch-data.sh).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

rounds=3
frames=20
size=(512 512)
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --size) size=("$2" "$3"); shift 3 ;;
    --) shift; extra=("$@"); break ;;
    -h | --help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done

dovr_bench_setup

mappers=('do' do-old raycast raycast-shadows)
declare -A times
for ((r = 0; r < rounds; ++r)); do
  for ((k = 0; k < 4; ++k)); do
    m="${mappers[$(((k + r) % 4))]}"
    args=(--mapper "${m}")
    [[ "${m}" == do-old ]] && args=(--mapper do --old-defaults)
    dovr_bench_run "${args[@]}" --frames "${frames}" --size "${size[0]}" "${size[1]}" "${extra[@]}"
    times[${m}]+="${BENCH_MEDIAN} "
    echo "round $((r + 1)) ${m}: ${BENCH_LINE}"
  done
done

do_ms="$(median_of "${times[do]}")"
old_ms="$(median_of "${times[do-old]}")"
rc_ms="$(median_of "${times[raycast]}")"
sh_ms="$(median_of "${times[raycast-shadows]}")"
echo
echo "size ${size[0]}x${size[1]}, ${frames} frames x ${rounds} rounds; GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
printf 'do              median %8.2f ms/frame\n' "${do_ms}"
printf 'do --old-defaults median %6.2f ms/frame\n' "${old_ms}"
printf 'raycast         median %8.2f ms/frame\n' "${rc_ms}"
printf 'raycast-shadows median %8.2f ms/frame\n' "${sh_ms}"
awk -v d="${do_ms}" -v o="${old_ms}" -v r="${rc_ms}" -v s="${sh_ms}" 'BEGIN {
  printf "do / do --old-defaults = %.2f (target <= 1.30)\n", d / o
  printf "do / raycast          = %.2f (target <= 1.00)\n", d / r
  printf "raycast-shadows / do  = %.2f (target >= 6.00)\n", s / d }'
