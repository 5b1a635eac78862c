#!/usr/bin/env bash
# The whole suite, as CI runs it: installs and builds what it needs, then
#   fresh     — the README's main command as a newcomer runs it (scripts/fresh_machine.sh): a
#               pristine Debian 12 (debootstrap minbase, made once and cached in /var/cache/blocksim),
#               a clean clone of HEAD, nothing else installed, `scripts/run.sh --plant analytic`;
#               it installs and builds exactly as the main job does, and must exit 0
#   release   — every test (unit, regression, paths, soak, examples, install) on the Release build
#   python    — the Python package's pytest suite (tests/python) against the Release build, the
#               examples/python scripts included, and the installed package imported from
#               outside the checkout
#   sanitize  — AddressSanitizer + UndefinedBehaviorSanitizer with the internal asserts on
#               (build-asan/, BLOCKSIM_ASSERTS): every unit test, the paper's code paths once
#               (paper_paths, not the 35 full runs of paper_regression), the programs' input
#               handling (the CLI tests up to their long runs); any report fails the run
#   thread    — ThreadSanitizer (build-tsan/) on what runs threads: the determinism tests (runs in
#               parallel threads), the Monte Carlo tests, reproduce_paper's run threads and figure
#               pipe, a small robustness study and a tuning's runs on 2 threads; any report fails
#   fuzz      — the libFuzzer targets (clang, build-fuzz/), 60 s each: the CSV reader from the
#               committed seeds in tests/fuzz/corpus, the URDF loader from models/*.urdf, the
#               study loader from studies/*.yaml; any crash fails the run
# Name stages to run only those: scripts/test.sh release, scripts/test.sh sanitize fuzz.
# Every stage's packages are installed first, in one apt transaction; then the fresh stage runs
# beside the release stage (it mostly unpacks packages in its chroot) and the fuzzers beside
# the thread stage (they fuzz for a fixed time). Compilations go through ccache where it is
# installed (scripts/setup.sh); the suite prints the cache's hit rate.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
all_stages=(fresh release python sanitize thread fuzz)
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=("${all_stages[@]}")
for s in "${stages[@]}"; do
  case "$s" in fresh|release|python|sanitize|thread|fuzz) ;; *) echo "error: unknown stage '$s' (valid: ${all_stages[*]})" >&2; exit 2 ;; esac
done
jobs=$(nproc)
wants() { [[ " ${stages[*]} " == *" $1 "* ]]; }

run_fresh() {
  bash scripts/fresh_machine.sh scripts/run.sh --plant analytic --out /tmp/blocksim-out >/dev/null
  echo "fresh: 1 passed, 0 failed"
}

run_release() {
  BLOCKSIM_BUILD_DIR=build source scripts/setup.sh
  ctest --test-dir build --output-on-failure -j "$jobs"
}

run_python() {
  BLOCKSIM_BUILD_DIR=build source scripts/setup.sh  # up to date after the release stage: no rebuild
  BLOCKSIM_BUILD_DIR=build /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
  # The installed copy, from a folder with no checkout in sight.
  (cd "$(mktemp -d)" && env -u PYTHONPATH /usr/bin/python3 -c \
    "import blocksim, numpy; assert '/build/' not in blocksim.__file__; print('python: installed', blocksim.__file__)")
}

# The long physics tests of the unit suites: each repeats, several times over, code that a shorter
# test takes once under the sanitizers (docs/testing.md); the release stage runs them.
sanitize_skips='PaperLoop\.EveryVariantIsStableOnTheSineAsItsRunIs|PaperLoop\.Table2ReadLiterallyIsUnstableAtTheStartAsItsRunDiverges'
sanitize_skips+='|Tuning\.AnalysesTheCandidatesLoopOnTheNominalPlant|RobotTracking\.PaperArmFromUrdfReproducesThePaperRuns'

