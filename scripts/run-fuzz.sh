#!/usr/bin/env bash
# Fuzz dovr-render's own parsers with libFuzzer (Testing/Fuzz): builds the
# three targets with clang-14, ASan and UBSan in their own folder, replays the
# inputs that once crashed them (Testing/Fuzz/regressions), then fuzzes each
# for a bounded time from the seed corpus (Testing/Fuzz/corpus). Fails on any
# crash, sanitizer error, leak, timeout or out-of-memory; the input that did it
# is left in the build folder's artifacts/ and printed.
#
# Usage: scripts/run-fuzz.sh [SECONDS]   (per target; default 60)
# Environment: DOVR_FUZZ_BUILD_DIR (default build-fuzz/ in the repository);
# DOVR_SKIP_DEPS=1 skips installing clang-14 (scripts/install-deps.sh) when it is missing.
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

seconds="${1:-60}"
[[ "${seconds}" =~ ^[1-9][0-9]*$ ]] || die "SECONDS must be a positive integer, got '${seconds}'"
if [[ "${DOVR_SKIP_DEPS:-}" != 1 ]] && ! command -v clang++-14 >/dev/null 2>&1; then
  bash "${DOVR_SCRIPTS_DIR}/install-deps.sh"
fi
need_cmd clang++-14 cmake ninja
build="$(abs_path "${DOVR_FUZZ_BUILD_DIR:-${DOVR_ROOT}/build-fuzz}")"
fuzz="${DOVR_ROOT}/Testing/Fuzz"

log "building the fuzz targets in ${build}"
mkdir -p "${build}"
cmake -S "${fuzz}" -B "${build}" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >"${build}/configure.log" 2>&1 ||
  die "configuring failed: $(tail -n 5 "${build}/configure.log")"
ninja -C "${build}" >&2

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=0
for pair in TransferFunction:tf CommandLine:cli VolumeHeaders:headers; do
  target="dovr-fuzz-${pair%%:*}" dir="${pair##*:}"
  exe="${build}/${target}"
  mkdir -p "${build}/corpus/${dir}" "${build}/artifacts"
  # Regressions: each input once (libFuzzer runs files given as arguments).
  regressions=()
  if [[ -d "${fuzz}/regressions/${dir}" ]]; then
    mapfile -t regressions < <(find "${fuzz}/regressions/${dir}" -type f ! -name '.*' | sort)
  fi
  if [[ ${#regressions[@]} -gt 0 ]] && ! "${exe}" "${regressions[@]}" >"${build}/${dir}-regressions.log" 2>&1; then
    warn "${target}: a regression input crashes again: $(grep -m1 -E 'ERROR|runtime error|deadly' "${build}/${dir}-regressions.log" || true)"
    failed=1
    continue
  fi
  log "${target}: ${#regressions[@]} regression inputs pass; fuzzing for ${seconds} s"
  # New inputs go to the first folder (in the build tree); the seeds stay as they are.
  if "${exe}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="${build}/artifacts/${dir}-" \
    "${build}/corpus/${dir}" "${fuzz}/corpus/${dir}" >"${build}/${dir}.log" 2>&1; then
    log "${target}: $(grep -E '^stat::number_of_executed_units' "${build}/${dir}.log" | awk '{print $2}') runs, no crash ($(grep -E '^Done|^#[0-9]+.*DONE' "${build}/${dir}.log" | tail -n 1))"
  else
    warn "${target} found a crash: $(grep -m1 -E 'ERROR|runtime error|deadly|Test unit written' "${build}/${dir}.log" || true)"
    grep -E 'Test unit written to' "${build}/${dir}.log" >&2 || true
    warn "reproduce with: ${exe} <that file>; fix it and add the file to Testing/Fuzz/regressions/${dir}/"
    failed=1
  fi
done
[[ "${failed}" -eq 0 ]] || die "fuzzing found a problem (logs in ${build})"
log "all fuzz targets ran ${seconds} s each without a crash"
