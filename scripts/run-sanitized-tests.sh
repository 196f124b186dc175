#!/usr/bin/env bash
# Run the whole ctest suite under AddressSanitizer + UndefinedBehaviorSanitizer:
# builds a second tree with -DDOVR_SANITIZE=address;undefined (RelWithDebInfo),
# fetches all test volumes, runs ctest under Xvfb. Any ASan or UBSan error, or a
# leak not listed in Testing/Sanitizers/lsan.supp, aborts the test and fails it.
#
# Usage: scripts/run-sanitized-tests.sh [extra ctest arguments, e.g. -R Name]
#   DOVR_ASAN_BUILD_DIR  build folder (default: <repo>/build-asan)
#   DOVR_DATA_DIR, DOVR_SKIP_DEPS: as for build.sh / fetch-data.sh.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

case "${1:-}" in
  -h | --help)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac

build="$(abs_path "${DOVR_ASAN_BUILD_DIR:-${DOVR_ROOT}/build-asan}")"
san="${DOVR_ROOT}/Testing/Sanitizers"
[[ -f "${san}/lsan.supp" ]] || die "missing ${san}/lsan.supp"

# build.sh passes its arguments to CMake after its own -DCMAKE_BUILD_TYPE=Release,
# so these win. RelWithDebInfo: -O2 -g, faster to build than -O3, readable stacks.
DOVR_BUILD_DIR="${build}" bash "${DOVR_SCRIPTS_DIR}/build.sh" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DDOVR_SANITIZE=address;undefined"
# The tests find the volumes through DOVR_DATA_DIR.
DOVR_DATA_DIR="$(bash "${DOVR_SCRIPTS_DIR}/fetch-data.sh" --all)"
export DOVR_DATA_DIR

# Keeps every library mapped until exit (see the comment in the source): else
# Mesa's unloaded DRI driver shows up as leaks that no suppression can name.
need_cmd cc
shim="${build}/lib/libdovr-no-dlclose.so"
if [[ ! -f "${shim}" || "${san}/dovr-no-dlclose.c" -nt "${shim}" ]]; then
  log "building ${shim}"
  mkdir -p "${build}/lib"
  cc -shared -fPIC -O2 -Wall -Wextra -o "${shim}" "${san}/dovr-no-dlclose.c"
fi

# The executables are linked with -fsanitize=address,undefined, so ASan needs no
# LD_PRELOAD; the shim's LD_PRELOAD is why verify_asan_link_order=0 (ASan wants
# to be first in the library list). ctest passes the environment on to every
# test, dovr-render-cli on to dovr-render. abort_on_error=1: every ASan error,
# UBSan error and unsuppressed leak ends the process with SIGABRT, which ctest
# counts as a failure and dovr-render-cli cannot mistake for dovr-render's exit
# codes 1 and 2. detect_container_overflow stays on: GCC 12's libstdc++ only
# annotates containers when asked to, so the uninstrumented VTK libraries give
# no false positives. No UBSan suppressions: with -fno-sanitize-recover=undefined
# the runtime ignores them; UB that is not ours would need -fno-sanitize=<check>.
# print_suppressions=0: the summary of suppressed leaks would go to stderr, where
# dovr-render-cli wants exactly one line for bad input.
# intercept_tls_get_addr=0: GCC 12's leak checker misreads the dynamic TLS
# blocks glibc 2.36 allocates (seen under ctest: "__tls_get_addr: glibc >=2.19
# suspected; tls={0x1bf5 0x1800001102}", then "Tracer caught signal 11" in
# ScanRangeForPointers at exit, in TestDOCropping and dovr-render on a .nhdr);
# not tracking dynamic TLS leaves it unscanned, nothing else.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:disable_coredump=1:verify_asan_link_order=0:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=${san}/lsan.supp:print_suppressions=0"

need_cmd xvfb-run ctest
cd "${build}"

log "running ctest under ASan+UBSan in ${build} (DOVR_DATA_DIR=${DOVR_DATA_DIR})"
log "ASAN_OPTIONS=${ASAN_OPTIONS}"
log "UBSAN_OPTIONS=${UBSAN_OPTIONS}"
log "LSAN_OPTIONS=${LSAN_OPTIONS}"
rc=0
# LD_PRELOAD through env, so that it reaches ctest and the tests but not Xvfb.
xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" env LD_PRELOAD="${shim}" \
  ctest --output-on-failure -j2 --timeout 1200 "$@" || rc=$?
if [[ ${rc} -eq 0 ]]; then
  log "all tests passed under ASan+UBSan"
else
  log "ctest under ASan+UBSan failed (exit code ${rc})"
fi
exit "${rc}"
