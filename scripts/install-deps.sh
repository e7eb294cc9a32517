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
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# nanopb's runtime (pb_encode.c, pb_decode.c, pb_common.c) is compiled into the firmware for the M4F, so its
# sources are needed, not only Debian's x86 library: they come from Debian's source package, unpacked once
# into .deps/ (MAGMPC_DEPS_DIR) next to the checkout.
NANOPB_VERSION=0.4.7
deps_dir="${MAGMPC_DEPS_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.deps}"
fetch_nanopb_source() {
  local dest="$deps_dir/nanopb-$NANOPB_VERSION"
  [ -f "$dest/pb_decode.c" ] && return 0
  command -v dpkg-source >/dev/null || { echo "install-deps: dpkg-source (dpkg-dev) is needed to unpack nanopb" >&2; return 1; }
  local work
  work="$(mktemp -d)"
  chmod 755 "$work"  # apt's download sandbox user (_apt) must reach the lists and the download folder
  mkdir -p "$work/lists/partial" "$deps_dir"
  chmod -R a+rwX "$work"
  printf 'deb-src http://deb.debian.org/debian bookworm main\n' > "$work/sources.list"
  local opts=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null -o "Dir::State::Lists=$work/lists")
  apt-get "${opts[@]}" -q update >/dev/null
  (cd "$work" && apt-get "${opts[@]}" -q source --download-only "nanopb=$NANOPB_VERSION-2" >/dev/null 2>&1)
  (cd "$work" && dpkg-source -x --skip-patches nanopb_*.dsc src >/dev/null 2>&1)
  rm -rf "$dest"
  mv "$work/src" "$dest"
  rm -rf "$work"
  [ -f "$dest/pb_decode.c" ] || { echo "install-deps: FAILED to unpack the nanopb sources into $dest" >&2; return 1; }
  echo "install-deps: nanopb $NANOPB_VERSION sources in $dest"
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
