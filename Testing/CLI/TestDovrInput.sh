#!/usr/bin/env bash
# dovr-render against untrusted volume files and the do mapper's options.
# Each bad file (headers that claim far more voxels than their data holds or
# than memory allows, sizes that overflow, truncated data, header fields that
# crash, hang or exhaust VTK 9.2's readers) must end within the time limit with
# exit code 1, exactly one line "dovr-render: error: ..." and no file left; the
# same formats written correctly must render. Each mapper option must reach the
# mapper (--print-settings reads it back) and change what it does (its counters
# or the picture); out-of-range values are command-line errors (exit 2).
# Usage: TestDovrInput.sh path/to/dovr-render   (under an X server, e.g. xvfb-run)
set -u
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT
d="${work}/data" out="${work}/out"
mkdir -p "${d}" "${out}"
passed=0 failed=0
limit=60 # seconds; a hang fails

python3 - "${d}" <<'PY'
import gzip, os, struct, sys
d = sys.argv[1]
def w(name, data):
    open(os.path.join(d, name), 'wb').write(data if isinstance(data, bytes) else data.encode())
def mhd(dims, etype='MET_UCHAR', data='tiny.raw', extra=''):
    return ('ObjectType = Image\nNDims = 3\nDimSize = %s\nElementType = %s\nElementSpacing = 1 1 1\n'
            'ElementByteOrderMSB = False\n%sElementDataFile = %s\n' % (dims, etype, extra, data))
tiny = bytes((x * 7 + 3) % 256 for x in range(4096))
w('tiny.raw', tiny)
w('ok.mhd', mhd('16 16 16'))
w('huge.mhd', mhd('100000 100000 100000', 'MET_SHORT'))
w('overflow.mhd', mhd('2147483647 2147483647 2147483647', 'MET_DOUBLE', extra='ElementNumberOfChannels = 65536\n'))
w('short.raw', tiny[:4000])
w('truncated.mhd', mhd('16 16 16', data='short.raw'))
w('local.mha', mhd('200 200 200', data='LOCAL') + 'abc')
w('deflated.mha', mhd('3000 3000 3000', extra='CompressedData = True\n', data='LOCAL') + 'x' * 100)
w('pattern.mhd', mhd('16 16 16', data='slice%s%s%n.raw 1 16 1'))
w('pattern-step0.mhd', mhd('16 16 16', data='slice%d.raw 1 16 0'))
w('ndims.mhd', mhd('2 2 2').replace('NDims = 3', 'NDims = -5'))
w('channels.mhd', mhd('2 2 2', extra='ElementNumberOfChannels = 2000000000\n'))
def nrrd(sizes, typ='uchar', enc='raw', datafile='tiny.raw', dim=3):
    head = 'NRRD0004\ntype: %s\ndimension: %d\nsizes: %s\nencoding: %s\nendian: little\n' % (typ, dim, sizes, enc)
    return head + ('data file: %s\n' % datafile if datafile is not None else '') + '\n'
