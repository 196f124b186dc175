#!/usr/bin/env bash
# Blend-mode benchmark: for each vtkVolumeMapper blend mode, dovr-render
# --frames N with the directional-occlusion mapper and with VTK's GPU ray
# caster (vtkOpenGLGPUVolumeRayCastMapper) on the same volume, window, sample
# distance and camera path. Each round runs the two in turn (alternating the
# order); the script prints per mode the median ms/frame over rounds of each,
# their ratio, and the RMSE (RGB in [0, 1]) between the two mappers' last
# frames. Composite and iso carry directional occlusion in the do mapper, so
# their RMSE measures the model's difference; MODE-plain runs the do mapper
# with --no-occlusion, where the two must agree.
#
# Usage: scripts/bench-blend.sh [--rounds R] [--frames N] [--size W H]
#          [--modes "composite mip ..."] [-- dovr-render args]
# Needs a built tree (scripts/build.sh) and the CT head (scripts/fetch-data.sh).
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

rounds=3
frames=10
size=(512 512)
modes=(composite composite-plain mip minip average additive iso iso-plain slice)
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --size) size=("$2" "$3"); shift 3 ;;
    --modes) read -r -a modes <<<"$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h | --help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done

renderer="$(dovr_build_dir)/bin/dovr-render"
[[ -x "${renderer}" ]] || die "no ${renderer}; run scripts/build.sh first"
need_cmd xvfb-run python3
DOVR_DATA_DIR="$(dovr_data_dir)"
export DOVR_DATA_DIR
out="$(mktemp -d)"
trap 'rm -rf "${out}"' EXIT


# RMSE of two PNGs (RGB in [0, 1]), with the Python that has VTK's modules.
rmse() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import sys
import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return pixels[:, :3].astype("float64") / 255.0


a, b = read(sys.argv[1]), read(sys.argv[2])
print("%.4f" % numpy.sqrt(numpy.mean((a - b) ** 2)))
EOF
}

declare -A times
summary=()
for mode in "${modes[@]}"; do
  for ((r = 0; r < rounds; ++r)); do
    for k in 0 1; do
      m=$([[ $(((k + r) % 2)) -eq 0 ]] && echo do || echo raycast)
      args=(--mapper "${m}" --blend "${mode%-plain}")
      [[ "${mode}" == *-plain && "${m}" == do ]] && args+=(--no-occlusion)
      line="$(xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${renderer}" "${args[@]}" \
        --frames "${frames}" --size "${size[0]}" "${size[1]}" \
        -o "${out}/${mode}-${m}.png" "${extra[@]}" 2>/dev/null | tail -n 1)"
      median="$(sed -n 's/^ms\/frame median=\([0-9.]*\) .*/\1/p' <<<"${line}")"
      [[ -n "${median}" ]] || die "unexpected output from dovr-render (${mode}, ${m}): ${line}"
      times[${mode}-${m}]+="${median} "
      echo "${mode} round $((r + 1)) ${m}: ${line}"
    done
  done
  do_ms="$(median_of "${times[${mode}-do]}")"
  rc_ms="$(median_of "${times[${mode}-raycast]}")"
  difference="$(rmse "${out}/${mode}-do.png" "${out}/${mode}-raycast.png")"
  summary+=("$(awk -v m="${mode}" -v d="${do_ms}" -v r="${rc_ms}" -v e="${difference}" \
    'BEGIN { printf "%-10s %10.2f %12.2f %8.2f %8s", m, d, r, d / r, e }')")
done

echo
echo "size ${size[0]}x${size[1]}, ${frames} frames x ${rounds} rounds; GL renderer: $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
printf '%-10s %10s %12s %8s %8s\n' mode "do ms" "raycast ms" ratio RMSE
printf '%s\n' "${summary[@]}"
