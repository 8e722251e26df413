#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) and runs each for the
# given number of seconds from its committed seed corpus. New inputs go to
# BUILD/fuzz-corpus/<target>; crashes to BUILD/fuzz-crashes/.
# Usage: .ci/fuzz.sh SECONDS    (PAPRSEK_FUZZ_BUILD=DIR picks the build, default build-fuzz;
#                                an existing clang ASan build gets PAPRSEK_FUZZ turned on)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: .ci/fuzz.sh SECONDS}
dir=${PAPRSEK_FUZZ_BUILD:-build-fuzz}
targets=(message_decoder scene_loader jpeg_frame grid_codec client_jpeg client_grid)

bash .ci/setup.sh
if [[ -f "$dir/CMakeCache.txt" ]]; then
  cmake -S . -B "$dir" -DPAPRSEK_FUZZ=ON >/dev/null
else
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DPAPRSEK_SANITIZE=address -DPAPRSEK_FUZZ=ON -DPAPRSEK_WERROR=ON -DPAPRSEK_BENCH=OFF >/dev/null
fi
cmake --build "$dir" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p "$dir/fuzz-crashes"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$dir/fuzz-corpus/$t"
  echo "== fuzz_$t for $seconds s"
  if ! ASAN_OPTIONS=abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$dir/tests/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$dir/fuzz-crashes/$t-" \
    "$dir/fuzz-corpus/$t" "tests/fuzz/corpus/$t" 2>"$dir/fuzz-$t.log"; then
    tail -n 60 "$dir/fuzz-$t.log"
    echo "== fuzz_$t FAILED: see $dir/fuzz-$t.log and $dir/fuzz-crashes/"
    status=1
  else
    grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$dir/fuzz-$t.log" || true
  fi
done
exit $status