w('ok.nhdr', nrrd('16 16 16'))
w('ok.nrrd', nrrd('16 16 16', datafile=None).encode() + tiny)
w('huge.nhdr', nrrd('2000 2000 2000', 'short'))
w('truncated.nrrd', nrrd('16 16 16', datafile=None).encode() + tiny[:1000])
w('gzip.nrrd', nrrd('4000 4000 4000', enc='gzip', datafile=None).encode() + gzip.compress(b'\0' * 1000))
w('ascii.nhdr', nrrd('1000 1000 1000', enc='ascii', datafile='values.txt'))
w('values.txt', '1 2 3 4 5 6 7 8\n')
w('pattern.nhdr', nrrd('16 16 16', datafile='slice%s.raw 1 16 1'))
w('step0.nhdr', nrrd('16 16 16', datafile='slice%d.raw 1 16 0'))
w('nodatafile.nhdr', nrrd('16 16 16', datafile=''))
w('nosizes.nhdr', 'NRRD0004\ntype: uchar\ndimension: 3\nspace directions: none (0,1,0) (0,0,1)\nencoding: raw\n\n')
w('dimension.nhdr', nrrd('16 16 16', dim=1000000000))
def nifti(dims, data, datatype=2, bitpix=8):
    h = bytearray(348)
    struct.pack_into('<i', h, 0, 348)
    struct.pack_into('<8h', h, 40, 3, *dims, 1, 1, 1, 1)
    struct.pack_into('<hh', h, 70, datatype, bitpix)
    struct.pack_into('<8f', h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into('<f', h, 108, 352.0)
    h[344:348] = b'n+1\0'
    return bytes(h) + bytes(4) + data
w('ok.nii', nifti((16, 16, 16), tiny))
w('huge.nii', nifti((30000, 30000, 30000), tiny, 4, 16))
w('truncated.nii', nifti((16, 16, 16), tiny[:3000]))
w('huge.nii.gz', gzip.compress(nifti((30000, 30000, 30000), tiny)))
w('ok.nii.gz', gzip.compress(nifti((16, 16, 16), tiny)))
def vti(extent, comps=1, compressor=''):
    e = ' '.join('0 %d' % (n - 1) for n in extent)
    return ('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian"%s>\n'
            ' <ImageData WholeExtent="%s" Origin="0 0 0" Spacing="1 1 1">\n  <Piece Extent="%s">\n'
            '   <PointData Scalars="s">\n    <DataArray type="Float32" Name="s" NumberOfComponents="%d" format="ascii">\n'
            '%s\n    </DataArray>\n   </PointData>\n  </Piece>\n </ImageData>\n</VTKFile>\n'
            % (compressor, e, e, comps, ' '.join(str(x % 97) for x in range(extent[0] * extent[1] * extent[2] * comps))))
w('ok.vti', vti((8, 8, 8)))
w('huge.vti', vti((2, 2, 2)).replace('0 1 0 1 0 1', '0 99999 0 99999 0 99999'))
w('huge-compressed.vti', vti((2, 2, 2), compressor=' compressor="vtkZLibDataCompressor"').replace('0 1 0 1 0 1', '0 99999 0 99999 0 99999'))
w('components.vti', vti((2, 2, 2)).replace('NumberOfComponents="1"', 'NumberOfComponents="2000000000"'))
def slc(dims, comp, body, icon=(2, 2), icon_bytes=None):
    head = '11111 %d %d %d 8 1.0 1.0 1.0 0 0 0 %d\n%d %d X' % (dims + (comp,) + icon)
    return head.encode() + bytes(3 * icon[0] * icon[1] if icon_bytes is None else icon_bytes) + body
w('ok.slc', slc((16, 16, 16), 0, tiny))
w('huge.slc', slc((50000, 50000, 50000), 0, tiny))
w('truncated.slc', slc((16, 16, 16), 0, tiny[:3000]))
w('overrun.slc', slc((4, 4, 1), 1, b'5 X' + bytes([0x7f, 1, 0, 0, 0])))
w('noend.slc', slc((4, 4, 1), 1, b'2 X' + bytes([0x81, 7])))
w('icon.slc', slc((4, 4, 4), 0, b'', icon=(100000, 100000), icon_bytes=100))
# For the mapper options: a 64^3 volume, empty (whole 8^3 blocks) but for a
# 16^3 cube in the middle.
block = bytearray(64 * 64 * 64)
for z in range(24, 40):
    for y in range(24, 40):
        for x in range(24, 40):
            block[(z * 64 + y) * 64 + x] = 100 + (x * y + z) % 100
w('block.raw', bytes(block))
w('block.mhd', mhd('64 64 64', data='block.raw'))
w('opaque.tf', 'opacity 0 0\nopacity 50 0\nopacity 100 1\nopacity 255 1\ncolor 0 1 1 1\n')
w('solid.tf', 'opacity 0 1\nopacity 255 1\n')
w('soft.tf', 'opacity 0 0\nopacity 50 0\nopacity 100 0.3\nopacity 255 0.6\ncolor 0 1 0.8 0.6\n')
PY

# shellcheck source-path=SCRIPTDIR source=cli-checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/cli-checks.sh"

good() { # description args...
  local what="$1"
  shift
  rm -rf "${out:?}"/*
  if timeout -k 5 "${limit}" "${bin}" "$@" -o "${out}/x.png" --size 48 48 >"${work}/stdout" 2>"${work}/stderr" &&
    [[ -s "${out}/x.png" ]] && grep -q '^wrote ' "${work}/stdout"; then
    report ok "${what}"
  else
    report fail "${what}" "$(head -c 300 "${work}/stderr")"
  fi
}

# Well-formed files of each format still render.
for f in ok.mhd ok.nhdr ok.nrrd ok.nii ok.nii.gz ok.vti ok.slc; do
  good "renders ${f}" "${d}/${f}"
done

# Claims the data cannot back, sizes that overflow, truncated data: exit 1.
o=(-o "${out}/x.png" --size 48 48)
bad 1 "MetaImage claiming 10^15 voxels of a 4 KB data file" "${d}/huge.mhd" "${o[@]}"
bad 1 "MetaImage whose size overflows 64 bits" "${d}/overflow.mhd" "${o[@]}"
bad 1 "MetaImage with a truncated data file" "${d}/truncated.mhd" "${o[@]}"
bad 1 "MetaImage (LOCAL) with 3 bytes of data" "${d}/local.mha" "${o[@]}"
bad 1 "compressed MetaImage claiming 27 GB from 100 bytes" "${d}/deflated.mha" "${o[@]}"
bad 1 "MetaImage file pattern with %s (crashed MetaIO)" "${d}/pattern.mhd" "${o[@]}"
bad 1 "MetaImage file pattern with step 0 (crashed MetaIO)" "${d}/pattern-step0.mhd" "${o[@]}"
bad 1 "MetaImage NDims = -5 (hung MetaIO)" "${d}/ndims.mhd" "${o[@]}"
bad 1 "MetaImage with 2e9 channels" "${d}/channels.mhd" "${o[@]}"
bad 1 "NRRD claiming 8e9 voxels of a 4 KB data file" "${d}/huge.nhdr" "${o[@]}"
bad 1 "NRRD with truncated inline data" "${d}/truncated.nrrd" "${o[@]}"
bad 1 "gzip NRRD claiming 64 GB from a few bytes" "${d}/gzip.nrrd" "${o[@]}"
bad 1 "ascii NRRD claiming 1e9 values of 8" "${d}/ascii.nhdr" "${o[@]}"
bad 1 "NRRD file pattern with %s (format string)" "${d}/pattern.nhdr" "${o[@]}"
bad 1 "NRRD file pattern with step 0 (endless loop)" "${d}/step0.nhdr" "${o[@]}"
bad 1 "NRRD with an empty data file" "${d}/nodatafile.nhdr" "${o[@]}"
bad 1 "NRRD without sizes (read out of bounds)" "${d}/nosizes.nhdr" "${o[@]}"
bad 1 "NRRD dimension 1e9" "${d}/dimension.nhdr" "${o[@]}"
bad 1 "NIfTI claiming 2.7e13 voxels" "${d}/huge.nii" "${o[@]}"
bad 1 "NIfTI with truncated data" "${d}/truncated.nii" "${o[@]}"
bad 1 "gzip NIfTI claiming 2.7e13 voxels" "${d}/huge.nii.gz" "${o[@]}"
bad 1 "VTK XML image claiming 1e15 voxels" "${d}/huge.vti" "${o[@]}"
bad 1 "compressed VTK XML image larger than memory" "${d}/huge-compressed.vti" "${o[@]}"
bad 1 "VTK XML image with 2e9 components" "${d}/components.vti" "${o[@]}"
bad 1 "SLC claiming 1.25e14 voxels" "${d}/huge.slc" "${o[@]}"
bad 1 "SLC with truncated slices" "${d}/truncated.slc" "${o[@]}"
bad 1 "SLC run-length code past its slice (heap overflow)" "${d}/overrun.slc" "${o[@]}"
bad 1 "SLC slice without an end code (read overrun)" "${d}/noend.slc" "${o[@]}"
bad 1 "SLC icon of 1e10 bytes" "${d}/icon.slc" "${o[@]}"
nl="${d}/new
line.mhd"
cp "${d}/huge.mhd" "${nl}"
bad 1 "a file name with a newline still gives one line" "${nl}" "${o[@]}"

# Mapper options: the values reach the mapper (read back with --print-settings).
settings() { # args... -> the settings and last-frame lines
  timeout -k 5 "${limit}" "${bin}" "${d}/block.mhd" --size 64 64 -o "${out}/s.png" --print-settings "$@" 2>/dev/null |
    grep -E '^(settings|last-frame): '
}
field() { # name lines -> value
  grep -o "[ :]$1=[^ ]*" <<<"$2" | head -n 1 | cut -d= -f2
}
expect() { # description lines name=value...
  local what="$1" lines="$2" bad="" kv
  shift 2
  for kv in "$@"; do
    [[ "$(field "${kv%%=*}" "${lines}")" == "${kv#*=}" ]] || bad+=" ${kv} (got $(field "${kv%%=*}" "${lines}"))"
  done
  if [[ -z "${bad}" && -n "${lines}" ]]; then report ok "${what}"; else report fail "${what}" "${bad:-no settings printed}"; fi
}
defaults="$(settings --tf "${d}/opaque.tf")"
expect "defaults as documented" "${defaults}" occlusion-mode=straight-lines \
  occlusion-image-sample-distance=0 slices-per-occlusion-update=4 near-field=0 \
  preintegration=on jittering=on occlusion-prefilter=on early-ray-termination=on \
  empty-space-skipping=on tight-slicing=on lod=on
set_all="$(settings --tf "${d}/opaque.tf" --occlusion-mode disk-blur --kernel 8 \
  --slices-per-occlusion-update 6 --occlusion-image-sample-distance 2 --near-field 8 \
  --no-preintegration --no-jittering --no-occlusion-prefilter --no-early-ray-termination \
  --no-empty-space-skipping --no-tight-slicing --no-lod)"
expect "every option reaches the mapper" "${set_all}" occlusion-mode=disk-blur kernel=8 \
  occlusion-image-sample-distance=2 slices-per-occlusion-update=6 near-field=8 \
  preintegration=off jittering=off occlusion-prefilter=off early-ray-termination=off \
  empty-space-skipping=off tight-slicing=off lod=off
expect "--old-defaults: the defaults before issue 12" \
  "$(settings --tf "${d}/opaque.tf" --old-defaults)" occlusion-mode=disk-blur \
  occlusion-image-sample-distance=4 near-field=0 preintegration=off
# (the near field spans whole updates: 8 slabs are two of 6)
expect "the frame uses what was set" "${set_all}" occlusion-texel=2 near-field-slabs=12 \
  pre-integrated=off

# ... and changes what the mapper does (its counters of the last frame).
more() { # description name lines-a lines-b: a's value > b's
  local a b
  a="$(field "$2" "$3")" b="$(field "$2" "$4")"
  if [[ -n "${a}" && -n "${b}" ]] && awk -v a="${a}" -v b="${b}" 'BEGIN { exit !(a > b) }'; then
    report ok "$1 ($2 ${a} > ${b})"
  else
    report fail "$1" "$2: '${a}' is not > '${b}'"
  fi
}
more "--slices-per-occlusion-update 1 updates more often" occlusion-passes \
  "$(settings --tf "${d}/opaque.tf" --slices-per-occlusion-update 1)" "${defaults}"
# (the open-ray check runs once per group of 128 slices: more slices than that)
fine=(--tf "${d}/solid.tf" --sample-distance 0.2)
more "--no-early-ray-termination draws slices the default skips" skipped-slices \
  "$(settings "${fine[@]}")" "$(settings "${fine[@]}" --no-early-ray-termination)"
more "--no-empty-space-skipping slices the empty space too" slices \
  "$(settings --tf "${d}/opaque.tf" --no-empty-space-skipping)" "${defaults}"
clip=(--clip "32,0,0,1,0,0")
more "--no-tight-slicing covers more pixels behind a clipping plane" pixel-slices \
  "$(settings --tf "${d}/opaque.tf" "${clip[@]}" --no-tight-slicing --no-empty-space-skipping)" \
  "$(settings --tf "${d}/opaque.tf" "${clip[@]}" --no-empty-space-skipping)"

# ... or the picture.
picture() { # name args...
  local name="$1"
  shift
  timeout -k 5 "${limit}" "${bin}" "${d}/block.mhd" --tf "${d}/soft.tf" --cone-angle 60 --size 64 64 \
    -o "${out}/${name}.png" "$@" >/dev/null 2>&1
}
mkdir -p "${out}"
differs() { # description "options a" "options b": the two pictures differ
  # shellcheck disable=SC2086 # each string is several words
  picture a $2
  # shellcheck disable=SC2086
  picture b $3
  if [[ -s "${out}/a.png" && -s "${out}/b.png" ]] && ! cmp -s "${out}/a.png" "${out}/b.png"; then
    report ok "$1 changes the picture"
  else
    report fail "$1 changes the picture" "same picture either way (or none)"
  fi
}
for option in "--occlusion-mode disk-blur" "--occlusion-image-sample-distance 4" \
  "--no-jittering" "--no-preintegration" "--old-defaults"; do
  differs "${option}" "" "${option}"
done
# The near field and the prefilter matter where the occlusion is coarse;
# the prefilter only for slabs classified at their middle.
differs "--near-field -1" "--occlusion-image-sample-distance 4" \
  "--occlusion-image-sample-distance 4 --near-field -1"
far=(--occlusion-image-sample-distance 4 --near-field 0 --no-preintegration)
differs "--no-occlusion-prefilter" "${far[*]}" "${far[*]} --no-occlusion-prefilter"

# Out of range: command-line errors, not clamped.
bad 2 "--occlusion-image-sample-distance -1" "${d}/block.mhd" --occlusion-image-sample-distance -1 "${o[@]}"
bad 2 "--near-field -2" "${d}/block.mhd" --near-field -2 "${o[@]}"
bad 2 "--near-field 33" "${d}/block.mhd" --near-field 33 "${o[@]}"
bad 2 "--occlusion-image-sample-distance 9" "${d}/block.mhd" --occlusion-image-sample-distance 9 "${o[@]}"
bad 2 "--slices-per-occlusion-update 0" "${d}/block.mhd" --slices-per-occlusion-update 0 "${o[@]}"
bad 2 "--slices-per-occlusion-update 8" "${d}/block.mhd" --slices-per-occlusion-update 8 "${o[@]}"
bad 2 "straight lines, 16 directions, 5 slices per update" "${d}/block.mhd" \
  --occlusion-mode straight-lines --kernel 16 --slices-per-occlusion-update 5 "${o[@]}"
bad 2 "--occlusion-mode sideways" "${d}/block.mhd" --occlusion-mode sideways "${o[@]}"
bad 2 "an option value with a newline still gives one line" "${d}/block.mhd" --occlusion-mode "a
b" "${o[@]}"

echo "dovr-render input and options: ${passed} passed, ${failed} failed"
[[ "${failed}" == 0 ]]
