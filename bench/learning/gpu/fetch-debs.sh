#!/usr/bin/env bash
# Run HERE (Debian 12, network to the Debian archive): downloads the Debian packages the learner
# and the simulator need into .device-debs/ (git-ignored), for a GPU machine that has CUDA,
# PyTorch, CMake and ninja but no Debian packages. bench/learning/gpu/run.sh unpacks them there.
set -euo pipefail
cd "$(dirname "$0")/../../.."
mkdir -p .device-debs
cd .device-debs
apt-get download \
  libmujoco-dev libmujoco2.2.2 libyaml-cpp-dev libyaml-cpp0.7 libspdlog-dev libspdlog1.10 \
  libfmt-dev libfmt9 libcli11-dev nlohmann-json3-dev libtinyxml2-dev libtinyxml2-9 \
  libeigen3-dev libpng-dev libpng16-16
du -sh .
