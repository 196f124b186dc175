#!/usr/bin/env bash
# Screenshot of the paraview GUI with the Directional Occlusion representation
# (docs/paraview-gui.png). Not part of CI: needs imagemagick's `import`.
# Usage: ParaViewPlugin/Tools/gui-screenshot.sh OUTPUT.png [build dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
out="$(realpath -m "$1")" build="$(realpath "${2:-${here}/../../build}")"
export DOVR_PV_PLUGIN="${build}/lib/paraview-5.11/plugins/DirectionalOcclusionPlugin/DirectionalOcclusionPlugin.so"
# shellcheck source-path=SCRIPTDIR source=../../scripts/common.sh
source "${here}/../../scripts/common.sh"
DOVR_PV_DATA="$(dovr_data_dir)/cranium_ct.mhd"
export DOVR_PV_DATA
home="$(mktemp -d)"
mkdir -p "${home}/.config/ParaView"
printf '[General]\nOutputMessages.AlwaysOpenForNewMessages=false\nGeneralSettings.ShowWelcomeDialog=false\n' \
  >"${home}/.config/ParaView/ParaView5.11.0.ini"
xvfb-run -a -s "-screen 0 1400x1000x24 -noreset" bash -c '
  HOME="$1" paraview -qwindowgeometry 1400x1000+0+0 --script="$2" &
  pid=$!
  sleep 45
  import -window root "$3"
  kill "${pid}"; wait "${pid}" 2>/dev/null || true' _ "${home}" "${here}/gui-scene.py" "${out}"
rm -rf "${home}"
echo "wrote ${out}"
