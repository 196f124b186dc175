#!/usr/bin/env bash
# dovr-multivolume: writes its picture (two volumes drawn, exit 0) and refuses
# a bad command line with exit 2 and a message.
# Usage: TestDovrMultivolume.sh /path/to/dovr-multivolume
set -u
exe="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT
fail() { echo "ERROR: $*" >&2; exit 1; }

out="$("${exe}" -o "${tmp}/mv.png" --size 96 96 2>&1)" || fail "render failed: ${out}"
[[ -s "${tmp}/mv.png" ]] || fail "no PNG written"
[[ "${out}" == *"volumes=2"* && "${out}" != *"slices=0"* ]] || fail "unexpected output: ${out}"

"${exe}" --size 5 5 > "${tmp}/err" 2>&1
rc=$?
[[ ${rc} == 2 ]] || fail "--size 5 5 gave exit ${rc}, expected 2"
grep -q "size" "${tmp}/err" || fail "no message for --size 5 5"
"${exe}" --bogus > "${tmp}/err" 2>&1
[[ $? == 2 ]] || fail "--bogus was accepted"
echo "ok"
