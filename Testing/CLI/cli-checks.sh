# shellcheck shell=bash disable=SC2154 # bin, work, out: set by the sourcing test
# Checks shared by the dovr-render CLI tests. Source it after setting:
#   bin     the dovr-render binary
#   work    a scratch folder (stdout and stderr of each run land there)
#   out     the folder a run may write into (emptied before each bad run)
#   limit   seconds a run may take before it counts as a hang (default 60)
# and passed=0 failed=0; report and bad count into them.

report() { # ok|fail description detail
  if [[ "$1" == ok ]]; then
    passed=$((passed + 1))
    printf 'ok   %s\n' "$2"
  else
    failed=$((failed + 1))
    printf 'FAIL %s: %s\n' "$2" "$3"
  fi
}

# A run that must fail cleanly: exit code `expected`, exactly one
# "dovr-render: error: ..." line on stderr, nothing written, no hang.
bad() { # expected-exit description args...
  local want="$1" what="$2"
  shift 2
  rm -rf "${out:?}"/* "${out}"/.[!.]*
  timeout -k 5 "${limit:-60}" "${bin}" "$@" >"${work}/stdout" 2>"${work}/stderr"
  local rc=$? lines files
  lines="$(wc -l <"${work}/stderr")"
  files="$(find "${out}" -mindepth 1 | wc -l)"
  if [[ "${rc}" == "${want}" && "${lines}" == 1 && "${files}" == 0 ]] &&
    grep -q '^dovr-render: error: ' "${work}/stderr"; then
    report ok "${what} ($(head -c 200 "${work}/stderr"))"
  else
    report fail "${what}" "exit ${rc} (want ${want}; 124 is a hang), ${lines} stderr lines, ${files} files left: $(head -c 300 "${work}/stderr")"
  fi
}
