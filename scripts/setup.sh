#!/usr/bin/env bash
# Idempotent set-up for a Debian 12 machine: installs only the packages that are missing.
# Usage: bash scripts/setup.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build
  paraview-dev python3-paraview
  paraview openmpi-bin # pvbatch and mpiexec: the test on two MPI ranks
  libcgal-dev
  xvfb xauth
  libopenmpi-dev libx11-dev libglew-dev
  libgtest-dev
  libglpk-dev          # stage 4: the interval assignment MILP
  liblemon-dev         # stage 4: the interval assignment's network components (network simplex)
  gmsh python3-gmsh    # bench/: the quality and speed comparison with Gmsh
  python3-meshio       # examples/export_mesh.py: Gmsh .msh 4.1 and Abaqus .inp
  python3-matplotlib   # examples/sweep_element_size.py: the plots
  clang libclang-rt-14-dev  # Testing/Fuzz: the libFuzzer target over the core
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
