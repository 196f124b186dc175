#!/usr/bin/env bash
# Fetch real volumes from Debian bookworm packages into the data cache:
#   ${DOVR_DATA_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/dovr}
# Each package is fetched with `apt-get download` and unpacked with `dpkg-deb -x`
# in a temporary folder (nothing is installed). Files already in the cache are
# kept. The cache folder's path is printed on stdout at the end.
#
# Usage: scripts/fetch-data.sh [--all]
#   (default)  the CT head only: cranium_ct.raw + cranium_ct.mhd
#   --all      also mri_head_t1.nii.gz, brainsmall.raw + brainsmall.mhd,
#              nut.slc and heart.vti
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

all=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --all) all=1 ;;
    -h | --help)
      usage
      exit 0
      ;;
    *)
      usage >&2
      die "unknown argument '$1'"
      ;;
  esac
  shift
done

need_cmd apt-get apt-cache dpkg-deb tar gzip mktemp

cache="$(dovr_data_dir)"
mkdir -p "${cache}" || die "cannot create the data cache folder ${cache}"
[[ -w "${cache}" ]] || die "the data cache folder ${cache} is not writable"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/dovr-fetch.XXXXXX")"
# Partial files written into the cache are named *.part.$$ and moved into place
# only when complete, so an interrupted run never leaves a file that looks done.
cleanup() {
  rm -rf "${tmp}"
  rm -f "${cache}"/*.part."$$"
}
trap cleanup EXIT
# apt-get download drops root privileges to the _apt user when it can; the
# per-package download folders are handed to that user (see unpack_pkg), and the
# temp folder only needs to be traversable for it.
chmod 0711 "${tmp}"

# --- helpers -------------------------------------------------------------------

apt_updated=0
# Make sure apt knows a candidate version of $1; run `apt-get update` once if not.
ensure_candidate() {
  local pkg="$1" cand
  cand="$(apt-cache policy "${pkg}" 2>/dev/null | sed -n 's/^ *Candidate: *//p')"
  if [[ -z "${cand}" || "${cand}" == "(none)" ]]; then
    if [[ ${apt_updated} -eq 0 ]]; then
      log "apt has no candidate for ${pkg}; running apt-get update"
      as_root env DEBIAN_FRONTEND=noninteractive apt-get update
      apt_updated=1
      cand="$(apt-cache policy "${pkg}" 2>/dev/null | sed -n 's/^ *Candidate: *//p')"
    fi
    if [[ -z "${cand}" || "${cand}" == "(none)" ]]; then
      die "apt has no installable version of package ${pkg} (is this Debian bookworm with the main archive in sources.list?)"
    fi
  fi
}

# Download package $1 (once per run) and unpack it. Sets pkg_root (the unpacked
# tree) and pkg_contents (the `dpkg-deb -c` listing). Not run in a subshell, so
# that apt_updated survives between calls.
pkg_root=""
pkg_contents=""
unpack_pkg() {
  local pkg="$1" dir="${tmp}/${1}" deb
  pkg_root="${dir}/root"
  pkg_contents="${dir}/contents"
  [[ -d "${pkg_root}" ]] && return 0
  ensure_candidate "${pkg}"
  mkdir -p "${dir}/deb"
  if [[ "$(id -u)" -eq 0 ]] && id _apt >/dev/null 2>&1; then
    chown _apt "${dir}/deb"
  fi
  log "downloading package ${pkg}"
  (cd "${dir}/deb" && apt-get download "${pkg}") >&2 ||
    die "apt-get download ${pkg} failed"
  deb="$(find "${dir}/deb" -maxdepth 1 -name '*.deb' -print -quit)"
  [[ -n "${deb}" ]] || die "apt-get download ${pkg} produced no .deb file"
  log "unpacking $(basename "${deb}")"
  dpkg-deb -c "${deb}" >"${pkg_contents}" || die "cannot list ${deb}"
  mkdir -p "${dir}/unpack"
  dpkg-deb -x "${deb}" "${dir}/unpack" || die "cannot unpack ${deb}"
  mv "${dir}/unpack" "${pkg_root}"
}

