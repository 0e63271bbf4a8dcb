#!/usr/bin/env bash
# Installs the Debian 12 packages pcmdm needs, only those that are missing. Idempotent.
# Usage: scripts/setup.sh [--with-blender] [--with-chromium]
# The build's packages are required; Blender and Chromium (used only by tests that skip without
# them) are optional: a failure to install them is a warning, not an error.
set -euo pipefail
required=(build-essential cmake pkg-config ccache libtorch-dev libopenblas0-pthread libopenblas-dev libstb-dev fonts-dejavu-core
          nlohmann-json3-dev libcli11-dev libzip-dev zlib1g-dev libpng-dev libgif-dev
          libcpp-httplib-dev libgtest-dev libbenchmark-dev libgloo-dev wordnet-base wordnet-dev)
optional=()
want_node=0
for arg in "$@"; do
  case "$arg" in
    # Blender's glTF importer imports numpy, which Debian's blender package does not pull in.
    --with-blender) optional+=(blender python3-numpy) ;;
    --with-chromium) optional+=(chromium); want_node=1 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

missing_of() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
updated=0
apt_install() {
  [ "$updated" -eq 1 ] || { $sudo_cmd apt-get update -qq; updated=1; }
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "$@"
}

mapfile -t missing < <(missing_of "${required[@]}")
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt_install "${missing[@]}"
fi

mapfile -t missing < <(missing_of "${optional[@]}")
# Node.js may come from another repository (NodeSource's nodejs bundles npm and conflicts with
# Debian's npm package), so ask for Debian's only when the commands are absent.
if [ "$want_node" -eq 1 ]; then
  command -v node >/dev/null 2>&1 || missing+=(nodejs)
  command -v npm >/dev/null 2>&1 || missing+=(npm)
fi
for p in "${missing[@]}"; do
  echo "setup: installing $p (optional)"
  apt_install "$p" || echo "setup: warning: could not install $p; the tests that need it will skip" >&2
done

# LibTorch without OpenBLAS falls back to reference BLAS (~25x slower): say so loudly.
blas=$(update-alternatives --query libblas.so.3-x86_64-linux-gnu 2>/dev/null | awk '/^Value:/{print $2}')
case "$blas" in
  *openblas*) ;;
  *) echo "setup: warning: libblas.so.3 points to '$blas', not OpenBLAS; LibTorch will be slow" >&2 ;;
esac
