#!/usr/bin/env bash
# The data folder has one definition in C++ (Examples/dovrDataDirectory.h, shown
# by dovr-render --print-data-dir) and one in shell (scripts/common.sh's
# dovr_data_dir). Under each environment below both must print the expected
# folder, and with none of the variables set both must fail.
# Usage: TestDataDirectory.sh path/to/dovr-render path/to/common.sh
set -u
bin="$(realpath "$1")" common="$(realpath "$2")"
work="$(cd "$(mktemp -d)" && pwd -P)" # physical: both sides see the same $PWD
trap 'rm -rf "${work}"' EXIT
passed=0 failed=0

case_() { # expected description env-assignments...
  local want="$1" what="$2"
  shift 2
  local cpp sh cpp_rc sh_rc
  cpp="$(cd "${work}" && env -i PATH="${PATH}" "$@" "${bin}" --print-data-dir 2>"${work}/err")"
  cpp_rc=$?
  # shellcheck disable=SC2016 # $1 is for the inner shell
  sh="$(cd "${work}" && env -i PATH="${PATH}" "$@" bash -c 'source "$1" && dovr_data_dir' _ "${common}" 2>/dev/null)"
  sh_rc=$?
  if [[ "${want}" == FAIL ]]; then
    if [[ ${cpp_rc} == 1 && ${sh_rc} != 0 && -z "${cpp}" && "$(wc -l <"${work}/err")" == 1 ]] &&
      grep -q '^dovr-render: error: ' "${work}/err"; then
      passed=$((passed + 1)); echo "ok   ${what}: both fail"
    else
      failed=$((failed + 1)); echo "FAIL ${what}: C++ exit ${cpp_rc} '${cpp}', shell exit ${sh_rc} '${sh}'"
    fi
  elif [[ ${cpp_rc} == 0 && ${sh_rc} == 0 && "${cpp}" == "${want}" && "${sh}" == "${want}" ]]; then
    passed=$((passed + 1)); echo "ok   ${what}: ${want}"
  else
    failed=$((failed + 1))
    echo "FAIL ${what}: want '${want}', C++ '${cpp}' (exit ${cpp_rc}), shell '${sh}' (exit ${sh_rc})"
  fi
}

case_ /data/dovr "DOVR_DATA_DIR wins" DOVR_DATA_DIR=/data/dovr XDG_CACHE_HOME=/xdg HOME=/home/u
case_ "${work}/rel/dir" "relative DOVR_DATA_DIR" DOVR_DATA_DIR=rel/dir HOME=/home/u
case_ /xdg/dovr "empty DOVR_DATA_DIR, then XDG_CACHE_HOME" DOVR_DATA_DIR= XDG_CACHE_HOME=/xdg HOME=/home/u
case_ "${work}/cache/dovr" "relative XDG_CACHE_HOME" XDG_CACHE_HOME=cache HOME=/home/u
case_ /home/u/.cache/dovr "HOME last" XDG_CACHE_HOME= HOME=/home/u
case_ "${work}/h/.cache/dovr" "relative HOME" HOME=h
case_ "/with space/dovr" "a space in the path" DOVR_DATA_DIR="/with space/dovr"
case_ FAIL "nothing set"
case_ FAIL "all empty" DOVR_DATA_DIR= XDG_CACHE_HOME= HOME=

echo "data folder: ${passed} passed, ${failed} failed"
[[ "${failed}" == 0 ]]
