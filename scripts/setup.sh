#!/usr/bin/env bash
# Installs the Debian 12 packages pcmdm needs, only those that are missing. Idempotent.
# Usage: scripts/setup.sh [--with-blender] [--with-chromium]
set -euo pipefail
packages=(build-essential cmake pkg-config ccache libtorch-dev libopenblas0-pthread libopenblas-dev libstb-dev fonts-dejavu-core
          nlohmann-json3-dev libcli11-dev libzip-dev zlib1g-dev libpng-dev libgif-dev
          libcpp-httplib-dev libgtest-dev libbenchmark-dev)
for arg in "$@"; do
  case "$arg" in
    --with-blender) packages+=(blender) ;;
    --with-chromium) packages+=(chromium nodejs npm) ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# LibTorch without OpenBLAS falls back to reference BLAS (~25x slower): say so loudly.
blas=$(update-alternatives --query libblas.so.3-x86_64-linux-gnu 2>/dev/null | awk '/^Value:/{print $2}')
case "$blas" in
  *openblas*) ;;
  *) echo "setup: warning: libblas.so.3 points to '$blas', not OpenBLAS; LibTorch will be slow" >&2 ;;
esac
