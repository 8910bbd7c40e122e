#!/usr/bin/env bash
# Installs every build and test dependency of labrador from Debian 12 packages
# (python3-h5py and python3-pandas: the test that reads timeseries.h5 from Python;
# pybind11-dev, python3-dev, python3-numpy and python3-pytest: the Python module, python/;
# libopenmpi-dev and openmpi-bin: labrador-mpi, studies over MPI ranks).
set -euo pipefail
packages=(build-essential cmake g++ libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
          libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libhdf5-dev python3-h5py python3-pandas clang
          pybind11-dev python3-dev python3-numpy python3-pytest libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