run_sanitize() {
  # -O1: a quarter less compile time than -O2, and the tests here are short. No benchmarks.
  BLOCKSIM_BUILD_DIR=build-asan \
  BLOCKSIM_CMAKE_ARGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DBLOCKSIM_SANITIZE=address,undefined -DBLOCKSIM_ASSERTS=ON -DBLOCKSIM_BUILD_BENCH=OFF" \
    source scripts/setup.sh
  # The bindings, instrumented, under Debian's uninstrumented python3: the sanitizer runtimes
  # preloaded; leaks not checked (the interpreter keeps its own to the end). Not the notebooks:
  # a loop analysis in a kernel of its own, 2 minutes here, no binding the tests do not call.
  # pytest is one process: it runs beside ctest's two.
  LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)" \
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  BLOCKSIM_BUILD_DIR=build-asan /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python \
    --ignore=tests/python/test_notebooks.py >build-logs/sanitize-pytest.log 2>&1 &
  local pytest_pid=$! ctest_rc=0 pytest_rc=0
  # The install test builds an uninstrumented outside project; the full paper regression and the
  # soak are long runs of the code paper_paths takes once: all three stay in the release stage.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 BLOCKSIM_CLI_SCOPE=inputs \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE '^(install|regression|soak)$' \
      -E "$sanitize_skips" || ctest_rc=$?
  wait "$pytest_pid" || pytest_rc=$?
  echo "sanitize: pytest on the instrumented bindings:"
  cat build-logs/sanitize-pytest.log
  [ "$ctest_rc" -eq 0 ] && [ "$pytest_rc" -eq 0 ]
}

run_thread() {
  # -O1, as the sanitize stage: a quarter less compile time.
  cmake -S . -B build-tsan -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DBLOCKSIM_SANITIZE=thread -DBLOCKSIM_BUILD_BENCH=OFF >/dev/null
  cmake --build build-tsan -j "$jobs" --target diagrams_tests framework_tests reproduce_paper robustness_study
  local out
  out=$(mktemp -d)
  export TSAN_OPTIONS=halt_on_error=1
  build-tsan/tests/diagrams_tests --gtest_filter='Determinism.*:Tuning.ACandidatesRunsAreTheSameOnOneAndTwoThreads'
  build-tsan/tests/framework_tests --gtest_filter='MonteCarlo.*'
  build-tsan/examples/reproduce_paper --only sine --plant analytic --integrator rk45 --out "$out" >/dev/null
  sed -e 's/samples_per_cell: 200/samples_per_cell: 2/' -e 's/scenarios: .*/scenarios: [circle]/' \
    -e 's/rk4, step_s: 1.0e-4/rk45, rtol: 1.0e-6, atol: 1.0e-12/' studies/robustness.yaml >"$out/study.yaml"
  build-tsan/examples/robustness_study "$out/study.yaml" --db "$out/study.sqlite" --out "$out/study" --jobs 2 >/dev/null
  rm -rf "$out"
  unset TSAN_OPTIONS
  echo "thread: 4 passed, 0 failed"
}

