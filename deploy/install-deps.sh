#!/usr/bin/env bash
# Installs the Debian 12 packages FLAM-DDS builds and runs with. Idempotent: when every package is
# present it changes nothing and prints so. Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format clang-tidy
  # the fuzz and sanitizer build (tests/fuzz): clang with libFuzzer and the sanitizer runtimes
  clang-14 libclang-rt-14-dev
  # DDS: Fast DDS (C++) and Cyclone DDS (C) with their code generators and tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools cyclonedds-dev cyclonedds-tools
  # DDS-Security (docs/security.md): Cyclone's plugins, openssl for a run's CAs and certificates,
  # libcrypto for flam-security
  libddsc0debian openssl libssl-dev
  # simulation, math, learning (libtorch is only fast with an optimized BLAS)
  libmujoco-dev libeigen3-dev libtorch-dev libopenblas0-openmp
  # rendering (render/): headless EGL with Mesa's software renderer, FFmpeg's libraries for H.264 MP4
  libegl-dev libegl1 libegl-mesa0 libgl1-mesa-dri libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev
  # plots: learning curves and benchmark figures are drawn with matplotlib (common/plot_figure.py)
  python3 python3-matplotlib
  # small libraries
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libpng-dev libtinyxml2-dev
  libcpp-httplib-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev iproute2 procps
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages present, nothing to do"
else
  echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# libtorch calls sgemm_ through libblas.so.3; make OpenBLAS (OpenMP build) the provider, since the
# reference BLAS that Debian may select otherwise is 15-20x slower.
blas_alt=/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3
current=$(update-alternatives --query libblas.so.3-x86_64-linux-gnu 2>/dev/null | awk '/^Value:/{print $2}')
if [[ -e "$blas_alt" && "$current" != "$blas_alt" ]]; then
  SUDO=""; if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  echo "install-deps: selecting OpenBLAS (openmp) as libblas.so.3"
  $SUDO update-alternatives --set libblas.so.3-x86_64-linux-gnu "$blas_alt"
  $SUDO update-alternatives --set liblapack.so.3-x86_64-linux-gnu \
    /usr/lib/x86_64-linux-gnu/openblas-openmp/liblapack.so.3 2>/dev/null || true
fi
