#!/usr/bin/env bash
# Command-line tests of dovr-render: good renders write what they say, and each
# kind of bad input exits with the documented code, prints exactly one line
# "dovr-render: error: ..." on stderr and leaves no file behind.
# Usage: TestDovrRender.sh path/to/dovr-render   (under an X server, e.g. xvfb-run)
set -u
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
data="${work}/data"
out="${work}/out"
mkdir -p "${data}" "${out}"
passed=0
failed=0

# A 16^3 uchar volume, its 3-component and single-slice variants, and broken files.
head -c 4096 /dev/urandom >"${data}/tiny.raw"
mhd() { # name dims type components datafile
  printf 'ObjectType = Image\nNDims = 3\nDimSize = %s\nElementType = %s\nElementNumberOfChannels = %s\nElementSpacing = 1 1 1\nElementByteOrderMSB = False\nElementDataFile = %s\n' \
    "$2" "$3" "$4" "$5" >"${data}/$1"
}
mhd tiny.mhd "16 16 16" MET_UCHAR 1 tiny.raw
head -c 12288 /dev/urandom >"${data}/rgb.raw"
mhd rgb.mhd "16 16 16" MET_UCHAR 3 rgb.raw
head -c 256 /dev/urandom >"${data}/slice.raw"
mhd slice.mhd "16 16 1" MET_UCHAR 1 slice.raw
mhd noraw.mhd "16 16 16" MET_UCHAR 1 missing.raw
printf 'this is not a header\n' >"${data}/garbage.mhd"
printf '<?xml version="1.0"?><VTKFile type="ImageData">' >"${data}/garbage.vti"
head -c 400 /dev/urandom >"${data}/garbage.nii"
printf 'opacity 0 0\ncolor 0 1 1\n' >"${data}/short.tf"
printf 'opacity 0 0.5\nopacity 10 abc\n' >"${data}/nan.tf"

# shellcheck source-path=SCRIPTDIR source=cli-checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli-checks.sh"