run_fuzz() {
  # The library at -O1, as the fuzz targets themselves (tests/fuzz/CMakeLists.txt).
  CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 >/dev/null
  cmake --build build-fuzz -j "$jobs"
  # The three targets fuzz side by side, 60 s each; each prints its final stats when it ends.
  local target seeds corpus failed=0
  local -A pids corpora
  for target in csv urdf study; do
    case "$target" in
      csv) seeds=(tests/fuzz/corpus/*) ;; urdf) seeds=(models/*.urdf) ;; study) seeds=(studies/*.yaml) ;;
    esac
    corpus=$(mktemp -d)
    cp "${seeds[@]}" "$corpus"/
    corpora[$target]=$corpus
    # New inputs go to the scratch copy; seeds stay as committed. Crash artifacts land in build-fuzz/.
    # -timeout=10: one input that runs longer fails the stage with the input saved (libFuzzer's
    # default is 1200 s: a hang in yaml-cpp's LoadAll once held CI for an hour); the outer
    # timeout is the stage's guard should the fuzzer itself not stop.
    (cd build-fuzz && exec timeout 300 "./${target}_fuzzer" -max_total_time=60 -timeout=10 -print_final_stats=1 \
       "$corpus" >"${target}_fuzzer.log" 2>&1) &
    pids[$target]=$!
  done
  for target in csv urdf study; do
    if wait "${pids[$target]}"; then
      echo "fuzz: ${target}_fuzzer: $(grep -E 'stat::number_of_executed_units|Done [0-9]+ runs' "build-fuzz/${target}_fuzzer.log" | tail -n 1)"
    else
      echo "fuzz: ${target}_fuzzer FAILED:" >&2
      tail -n 40 "build-fuzz/${target}_fuzzer.log" >&2
      failed=$((failed + 1))
    fi
    rm -rf "${corpora[$target]}"
  done
  echo "fuzz: $((3 - failed)) passed, $failed failed"
  [ "$failed" -eq 0 ]
}

# Every stage's packages, in one transaction before any stage starts (two stages side by side
# must not both run apt). ccache for the suite only: the main job's fresh machine has no cache.
extra="ccache"
wants fresh && extra+=" debootstrap git"
wants fuzz && extra+=" clang libclang-rt-14-dev"
BLOCKSIM_EXTRA_PACKAGES="$extra" BLOCKSIM_SKIP_BUILD=1 source scripts/setup.sh  # sets launcher

cache_counts() {  # hits misses, from ccache's counters; "0 0" without ccache
  if [ -n "${BLOCKSIM_CCACHE_DIR:-}" ]; then
    ccache -d "$BLOCKSIM_CCACHE_DIR" --print-stats | awk '
      $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" { hits += $2 }
      $1 == "cache_miss" { misses += $2 } END { print hits + 0, misses + 0 }'
  else
    echo 0 0
  fi
}

# A stage in the foreground prints as it goes (a failure stops the suite); one in the background
# writes build-logs/STAGE.log, printed when it is waited for, which is always, even after a
# failure. Each prints its time.
mkdir -p build-logs
declare -A bg_pid bg_start
run_stage() {
  echo "=== stage: $1" >&2
  local start=$SECONDS
  "run_$1"
  echo "=== stage $1: $((SECONDS - start)) s" >&2
}
start_in_background() {
  echo "=== stage: $1 (in the background: build-logs/$1.log)" >&2
  bg_start[$1]=$SECONDS
  ( "run_$1" ) >"build-logs/$1.log" 2>&1 &
  bg_pid[$1]=$!
}
finish_background() {
  local rc=0
  wait "${bg_pid[$1]}" || rc=$?
  unset "bg_pid[$1]"
  cat "build-logs/$1.log"
  echo "=== stage $1: $((SECONDS - bg_start[$1])) s$([ "$rc" -eq 0 ] || echo ", FAILED (exit $rc)")" >&2
  return "$rc"
}
finish_all_background() {
  local s
  for s in "${!bg_pid[@]}"; do finish_background "$s" || true; done
}
trap finish_all_background EXIT

# pair BACKGROUND FOREGROUND: the first beside the second where both are asked for, else
# whichever is asked for, alone.
pair() {
  if wants "$1" && wants "$2"; then
    start_in_background "$1"
    run_stage "$2"
    finish_background "$1"
  else
    ! wants "$1" || run_stage "$1"
    ! wants "$2" || run_stage "$2"
  fi
}

suite_start=$SECONDS
read -r hits_before misses_before < <(cache_counts)
pair fresh release     # the fresh stage mostly unpacks packages in its chroot
pair python sanitize   # the python stage is one process, beside the sanitize stage's build
pair fuzz thread       # the fuzzers fuzz for a fixed time
read -r hits_after misses_after < <(cache_counts)
hits=$((hits_after - hits_before)) misses=$((misses_after - misses_before))
if [ $((hits + misses)) -gt 0 ]; then
  echo "=== ccache: $hits hits, $misses misses ($((100 * hits / (hits + misses))) % hit rate) in $BLOCKSIM_CCACHE_DIR" >&2
fi
echo "=== ${#stages[@]} stages in $((SECONDS - suite_start)) s" >&2
