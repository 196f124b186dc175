#!/usr/bin/env bash
# Install the built tree into a fresh temporary prefix and use it from there
# only: checks the installed files and their relative RPATHs, runs the
# installed dovr-render without LD_LIBRARY_PATH, builds Examples/Downstream (a
# project of its own: find_package(DOVR CONFIG REQUIRED)) against the prefix
# with the build tree out of reach and checks that its binary links the
# prefix's library, runs it under Xvfb, runs the Python example with
# PYTHONPATH=<prefix>/lib/python3/dist-packages in /usr/bin/python3, and loads
# the installed ParaView plugin in pvpython (import dovr from the prefix, the
# ParaView example). Exits 1 on the first failure; the prefix is removed
# unless DOVR_KEEP_INSTALL=1.
#
# Usage: scripts/test-install.sh
#   DOVR_BUILD_DIR  the built tree to install (default: <repo>/build; built first)
#   DOVR_DATA_DIR   as for fetch-data.sh (the ParaView example renders the CT head)
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

need_cmd cmake ninja readelf ldd xvfb-run
build="$(dovr_build_dir)"
[[ -f "${build}/CMakeCache.txt" ]] || die "no configured build in ${build}; run scripts/build.sh first"
log "building ${build}"
cmake --build "${build}" >/dev/null || die "building ${build} failed"

work="$(mktemp -d "${TMPDIR:-/tmp}/dovr-install.XXXXXX")"
if [[ "${DOVR_KEEP_INSTALL:-}" != 1 ]]; then
  trap 'rm -rf "${work}"' EXIT
fi
prefix="${work}/prefix"
log "installing into ${prefix}"
cmake --install "${build}" --prefix "${prefix}" >"${work}/install.log" || die "cmake --install failed"

xvfb() { xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "$@"; }
check() { # message command...
  local message="$1"
  shift
  "$@" || die "${message}"
}

# 1. What is installed.
plugin="${prefix}/lib/paraview-5.11/plugins/DirectionalOcclusionPlugin/DirectionalOcclusionPlugin.so"
python_dir="${prefix}/lib/python3/dist-packages"
for f in lib/cmake/dovr/dovr-config.cmake lib/cmake/dovr/dovr-config-version.cmake \
  lib/cmake/dovr/DirectionalOcclusion-targets.cmake include/dovr/vtkDirectionalOcclusionVolumeMapper.h \
  include/dovr/vtkDORenderStatistics.h lib/libdovrDirectionalOcclusion.so bin/dovr-render \
  lib/python3/dist-packages/dovr/__init__.py lib/python3/dist-packages/dovr/dovrDirectionalOcclusion.so \
  "${plugin#"${prefix}"/}"; do
  [[ -e "${prefix}/${f}" ]] || die "not installed: ${f}"
done
stray="$(find "${prefix}/include" -maxdepth 1 -type f)"
[[ -z "${stray}" ]] || die "headers outside include/dovr: ${stray}"

# 2. RPATHs: relative ($ORIGIN), never the build tree.
while IFS= read -r elf; do
  runpath="$(readelf -d "${elf}" | sed -n 's/.*R\(UN\)\{0,1\}PATH.*\[\(.*\)\]/\2/p')"
  if [[ "${runpath}" == *"${build}"* || "${runpath}" == *"${DOVR_ROOT}"* ]]; then
    die "${elf#"${prefix}"/} has an RPATH into the build tree: ${runpath}"
  fi
  if [[ "${elf}" == "${prefix}/bin/"* && "${runpath}" != *'$ORIGIN/../lib'* ]]; then
    die "${elf#"${prefix}"/} has no \$ORIGIN/../lib RPATH: '${runpath}'"
  fi
done < <(find "${prefix}" -type f \( -name '*.so' -o -path '*/bin/*' \))
log "RPATHs are relative: bin/dovr-render has $(readelf -d "${prefix}/bin/dovr-render" | grep -o 'path: \[.*\]')"

# 3. The installed programs find their libraries in the prefix.
unset LD_LIBRARY_PATH
lib="$(ldd "${prefix}/bin/dovr-render" | sed -n 's/.*libdovrDirectionalOcclusion.so => \([^ ]*\).*/\1/p')"
[[ "$(realpath "${lib}")" == "${prefix}/lib/"* ]] || die "bin/dovr-render links '${lib}', not the prefix's library"
check "the installed dovr-render --help failed" "${prefix}/bin/dovr-render" --help >/dev/null
log "installed dovr-render runs (libdovrDirectionalOcclusion.so from ${lib})"

