#!/usr/bin/env bash
# Install the Debian bookworm packages needed to build the mapper, run the
# command-line renderer and run the tests off-screen. Installs only what is
# missing; runs `apt-get update` only when something is missing. Safe to rerun.
#
# Usage: scripts/install-deps.sh
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [[ $# -gt 0 ]]; then
  case "$1" in
    -h | --help)
      sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *) die "unexpected argument '$1' (this script takes none)" ;;
  esac
fi

packages=(
  paraview-dev             # ParaView 5.11 with its own VTK 9.2 (headers, CMake packages)
  # paraview-dev does not depend on everything its own vtk-config.cmake looks for;
  # without these, find_package(VTK) fails on bookworm (each one was seen failing):
  libopenmpi-dev           # find_package(MPI): MPI::MPI_C names openmpi/include
  libglew-dev              # find_package(GLEW), for VTK::glew
  python3-paraview         # VTKPython-targets.cmake checks that vtkmodules/*.so exist
  libutfcpp-dev            # find_package(utf8cpp)
  liblz4-dev               # find_package(LZ4)
  libdouble-conversion-dev # find_package(double-conversion)
  libtiff-dev              # find_package(TIFF)
  # find_package(ParaView), for the ParaView plugin, also wants Qt 5's CMake
  # packages, which paraview-dev does not pull in:
  qtbase5-dev
  qttools5-dev
  libqt5svg5-dev
  libqt5x11extras5-dev
  libqt5opengl5-dev
  libqt5xmlpatterns5-dev
  python3-dev              # VTK::Python links Python3::Module
  # The plugin's tests: pvpython/pvbatch/pvserver come with paraview (a
  # dependency of paraview-dev), mpirun with openmpi-bin (of libopenmpi-dev);
  # the image comparison uses numpy:
  python3-numpy
  # The project's own needs:
  libglm-dev               # GLM maths, find_package(glm)
  glslang-tools            # glslangValidator: every shader variant checked (Testing/Shaders)
  clang-14                 # libFuzzer targets of the parsers (scripts/run-fuzz.sh)
  libclang-rt-14-dev       # their runtimes: libclang_rt.fuzzer, asan, ubsan
  clang-format-14          # the checked-in .clang-format
  libopenexr-dev           # OpenEXR (float image output)
  xvfb                     # virtual X server (xvfb-run): rendering is X11/GLX only
  xauth                    # needed by xvfb-run
  libgl1-mesa-dri          # Mesa llvmpipe: software OpenGL 4.5 core
  libglx-mesa0
  mesa-utils               # glxinfo, for diagnosing the GL context
  cmake
  ninja-build
  g++
  ca-certificates
  xz-utils
)

need_cmd dpkg-query apt-get

is_installed() {
  local status
  status="$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" || return 1
  # "install ok installed" or "hold ok installed"; anything else (config-files,
  # half-installed, not-installed, ...) counts as missing.
  [[ "${status}" == *" ok installed" ]]
}

missing=()
for p in "${packages[@]}"; do
  if ! is_installed "${p}"; then
    missing+=("${p}")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  log "all ${#packages[@]} required packages are already installed"
  exit 0
fi

log "missing packages: ${missing[*]}"
log "running apt-get update"
as_root env DEBIAN_FRONTEND=noninteractive apt-get update
log "installing: ${missing[*]}"
as_root env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"

# Check that everything really is installed now.
still_missing=()
for p in "${missing[@]}"; do
  is_installed "${p}" || still_missing+=("${p}")
done
if [[ ${#still_missing[@]} -gt 0 ]]; then
  die "apt-get finished but these packages are still not installed: ${still_missing[*]}"
fi
log "installed ${#missing[@]} package(s); all required packages are present"
