#!/usr/bin/env bash
# Installs every system package simchair needs, from Debian 12's archive.
# Run as root (or with sudo). Idempotent: apt-get skips what is present.
# Non-interactive; Debian's slurm and munge packages start no daemon here
# (scripts/slurm-local.sh starts a one-node cluster for CI and by hand).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev libopenblas-serial-dev libcgal-dev libgmp-dev libmpfr-dev
  libceres-dev libgoogle-glog-dev libgflags-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libboost-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  calculix-ccx gnuplot-nox
  libsimbody-dev
  python3-vtk9
  libmatio-dev python3-h5py
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-scipy python3-matplotlib python3-pytest
  munge slurmctld slurmd slurm-client
  chromium
)
export DEBIAN_FRONTEND=noninteractive
if ! dpkg -s "${PACKAGES[@]}" >/dev/null 2>&1; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}"
fi