# 4. A downstream project against the prefix only: DOVR_DIR names the prefix's
# package, no package registry, and the build tree has no dovr-config.cmake.
[[ ! -e "${build}/lib/cmake/dovr/dovr-config.cmake" ]] || die "the build tree is a findable package"
downstream="${work}/downstream"
cmake -S "${DOVR_ROOT}/Examples/Downstream" -B "${downstream}" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DDOVR_DIR="${prefix}/lib/cmake/dovr" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >"${work}/downstream-configure.log" 2>&1 ||
  die "configuring Examples/Downstream failed: $(tail -n 20 "${work}/downstream-configure.log")"
found="$(sed -n 's/^DOVR_DIR:[A-Z]*=//p' "${downstream}/CMakeCache.txt")"
[[ "${found}" == "${prefix}/lib/cmake/dovr" ]] || die "Examples/Downstream found DOVR in '${found}'"
cmake --build "${downstream}" >"${work}/downstream-build.log" 2>&1 ||
  die "building Examples/Downstream failed: $(tail -n 20 "${work}/downstream-build.log")"
lib="$(ldd "${downstream}/dovr-downstream" | sed -n 's/.*libdovrDirectionalOcclusion.so => \([^ ]*\).*/\1/p')"
[[ "$(realpath "${lib}")" == "${prefix}/lib/libdovrDirectionalOcclusion.so" ]] ||
  die "dovr-downstream links '${lib}', not ${prefix}/lib/libdovrDirectionalOcclusion.so"
check "dovr-downstream failed" xvfb "${downstream}/dovr-downstream" "${work}/downstream.png"
[[ -s "${work}/downstream.png" ]] || die "dovr-downstream wrote no PNG"
log "Examples/Downstream built against ${prefix} (links ${lib}) and rendered"

# The package found through CMAKE_PREFIX_PATH as well, and DOVR_VTK_DIR obeyed.
cmake -S "${DOVR_ROOT}/Examples/Downstream" -B "${work}/downstream-prefix-path" \
  -DCMAKE_PREFIX_PATH="${prefix}" >"${work}/prefix-path.log" 2>&1 ||
  die "find_package(DOVR) through CMAKE_PREFIX_PATH failed: $(tail -n 20 "${work}/prefix-path.log")"
if cmake -S "${DOVR_ROOT}/Examples/Downstream" -B "${work}/downstream-no-vtk" \
  -DDOVR_DIR="${prefix}/lib/cmake/dovr" -DDOVR_VTK_DIR="${work}/no-vtk-here" >"${work}/no-vtk.log" 2>&1; then
  die "find_package(DOVR) succeeded with DOVR_VTK_DIR pointing nowhere"
fi
grep -q 'configuration file provided by "VTK"' "${work}/no-vtk.log" ||
  die "DOVR_VTK_DIR pointing nowhere failed for another reason: $(tail -n 20 "${work}/no-vtk.log")"
log "found through CMAKE_PREFIX_PATH; DOVR_VTK_DIR is the VTK it looks for"

# 5. Python from the prefix.
tests="${DOVR_ROOT}/Testing/Python"
check "the Python example failed from the prefix" xvfb env PYTHONPATH="${python_dir}" \
  /usr/bin/python3 "${tests}/TestDovrPythonRender.py" \
  --example "${DOVR_ROOT}/Examples/Python/dovr_render_ct.py" --out "${work}/python" --synthetic \
  --label installed-python3 | tee "${work}/python.log"
grep -q "dovr from ${python_dir}/dovr, the mapper's library ${prefix}/lib/libdovrDirectionalOcclusion.so\$" \
  "${work}/python.log" || die "python3 did not take dovr and the mapper's library from the prefix"

# 6. The installed plugin in pvpython, no PYTHONPATH: dovr from the prefix.
if command -v pvpython >/dev/null 2>&1; then
  check "the installed plugin's import test failed" xvfb env -u PYTHONPATH pvpython \
    --force-offscreen-rendering "${tests}/TestDovrParaView.py" import "${plugin}" --prefix "${prefix}"
  check "the ParaView example failed with the installed plugin" xvfb pvpython \
    --force-offscreen-rendering "${tests}/TestDovrParaView.py" example "${plugin}" \
    "${DOVR_ROOT}/Examples/ParaView/dovr_paraview.py" cranium_ct.mhd "${work}/paraview.png"
else
  warn "no pvpython: the installed plugin was not tried"
fi
log "the install in ${prefix} works on its own"
