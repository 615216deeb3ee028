#!/usr/bin/env bash
# Style gates run by ctest (and so by .ci/run):
#   check_style.sh format SRC_DIR            every tracked C++ file is clang-format clean (.clang-format)
#   check_style.sh tidy SRC_DIR BUILD_DIR    every project translation unit passes clang-tidy (.clang-tidy),
#                                            except those that include libtorch: clang-tidy 14 cannot
#                                            parse libtorch 1.13's headers (clang-diagnostic-error in
#                                            ATen/core/ivalue), so they are format-checked only.
#   check_style.sh layout SRC_DIR            every file's namespace follows its folder (README, "Folder
#                                            layout"); tests/ mirrors the sources.
set -euo pipefail
mode=$1 src=$2
cd "$src"
files() {
  if git rev-parse --git-dir >/dev/null 2>&1; then
    git ls-files -- '*.cc' '*.h'
  else
    find common tasks idl transport actors render learner reward_service deploy tests bench -name '*.cc' -o -name '*.h'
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
  layout)
    mapfile -t all < <(files)
    python3 - "${all[@]}" <<'PY'
import re, sys
# Folder -> namespace (the first prefix that matches; tests/<path> is checked as <path>). The
# namespace checked is the one a file closes last ("}  // namespace flam::x", clang-tidy's form),
# so a forward declaration of another component's class is allowed.
rules = [("actors/actor/", "flam::actor"), ("actors/sim/", "flam::sim"), ("actors/tools/", "flam::tools"),
         ("actors/apps/", "flam::sim"), ("transport/status/", "flam::status"),
         ("transport/", "flam::transport"), ("deploy/monitor/", "flam::monitor"),
         ("deploy/security/", "flam::security"), ("idl/", "flam::msg"), ("common/", "flam::common"),
         ("tasks/", "flam::tasks"), ("render/", "flam::render"), ("learner/", "flam::learner"),
         ("reward_service/", "flam::reward_service"), ("bench/", "flam::bench"),
         ("system/", "flam::system_test"), ("fuzz/", "flam::fuzz")]
bad = []
for f in sys.argv[1:]:
    test = f.startswith("tests/")
    rel = f[len("tests/"):] if test else f
    want = next((ns for prefix, ns in rules if rel.startswith(prefix)), None)
    closes = re.findall(r"^\}  // namespace (flam(?:::\w+)*)\s*$", open(f).read(), re.M)
    if want is None or not closes:
        continue
    got = closes[-1]
    # Test support that several components' tests share lives in flam::testing.
    if got == want or got.startswith(want + "::") or (test and got == "flam::testing"):
        continue
    bad.append(f"{f}: namespace {got}, its folder's is {want}")
if bad:
    print("namespaces that do not follow their folders:\n" + "\n".join(bad))
    sys.exit(1)
print(f"layout: {len(sys.argv) - 1} files, every namespace follows its folder")
PY
    ;;
  *) echo "usage: $0 format SRC | tidy SRC BUILD | layout SRC" >&2; exit 2 ;;
esac
