#!/usr/bin/env bash
# Style gates run by ctest (and so by .ci/run):
#   check_style.sh format SRC_DIR            every tracked C++ file is clang-format clean (.clang-format)
#   check_style.sh tidy SRC_DIR BUILD_DIR    every project translation unit passes clang-tidy (.clang-tidy),
#                                            except those that include libtorch: clang-tidy 14 cannot
#                                            parse libtorch 1.13's headers (clang-diagnostic-error in
#                                            ATen/core/ivalue), so they are format-checked only.
set -euo pipefail
mode=$1 src=$2
cd "$src"
files() {
  if git rev-parse --git-dir >/dev/null 2>&1; then
    git ls-files -- '*.cc' '*.h'
  else
    find common idl actors render learner reward_service deploy tests bench -name '*.cc' -o -name '*.h'
  fi
}
case "$mode" in
  format)
    mapfile -t all < <(files)
    bad=$(clang-format --dry-run "${all[@]}" 2>&1 | grep -oE '^[^:]+\.(cc|h):' | sort -u | tr -d ':' || true)
    if [[ -n $bad ]]; then
      echo "not clang-format clean (run: clang-format -i <file>):"
      echo "$bad"
      exit 1
    fi
    echo "clang-format: ${#all[@]} files clean"
    ;;
  tidy)
    build=$3
    [[ -f $build/compile_commands.json ]] || { echo "no $build/compile_commands.json"; exit 1; }
    mapfile -t tus < <(files | grep '\.cc$')
    # Only translation units this build compiled (components can be switched off), without libtorch.
    mapfile -t tus < <(python3 - "$build/compile_commands.json" "$src" "${tus[@]}" <<'PY'
import json, sys
db, src, wanted = sys.argv[1], sys.argv[2], set(sys.argv[3:])
for e in json.load(open(db)):
    f = e["file"]
    rel = f[len(src) + 1:] if f.startswith(src + "/") else None
    if rel in wanted and "torch/csrc/api/include" not in e.get("command", " ".join(e.get("arguments", []))):
        print(rel)
PY
)
    jobs=$(nproc)
    failed=0
    printf '%s\n' "${tus[@]}" | xargs -P "$jobs" -I{} sh -c \
      'out=$(clang-tidy -p "$0" --quiet "{}" 2>&1) || { echo "$out" | grep -E "(error|warning):" ; echo "clang-tidy failed: {}"; exit 1; }' "$build" ||
      failed=1
    ((failed == 0)) || exit 1
    echo "clang-tidy: ${#tus[@]} translation units clean"
    ;;
  *) echo "usage: $0 format SRC | tidy SRC BUILD" >&2; exit 2 ;;
esac