# Good runs.
rm -rf "${out:?}"/*
if "${bin}" "${data}/tiny.mhd" -o "${out}/tiny.png" --exr "${out}/tiny.exr" --size 64 48 \
  >"${work}/stdout" 2>"${work}/stderr" && [[ -s "${out}/tiny.png" && -s "${out}/tiny.exr" ]] &&
  grep -q '^wrote .*tiny.png.*(64x48, mapper=do' "${work}/stdout"; then
  report ok "renders a small volume to PNG and EXR"
else
  report fail "renders a small volume to PNG and EXR" "$(cat "${work}/stdout" "${work}/stderr" | head -c 300)"
fi
for m in 'do' raycast; do
  last="$("${bin}" "${data}/tiny.mhd" --mapper "${m}" --frames 2 --size 48 48 2>/dev/null | tail -n 1)"
  if [[ "${last}" =~ ^ms/frame\ median=[0-9]+\.[0-9]+\ min=[0-9]+\.[0-9]+\ frames=2$ ]]; then
    report ok "--frames 2 --mapper ${m} ends with the timing line"
  else
    report fail "--frames 2 --mapper ${m}" "last line '${last}'"
  fi
done
# Every blend mode, on both mappers: a picture, and --print-settings says the mode.
for blend in composite mip minip average additive iso slice; do
  for m in 'do' raycast; do
    rm -f "${out}/blend.png"
    if "${bin}" "${data}/tiny.mhd" --mapper "${m}" --blend "${blend}" --size 48 48 \
      -o "${out}/blend.png" --print-settings >"${work}/stdout" 2>"${work}/stderr" &&
      [[ -s "${out}/blend.png" ]] && grep -q "^settings: mapper=${m}.* blend=${blend} " "${work}/stdout" &&
      ! grep -q "rror" "${work}/stderr"; then
      report ok "--blend ${blend} --mapper ${m}"
    else
      report fail "--blend ${blend} --mapper ${m}" "$(cat "${work}/stdout" "${work}/stderr" | head -c 300)"
    fi
  done
done

# Lights: --light-azimuth adds camera lights in place of the headlight;
# lights from the right and from the left shade the noise differently, and
# --print-settings names them.
for az in 90 -90; do
  "${bin}" "${data}/tiny.mhd" --shade --light-azimuth "${az}" --light-elevation 10 \
    --light-color 1,0.5,0.25 --size 48 48 -o "${out}/light${az}.png" --print-settings \
    >"${work}/light${az}.txt" 2>&1
done
if [[ -s "${out}/light90.png" && -s "${out}/light-90.png" ]] &&
  ! cmp -s "${out}/light90.png" "${out}/light-90.png" &&
  grep -q '^lights: azimuth=90,elevation=10,color=1,0.5,0.25$' "${work}/light90.txt" &&
  "${bin}" "${data}/tiny.mhd" --shade --size 48 48 -o "${out}/head.png" --print-settings 2>&1 |
  grep -q '^lights: headlight$'; then
  report ok "--light-azimuth/-elevation/-color light the shading from where they say"
else
  report fail "--light-azimuth" "$(cat "${work}/light90.txt" | head -c 300)"
fi

# Shadows toward the lights: the --light-azimuth lights cast by default
# (--print-settings says shadowing-lights=1 and the cone), --shadowing-lights 0
# keeps only the eye cone's occlusion, and the picture changes between the two.
"${bin}" "${data}/tiny.mhd" --light-azimuth 90 --light-cone 10 --size 48 48 \
  -o "${out}/cast.png" --print-settings >"${work}/cast.txt" 2>&1
"${bin}" "${data}/tiny.mhd" --light-azimuth 90 --shadowing-lights 0 --size 48 48 \
  -o "${out}/nocast.png" --print-settings >"${work}/nocast.txt" 2>&1
if grep -q ' shadowing-lights=1 light-cone=10 light-volume=0.75 ' "${work}/cast.txt" &&
  grep -q ' light-volumes=1 light-layers=[1-9]' "${work}/cast.txt" &&
  grep -q ' light-volumes=0 light-layers=0' "${work}/nocast.txt" &&
  grep -q ' shadowing-lights=0 ' "${work}/nocast.txt" &&
  [[ -s "${out}/cast.png" && -s "${out}/nocast.png" ]] &&
  ! cmp -s "${out}/cast.png" "${out}/nocast.png" &&
  "${bin}" "${data}/tiny.mhd" --size 48 48 -o "${out}/x.png" --print-settings 2>&1 |
  grep -q ' shadowing-lights=0 '; then
  report ok "--light-azimuth lights cast by default; --shadowing-lights 0 and --light-cone"
else
  report fail "--shadowing-lights/--light-cone" "$(head -c 400 "${work}/cast.txt")"
fi

# Bad input: exit 1.
bad 1 "missing file" "${data}/nope.mhd" -o "${out}/x.png"
bad 1 "a folder as input" "${data}" -o "${out}/x.png"
bad 1 "unknown extension" "${data}/tiny.raw" -o "${out}/x.png"
bad 1 "not a MetaImage header" "${data}/garbage.mhd" -o "${out}/x.png"
bad 1 "MetaImage without its data file" "${data}/noraw.mhd" -o "${out}/x.png"
bad 1 "three components" "${data}/rgb.mhd" -o "${out}/x.png"
bad 1 "a single slice" "${data}/slice.mhd" -o "${out}/x.png"
bad 1 "broken VTK XML" "${data}/garbage.vti" -o "${out}/x.png"
bad 1 "broken NIfTI" "${data}/garbage.nii" -o "${out}/x.png"
bad 1 "TF line with too few values" "${data}/tiny.mhd" --tf "${data}/short.tf" -o "${out}/x.png"
bad 1 "TF value not a number" "${data}/tiny.mhd" --tf "${data}/nan.tf" -o "${out}/x.png"
bad 1 "missing TF file" "${data}/tiny.mhd" --tf "${data}/none.tf" -o "${out}/x.png"
bad 1 "output folder missing" "${data}/tiny.mhd" -o "${out}/no/such/x.png"
# Command-line errors: exit 2.
bad 2 "unknown option" "${data}/tiny.mhd" --bogus -o "${out}/x.png"
bad 2 "value not a number" "${data}/tiny.mhd" --cone-angle wide -o "${out}/x.png"
bad 2 "value out of range" "${data}/tiny.mhd" --cone-angle 120 -o "${out}/x.png"
bad 2 "missing value" "${data}/tiny.mhd" -o "${out}/x.png" --size 64
bad 2 "unknown mapper" "${data}/tiny.mhd" --mapper magic -o "${out}/x.png"
bad 2 "unknown blend mode" "${data}/tiny.mhd" --blend brightest -o "${out}/x.png"
bad 2 "--iso without --blend iso" "${data}/tiny.mhd" --iso 100 -o "${out}/x.png"
bad 2 "--iso value not a number" "${data}/tiny.mhd" --blend iso --iso 10,x -o "${out}/x.png"
bad 2 "--slice with a zero normal" "${data}/tiny.mhd" --blend slice --slice 1,2,3,0,0,0 -o "${out}/x.png"
bad 2 "--average-range reversed" "${data}/tiny.mhd" --blend average --average-range 5,1 -o "${out}/x.png"
bad 2 "--light-elevation before any --light-azimuth" "${data}/tiny.mhd" --light-elevation 10 -o "${out}/x.png"
bad 2 "--light-color out of [0, 1]" "${data}/tiny.mhd" --light-azimuth 0 --light-color 2,0,0 -o "${out}/x.png"
bad 2 "--light-cone over 60" "${data}/tiny.mhd" --light-azimuth 0 --light-cone 70 -o "${out}/x.png"
bad 2 "--shadowing-lights 7" "${data}/tiny.mhd" --shadowing-lights 7 -o "${out}/x.png"
bad 2 "--shadowing-lights not a number" "${data}/tiny.mhd" --shadowing-lights two -o "${out}/x.png"
bad 2 "--update-rate 0" "${data}/tiny.mhd" --frames 2 --update-rate 0 -o "${out}/x.png"
bad 2 "--light-volume under 0.5" "${data}/tiny.mhd" --light-volume 0.1 -o "${out}/x.png"
bad 2 "seven lights" "${data}/tiny.mhd" --light-azimuth 1 --light-azimuth 2 --light-azimuth 3 \
  --light-azimuth 4 --light-azimuth 5 --light-azimuth 6 --light-azimuth 7 -o "${out}/x.png"

echo "dovr-render: ${passed} passed, ${failed} failed"
[[ "${failed}" == 0 ]]
