#!/usr/bin/env bash
# Run ON THE GPU MACHINE from the repository root (the device tool: carry .device-debs, made here
# by bench/learning/gpu/fetch-debs.sh). Builds flam-train-local and flam-bench-learning against
# the CUDA libtorch of the machine's PyTorch (no DDS: the learner builds on its own), then
#   1. the correctness anchor: cart-pole swing-up for CARTPOLE_STEPS env steps (default 100000),
#      to compare with the official TD-MPC2 curve (about 750-790 at 100k env steps);
#   2. FLAM vs TD-MPC2 on h1-walk-v0 for WALK_STEPS env steps each (default 20000), side by side;
# and writes everything under ${OUT:-bench-results/gpu}. Every stage is bounded by timeout so
# the command ends inside the device tool's 10-minute limit (STAGE_S seconds per stage).
set -euo pipefail
out=${OUT:-bench-results/gpu}
mkdir -p "$out"
root=/tmp/flam-debs
mkdir -p "$root"
for f in .device-debs/*.deb; do dpkg -x "$f" "$root"; done
export LD_LIBRARY_PATH="$root/usr/lib/x86_64-linux-gnu:${LD_LIBRARY_PATH:-}"
torch_prefix=$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)')
cmake -S . -B build-gpu -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DFLAM_WITH_DDS=OFF -DFLAM_WITH_SIM=ON -DFLAM_WITH_TORCH=ON -DFLAM_BUILD_TESTS=OFF \
  -DFLAM_METRICS_HTTP=OFF \
  -DCMAKE_PREFIX_PATH="$root/usr;$torch_prefix" -DCMAKE_INCLUDE_PATH="$root/usr/include" \
  -DCMAKE_LIBRARY_PATH="$root/usr/lib/x86_64-linux-gnu" 2>&1 | tail -5
cmake --build build-gpu -j"$(nproc)" --target flam-train-local flam-bench-learning 2>&1 | tail -3
nvidia-smi --query-gpu=name,memory.total --format=csv | tee "$out/gpu.txt"
stage=${STAGE_S:-240}
timeout -s INT "$stage" build-gpu/bin/flam-train-local --config bench/learning/gpu.yaml \
  --task dmc-cartpole-swingup-v0 --set learner.steps="${CARTPOLE_STEPS:-100000}" --set learner.eval_freq=10000 \
  --work-dir "$out/cartpole" 2>&1 | grep -E "eval at|steps/s|parameters" | tail -15 || true
timeout -s INT "$stage" build-gpu/bin/flam-bench-learning --config bench/learning/gpu.yaml \
  --tasks h1-walk-v0 --seeds 1 --jobs 2 --eval-freq 5000 --set learner.steps="${WALK_STEPS:-20000}" \
  --out "$out/walk" 2>&1 | tail -5 || true
build-gpu/bin/flam-bench-learning --tasks h1-walk-v0 --seeds 1 --eval-freq 5000 --analyze-only \
  --out "$out/walk" > /dev/null 2>&1 || true
ls -R "$out" | head -40
