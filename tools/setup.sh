#!/usr/bin/env bash
# Installs every Debian 12 package faultline needs, and nothing when all are present.
# Idempotent and non-interactive: `apt-get update` runs once, only if something is missing.
# Usage: tools/setup.sh [--isolation-only] [--fuzz]
#   --fuzz adds clang-14 with its sanitizer and libFuzzer runtimes (the `fuzz` preset).
set -euo pipefail

# Without the simulator: the isolator, records, scoring (OpenCV draws its figures) and the
# commands hmm, isolate, report, calibrate, merge.
core=(build-essential cmake ninja-build pkg-config git
      libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libopencv-dev
      libgtest-dev libgmock-dev libbenchmark-dev)
# The full testbed: simulator, perception, and a single-node Slurm for campaigns.
full=(libbullet-dev libbullet-extras-dev liburdfdom-dev liborocos-kdl-dev libkdl-parser-dev
      libassimp-dev libosmesa6-dev libpcl-dev
      slurmctld slurmd slurm-client munge jq)
# The fuzz preset: clang-14, whose libclang-rt-14-dev holds the ASan, UBSan and libFuzzer
# runtimes (libclang_rt.fuzzer); libfuzzer-14-dev only for linking -lFuzzer by hand.
# The scenario, campaign and URDF fuzz targets build the URDF loader (robots/) too.
fuzz=(clang-14 libclang-rt-14-dev libfuzzer-14-dev
      liburdfdom-dev liborocos-kdl-dev libkdl-parser-dev libassimp-dev)

with_sim=1
with_fuzz=0
for arg in "$@"; do
  case "$arg" in
    --isolation-only) with_sim=0 ;;
    --fuzz) with_fuzz=1 ;;
    *) echo "setup: unknown option '$arg' (expected --isolation-only, --fuzz)" >&2; exit 2 ;;
  esac
done
packages=("${core[@]}")
((with_sim)) && packages+=("${full[@]}")
((with_fuzz)) && packages+=("${fuzz[@]}")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
