#!/usr/bin/env bash
# Installs the Debian 12 packages dcmstress builds and tests with; nothing else is fetched.
# Idempotent: packages already present are left alone, so a second run costs about a second.
# Usage: scripts/install-deps.sh [--fuzz]
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev          # Bullet 3.24, double precision via pkg-config bullet-float64
  libeigen3-dev          # Eigen 3.4
  liburdfdom-dev liburdfdom-tools   # URDF parser and check_urdf
  catch2                 # Catch2 2.13 (header only)
  libcli11-dev           # CLI11 2.1
  libtomlplusplus-dev    # toml++ 3.3
  nlohmann-json3-dev     # nlohmann/json 3.11
  libbenchmark-dev       # Google Benchmark 1.7
  libopenmpi-dev openmpi-bin        # MPI executor of campaigns
  clang-format           # clang-format 14: scripts/format.sh, scripts/check-format.sh
  libmujoco-dev          # MuJoCo 2.2, the second physics engine (engine = "mujoco")
  libassimp-dev          # assimp 5.2, mesh files (STL, OBJ, DAE) of URDF <mesh> collisions (lib/mesh)
)
# --fuzz: also clang 14 and its libFuzzer and sanitizer runtimes (docs/reliability.md, "Fuzzing").
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run this script as root (apt-get)" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
