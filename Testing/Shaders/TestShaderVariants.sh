#!/usr/bin/env bash
# Writes every shader variant (dovr-shader-variants) and validates each with
# glslangValidator. Fails on any error or warning, or when fewer programs
# than expected come out (a broken enumeration would pass vacuously).
#
# Usage: TestShaderVariants.sh DOVR_SHADER_VARIANTS GLSLANG_VALIDATOR OUTPUT_DIR
set -euo pipefail
variants="$1" validator="$2" out="$3"
rm -rf "${out}"
mkdir -p "${out}"
"${variants}" "${out}"

count="$(find "${out}" -name '*.frag' | wc -l)"
if [[ "${count}" -lt 500 ]]; then
  echo "ERROR: only ${count} fragment programs written; expected at least 500" >&2
  exit 1
fi

log="${out}/glslang.log"
# -S picks the stage from the extension; the sources declare #version 150.
find "${out}" \( -name '*.frag' -o -name '*.vert' \) -print0 |
  xargs -0 -n 20 -P 2 "${validator}" >"${log}" 2>&1 || true
if grep -E -q "ERROR|WARNING" "${log}"; then
  grep -E -B1 "ERROR|WARNING" "${log}" | head -40 >&2
  echo "ERROR: glslangValidator reported problems (${log})" >&2
  exit 1
fi
checked="$(grep -c -E '\.(frag|vert)$' "${log}" || true)"
echo "${count} programs (${checked} shaders) validated by $("${validator}" --version | head -1)"
