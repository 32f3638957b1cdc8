#!/usr/bin/env bash
# Installs btcheck's build and test dependencies from Debian's packages (Debian 12). clang and
# libclang-rt-14-dev (libFuzzer and the sanitizer runtimes; only recommended by clang) build the
# fuzz targets (tools/fuzz-smoke.sh). libgraphviz-dev draws the pictures (libgvc, in-process),
# graphviz is `dot` for DOT files, chromium runs the browser test (docs/pictures.md).
# pybind11-dev builds the Python module; pytest, distributed (Dask) and tqdm are what its tests
# and btcheck.dask use (docs/python.md).
set -euo pipefail
packages=(build-essential cmake clang-format git nlohmann-json3-dev libtinyxml2-dev libcli11-dev libfmt-dev libcpptoml-dev
          libboost-graph-dev googletest libgtest-dev libbenchmark-dev librapidcheck-dev
          libpython3.11-dev pybind11-dev python3-pytest python3-distributed python3-tqdm
          clang libclang-rt-14-dev
          graphviz libgraphviz-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
