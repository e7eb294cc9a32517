#!/usr/bin/env bash
# Installs every Debian package magmpc needs (idempotent: only what is missing is installed).
# Usage: scripts/install-deps.sh        (as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  # build tools
  build-essential cmake ninja-build pkg-config git ca-certificates
  # host libraries
  libeigen3-dev libsuitesparse-dev libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libkainjow-mustache-dev
  # sanitizers and fuzzing (clang runtime), formatting
  clang libclang-rt-14-dev clang-format
  # cross toolchain and target emulator
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi qemu-system-arm
  # board protocol, plots
  nanopb libnanopb-dev protobuf-compiler python3-protobuf gnuplot-nox dpkg-dev
  # the vision PC's side: Python package (visionpc/python/magmpc_link) and its tests
  python3 python3-serial python3-pytest python3-pip python3-setuptools python3-venv
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# nanopb's runtime (pb_encode.c, pb_decode.c, pb_common.c) is compiled into the firmware for the M4F, so its
# sources are needed, not only Debian's x86 library: they come from Debian's source package of the installed
# nanopb version, unpacked once into .deps/nanopb (MAGMPC_DEPS_DIR) next to the checkout. The deb-src entries
# are made from the machine's own apt sources (one-line .list files and deb822 .sources files alike), so the
# same mirror serves the sources as served the packages.
deps_dir="${MAGMPC_DEPS_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.deps}"

# Writes deb-src variants of every configured `deb` source into the folder $1.
source_entries() {
  local out="$1" f n=0
  mkdir -p "$out"
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f" > "$out/from-list-$n.list"
    n=$((n + 1))
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # deb822: keep every stanza whose Types include deb, as Types: deb-src (and Enabled: no stays off).
    awk 'BEGIN { RS = ""; ORS = "\n\n" }
         { keep = 0; out = ""; n = split($0, lines, "\n")
           for (i = 1; i <= n; i++) {
             line = lines[i]
             if (line ~ /^[Tt]ypes:/) { if (line ~ /[[:space:]]deb([[:space:]]|$)/) keep = 1; line = "Types: deb-src" }
             out = out line "\n" }
           if (keep) print out }' "$f" > "$out/from-sources-$n.sources"
    n=$((n + 1))
  done
  grep -qs -e '^deb-src' -e '^Types: deb-src' "$out"/* || return 1
}

fetch_nanopb_source() {
  local dest="$deps_dir/nanopb"
  local version
  version="$(dpkg-query -W -f='${Version}' nanopb 2>/dev/null)" || { echo "install-deps: the nanopb package is not installed" >&2; return 1; }
  [ -f "$dest/pb_decode.c" ] && [ "$(cat "$dest/.debian-version" 2>/dev/null)" = "$version" ] && return 0
  command -v dpkg-source >/dev/null || { echo "install-deps: dpkg-source (dpkg-dev) is needed to unpack nanopb" >&2; return 1; }
  local work
  work="$(mktemp -d)"
  chmod 755 "$work"  # apt's download sandbox user (_apt) must reach the lists and the download folder
  mkdir -p "$work/lists/partial" "$deps_dir"
  if ! source_entries "$work/sources"; then
    echo "install-deps: FAILED: no deb source in /etc/apt to make a deb-src entry from" >&2
    rm -rf "$work"
    return 1
  fi
  chmod -R a+rwX "$work"
  local opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$work/sources" -o "Dir::State::Lists=$work/lists")
  if ! apt-get "${opts[@]}" -q update >"$work/update.log" 2>&1; then
    echo "install-deps: FAILED to read the source indices of the configured mirrors:" >&2
    cat "$work/update.log" >&2
    rm -rf "$work"
    return 1
  fi
  (cd "$work" && apt-get "${opts[@]}" -q source --download-only "nanopb=$version" >"$work/source.log" 2>&1) ||
    { echo "install-deps: FAILED to download the source of nanopb $version:" >&2; cat "$work/source.log" >&2; rm -rf "$work"; return 1; }
  (cd "$work" && dpkg-source -x --skip-patches nanopb_*.dsc src >/dev/null 2>&1)
  rm -rf "$dest"
  mv "$work/src" "$dest"
  echo "$version" > "$dest/.debian-version"
  rm -rf "$work"
  [ -f "$dest/pb_decode.c" ] || { echo "install-deps: FAILED to unpack the nanopb sources into $dest" >&2; return 1; }
  echo "install-deps: nanopb $version sources in $dest"
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  fetch_nanopb_source
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

# Fail loudly if anything is still missing.
still=()
for p in "${missing[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || still+=("$p")
done
if [ ${#still[@]} -ne 0 ]; then
  echo "install-deps: FAILED to install: ${still[*]}" >&2
  exit 1
fi
fetch_nanopb_source
echo "install-deps: done"
