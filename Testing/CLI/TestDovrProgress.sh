#!/usr/bin/env bash
# dovr-render's progress on stderr (dovrProgress.h): with stderr not a
# terminal, plain lines (one per frame of --frames 3, the last "100%  done
# in ...") and never a '\r'; stdout unchanged; a small volume read and
# uploaded in well under a second prints nothing; on a terminal (faked with
# util-linux's script, when it is there) one line rewritten with '\r' and
# ended by a newline.
# Usage: TestDovrProgress.sh path/to/dovr-render   (under an X server, e.g. xvfb-run)
set -u
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
passed=0
failed=0
out="${work}/out"
mkdir -p "${out}"

# shellcheck source-path=SCRIPTDIR source=cli-checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli-checks.sh"

# A 16^3 uchar volume.
head -c 4096 /dev/urandom >"${work}/tiny.raw"
printf 'ObjectType = Image\nNDims = 3\nDimSize = 16 16 16\nElementType = MET_UCHAR\nElementSpacing = 1 1 1\nElementByteOrderMSB = False\nElementDataFile = tiny.raw\n' \
  >"${work}/tiny.mhd"
run=("${bin}" "${work}/tiny.mhd" --size 48 48 -o "${out}/tiny.png")

# Not a terminal: plain lines, one per frame.
"${run[@]}" --frames 3 >"${work}/stdout" 2>"${work}/stderr"
rc=$?
lines="$(grep -c '^dovr-render: frame [1-3] of 3  [0-9]*%' "${work}/stderr")"
if [[ "${rc}" == 0 && "${lines}" == 3 ]] &&
  grep -q '^dovr-render: frame 1 of 3  33%' "${work}/stderr" &&
  grep -q '^dovr-render: frame 3 of 3  100%  done in [0-9.]*s$' "${work}/stderr" &&
  [[ "$(wc -l <"${work}/stderr")" == 3 ]]; then
  report ok "--frames 3, stderr a file: three plain progress lines"
else
  report fail "--frames 3, stderr a file" "exit ${rc}, stderr: $(head -c 400 "${work}/stderr")"
fi
if ! grep -q $'\r' "${work}/stderr"; then
  report ok "plain progress lines have no carriage return"
else
  report fail "plain progress lines" "a carriage return on stderr: $(od -c "${work}/stderr" | head -n 5)"
fi
if [[ "$(tail -n 1 "${work}/stdout")" =~ ^ms/frame\ median= ]] && ! grep -q 'frame 1 of' "${work}/stdout"; then
  report ok "stdout keeps the results only"
else
  report fail "stdout" "$(head -c 300 "${work}/stdout")"
fi

# A pipe is not a terminal either.
piped="$("${run[@]}" --frames 3 2>&1 >/dev/null | cat)"
if [[ "$(grep -c '^dovr-render: frame' <<<"${piped}")" == 3 && "${piped}" != *$'\r'* ]]; then
  report ok "--frames 3, stderr a pipe: plain lines"
else
  report fail "--frames 3, stderr a pipe" "$(head -c 300 <<<"${piped}")"
fi

# Quick work shows no progress: reading and uploading 16^3 take milliseconds.
"${run[@]}" >"${work}/stdout" 2>"${work}/stderr"
rc=$?
if [[ "${rc}" == 0 && ! -s "${work}/stderr" ]]; then
  report ok "a small volume without --frames: nothing on stderr"
else
  report fail "a small volume without --frames" "exit ${rc}, stderr: $(head -c 300 "${work}/stderr")"
fi

# A terminal: script(1) gives the command a pseudo-terminal; stdout goes to
# a file, so the log holds stderr only (its newlines as "\r\n").
if command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1; then
  command="$(printf '%q ' "${run[@]}") --frames 3 >$(printf '%q' "${work}/stdout")"
  script -qec "${command}" "${work}/tty.log" >/dev/null 2>&1
  rc=$?
  # Carriage returns that do not end a line: the line redrawn in place.
  redraws="$(python3 -c 'import re, sys; print(len(re.findall(rb"\r(?!\n)", open(sys.argv[1], "rb").read())))' "${work}/tty.log")"
  if [[ "${rc}" == 0 && "${redraws}" -ge 2 ]] &&
    grep -q $'\rdovr-render: frame 3 of 3  100%  done in [0-9.]*s *\r$' "${work}/tty.log" &&
    [[ "$(tail -n 1 "${work}/stdout")" =~ ^ms/frame\ median= ]]; then
    report ok "--frames 3 on a terminal: one line redrawn with \\r, ended by a newline (${redraws} redraws)"
  else
    report fail "--frames 3 on a terminal" "exit ${rc}, ${redraws} redraws: $(od -c "${work}/tty.log" | head -n 8)"
  fi
else
  report ok "script(1) is not available: the terminal form is not checked"
fi

echo "dovr-render progress: ${passed} passed, ${failed} failed"
[[ "${failed}" == 0 ]]
