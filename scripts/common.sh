# shellcheck shell=bash
# Helpers shared by the scripts in this folder. Source it, don't run it:
#   source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# It sets DOVR_ROOT (the repository root, resolved from this file's location, so
# the scripts work from any current directory) and defines small helpers.

DOVR_SCRIPTS_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
DOVR_ROOT="$(cd "${DOVR_SCRIPTS_DIR}/.." && pwd -P)"
export DOVR_ROOT

dovr_prog="$(basename "${BASH_SOURCE[1]:-${0}}")"

# Messages go to stderr so that stdout stays clean for values (e.g. the cache dir).
log() { printf '[%s] %s\n' "${dovr_prog}" "$*" >&2; }
warn() { printf '[%s] warning: %s\n' "${dovr_prog}" "$*" >&2; }
die() {
  printf '[%s] error: %s\n' "${dovr_prog}" "$*" >&2
  exit 1
}

# Run a command as root: directly when we are root, through sudo when it exists,
# else fail with a clear message.
as_root() {
  if [[ "$(id -u)" -eq 0 ]]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    die "this step needs root (running: $*), but you are not root and sudo is not installed; rerun as root or install sudo"
  fi
}

need_cmd() {
  local c
  for c in "$@"; do
    command -v "${c}" >/dev/null 2>&1 || die "required command '${c}' not found (run scripts/install-deps.sh first?)"
  done
}

# Make a path absolute (relative to the current directory) without needing it to exist.
abs_path() {
  case "$1" in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s\n' "${PWD}/$1" ;;
  esac
}

# Where fetched volumes live: $DOVR_DATA_DIR, else $XDG_CACHE_HOME/dovr, else ~/.cache/dovr,
# made absolute. Examples/dovrDataDirectory.h is the C++ copy (dovr-render --print-data-dir);
# Testing/CLI/TestDataDirectory.sh checks that both agree.
dovr_data_dir() {
  if [[ -n "${DOVR_DATA_DIR:-}" ]]; then
    abs_path "${DOVR_DATA_DIR}"
  elif [[ -n "${XDG_CACHE_HOME:-}" ]]; then
    abs_path "${XDG_CACHE_HOME}/dovr"
  else
    [[ -n "${HOME:-}" ]] || die "neither DOVR_DATA_DIR, XDG_CACHE_HOME nor HOME is set; set DOVR_DATA_DIR"
    abs_path "${HOME}/.cache/dovr"
  fi
}

# Where the CMake build tree lives: $DOVR_BUILD_DIR, else <repo>/build.
dovr_build_dir() {
  abs_path "${DOVR_BUILD_DIR:-${DOVR_ROOT}/build}"
}

# Xvfb screen used for every off-screen run. -noreset: by default Xvfb resets
# when its last client disconnects and refuses connections while it does, so
# with parallel tests one test's exit made another's XOpenDisplay fail.
# shellcheck disable=SC2034 # used by the scripts that source this file
DOVR_XVFB_SERVER_ARGS="-screen 0 1280x1024x24 -noreset"

# The median of the whitespace-separated numbers in $1.
median_of() { tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# The frame benchmarks' dovr-render: DOVR_RENDERER (checked to be built) and
# the data folder exported.
dovr_bench_setup() {
  DOVR_RENDERER="$(dovr_build_dir)/bin/dovr-render"
  [[ -x "${DOVR_RENDERER}" ]] || die "no ${DOVR_RENDERER}; run scripts/build.sh first"
  DOVR_DATA_DIR="$(dovr_data_dir)"
  export DOVR_DATA_DIR
}

# Runs DOVR_RENDERER with "$@" (a --frames run) under Xvfb; sets BENCH_LINE to
# its last line and BENCH_MEDIAN to the median ms/frame it reports.
dovr_bench_run() {
  BENCH_LINE="$(xvfb-run -a -s "${DOVR_XVFB_SERVER_ARGS}" "${DOVR_RENDERER}" "$@" | tail -n 1)"
  BENCH_MEDIAN="$(sed -n 's/^ms\/frame median=\([0-9.]*\) .*/\1/p' <<<"${BENCH_LINE}")"
  [[ -n "${BENCH_MEDIAN}" ]] || die "unexpected output from dovr-render: ${BENCH_LINE}"
}