# Does the package listing hold a regular file or symlink at ./$1?
pkg_lists() {
  awk -v want="./${1#/}" '$6 == want { found = 1 } END { exit !found }' "${pkg_contents}"
}

# Path inside the unpacked tree for package path $1, following symlinks the
# package itself ships (absolute targets are taken inside the tree).
resolve_in_root() {
  local p="${1#/}" target hops=0
  while [[ -L "${pkg_root}/${p}" ]]; do
    hops=$((hops + 1))
    [[ ${hops} -le 16 ]] || die "too many symlinks resolving /${1#/} in the package"
    target="$(readlink "${pkg_root}/${p}")"
    case "${target}" in
      /*) p="${target#/}" ;;
      *) p="$(dirname "${p}")/${target}" ;;
    esac
  done
  printf '%s\n' "${pkg_root}/${p}"
}

# Extract file $2 (absolute path inside package $1) to $3. If the package lists
# it only compressed ($2.gz or $2.xz, as Debian does with some files under
# /usr/share/doc), decompress it on the way.
extract_file() {
  local pkg="$1" path="$2" dest="$3" src
  unpack_pkg "${pkg}"
  if pkg_lists "${path}"; then
    src="$(resolve_in_root "${path}")"
    [[ -f "${src}" ]] || die "${path} in ${pkg} is not a regular file (or a dangling link)"
    cp "${src}" "${dest}"
  elif pkg_lists "${path}.gz"; then
    log "${pkg} ships ${path} gzip-compressed; decompressing"
    src="$(resolve_in_root "${path}.gz")"
    gzip -dc "${src}" >"${dest}"
  elif pkg_lists "${path}.xz"; then
    need_cmd xz
    log "${pkg} ships ${path} xz-compressed; decompressing"
    src="$(resolve_in_root "${path}.xz")"
    xz -dc "${src}" >"${dest}"
  else
    die "package ${pkg} has no file ${path} (nor ${path}.gz / .xz); see: dpkg-deb -c on its .deb"
  fi
}

file_size() { stat -c %s "$1"; }

# Fail unless file $1 has exactly $2 bytes ($3 names it in the message).
check_size() {
  local f="$1" want="$2" what="$3" got
  got="$(file_size "${f}")"
  [[ "${got}" -eq "${want}" ]] ||
    die "${what}: expected ${want} bytes, got ${got} (${f}); the package's data is not what this script expects"
}

# True when $1 exists and (if $2 is given) has exactly $2 bytes.
have_file() {
  [[ -s "$1" ]] || return 1
  [[ $# -lt 2 ]] || [[ "$(file_size "$1")" -eq "$2" ]]
}

# Write stdin to $1 atomically (only when the content differs from what is there).
write_text() {
  local dest="$1" part="$1.part.$$"
  cat >"${part}"
  if [[ -f "${dest}" ]] && cmp -s "${part}" "${dest}"; then
    rm -f "${part}"
  else
    mv -f "${part}" "${dest}"
    log "wrote ${dest}"
  fi
}

fetched=()
skipped=()

# --- the CT head (always) ---------------------------------------------------------

ct_bytes=$((256 * 256 * 108 * 2))
ct_raw="${cache}/cranium_ct.raw"
if have_file "${ct_raw}" "${ct_bytes}"; then
  skipped+=("cranium_ct.raw")
else
  [[ ! -e "${ct_raw}" ]] || warn "${ct_raw} has the wrong size; fetching it again"
  inv3="${tmp}/Cranium.inv3"
  extract_file invesalius-examples \
    /usr/share/doc/invesalius-examples/examples/Cranium.inv3 "${inv3}"
  # Cranium.inv3 is a gzip-compressed tar; the volume is <folder>/matrix.dat
  # (tmpocjcea/matrix.dat in 3.1.99998-4). Find the member rather than trust the name.
  member="$(tar -tzf "${inv3}" | grep -E '(^|/)matrix\.dat$' | head -n 1)" || true
  [[ -n "${member}" ]] || die "Cranium.inv3 has no member named matrix.dat"
  log "extracting ${member} from Cranium.inv3"
  tar -xzOf "${inv3}" "${member}" >"${ct_raw}.part.$$"
  check_size "${ct_raw}.part.$$" "${ct_bytes}" "CT volume ${member} (256x256x108 int16)"
  mv -f "${ct_raw}.part.$$" "${ct_raw}"
  fetched+=("cranium_ct.raw")
fi
write_text "${cache}/cranium_ct.mhd" <<'EOF'
ObjectType = Image
NDims = 3
DimSize = 256 256 108
ElementType = MET_SHORT
ElementSpacing = 0.9570312 0.9570312 1.5
ElementByteOrderMSB = False
ElementDataFile = cranium_ct.raw
EOF

# --- the rest (--all) -------------------------------------------------------------

# fetch_plain NAME PKG PATH: copy PATH from PKG to $cache/NAME unless present.
fetch_plain() {
  local name="$1" pkg="$2" path="$3" dest="${cache}/$1"
  if have_file "${dest}"; then
    skipped+=("${name}")
    return 0
  fi
  extract_file "${pkg}" "${path}" "${dest}.part.$$"
  [[ -s "${dest}.part.$$" ]] || die "${path} from ${pkg} is empty"
  mv -f "${dest}.part.$$" "${dest}"
  fetched+=("${name}")
}

if [[ ${all} -eq 1 ]]; then
  # MRI head (NIfTI, gzip-compressed): check the gzip stream before accepting it.
  mri="${cache}/mri_head_t1.nii.gz"
  if have_file "${mri}" && ! gzip -t "${mri}" 2>/dev/null; then
    warn "${mri} is not a valid gzip file; fetching it again"
    rm -f "${mri}"
  fi
  fetch_plain mri_head_t1.nii.gz insighttoolkit5-examples \
    /usr/share/doc/insighttoolkit5-examples/examples/Data/KmeansTest_T1UCharRaw.nii.gz
  gzip -t "${mri}" || die "${mri} is not a valid gzip file"

  # UNC MR brain, downsampled: a 62-byte header, then 128x128x84 uchar. Keep only
  # the voxels, so the .mhd needs no HeaderSize.
  brain_bytes=$((128 * 128 * 84))
  brain_raw="${cache}/brainsmall.raw"
  if have_file "${brain_raw}" "${brain_bytes}"; then
    skipped+=("brainsmall.raw")
  else
    [[ ! -e "${brain_raw}" ]] || warn "${brain_raw} has the wrong size; fetching it again"
    den="${tmp}/brainsmall.den"
    extract_file libvolpack1-dev /usr/share/doc/libvolpack1-dev/examples/brainsmall.den "${den}"
    check_size "${den}" $((62 + brain_bytes)) "brainsmall.den (62-byte header + 128x128x84 uchar)"
    tail -c "${brain_bytes}" "${den}" >"${brain_raw}.part.$$"
    check_size "${brain_raw}.part.$$" "${brain_bytes}" "brainsmall voxels"
    mv -f "${brain_raw}.part.$$" "${brain_raw}"
    fetched+=("brainsmall.raw")
  fi
  write_text "${cache}/brainsmall.mhd" <<'EOF'
ObjectType = Image
NDims = 3
DimSize = 128 128 84
ElementType = MET_UCHAR
ElementSpacing = 1 1 1
ElementByteOrderMSB = False
ElementDataFile = brainsmall.raw
EOF

  # Tiny volumes for fast tests, both from mayavi2 (downloaded once).
  fetch_plain nut.slc mayavi2 /usr/lib/python3/dist-packages/mayavi/tests/data/nut.slc
  fetch_plain heart.vti mayavi2 /usr/share/doc/mayavi2/examples/mayavi/data/heart.vti
fi

if [[ ${#fetched[@]} -gt 0 ]]; then
  log "fetched: ${fetched[*]}"
fi
if [[ ${#skipped[@]} -gt 0 ]]; then
  log "already present, kept: ${skipped[*]}"
fi
log "data cache: ${cache}"
printf '%s\n' "${cache}"
