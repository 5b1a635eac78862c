#!/usr/bin/env bash
# The whole suite, as CI runs it: installs and builds what it needs, then
#   fresh     — the README's main command as a newcomer runs it (scripts/fresh_machine.sh): a
#               pristine Debian 12 (debootstrap minbase, made once and cached in /var/cache/blocksim),
#               a clean clone of HEAD, nothing else installed, `scripts/run.sh --plant analytic`;
#               it installs and builds exactly as the main job does, and must exit 0
#   release   — every test (unit, regression, soak, examples, install) on the Release build
#   python    — the Python package's pytest suite (tests/python) against the Release build, the
#               examples/python scripts included, and the installed package imported from
#               outside the checkout
#   sanitize  — the same tests built with AddressSanitizer + UndefinedBehaviorSanitizer and with
#               the internal asserts on (build-asan/, BLOCKSIM_ASSERTS); any report fails the run
#   thread    — ThreadSanitizer (build-tsan/) on what runs threads: the determinism tests (runs in
#               parallel threads), the Monte Carlo tests, reproduce_paper's run threads and figure
#               pipe, a small robustness study and a tuning's runs on 2 threads; any report fails
#   fuzz      — the libFuzzer targets (clang, build-fuzz/), 60 s each: the CSV reader from the
#               committed seeds in tests/fuzz/corpus, the URDF loader from models/*.urdf, the
#               study loader from studies/*.yaml; any crash fails the run
# Name stages to run only those: scripts/test.sh release, scripts/test.sh sanitize fuzz.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(fresh release python sanitize thread fuzz)
for s in "${stages[@]}"; do
  case "$s" in fresh|release|python|sanitize|thread|fuzz) ;; *) echo "error: unknown stage '$s' (valid: fresh, release, python, sanitize, thread, fuzz)" >&2; exit 2 ;; esac
done
jobs=$(nproc)

run_fresh() {
  BLOCKSIM_EXTRA_PACKAGES="debootstrap git" BLOCKSIM_SKIP_BUILD=1 source scripts/setup.sh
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

run_sanitize() {
  # No benchmarks: nothing runs them here.
  BLOCKSIM_BUILD_DIR=build-asan \
  BLOCKSIM_CMAKE_ARGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DBLOCKSIM_SANITIZE=address,undefined -DBLOCKSIM_ASSERTS=ON -DBLOCKSIM_BUILD_BENCH=OFF" \
    source scripts/setup.sh
  # The install test builds an uninstrumented outside project: it stays in the release stage.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE install
}

run_thread() {
  BLOCKSIM_SKIP_BUILD=1 source scripts/setup.sh
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBLOCKSIM_SANITIZE=thread \
    -DBLOCKSIM_BUILD_BENCH=OFF >/dev/null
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
  BLOCKSIM_EXTRA_PACKAGES="clang libclang-rt-14-dev" BLOCKSIM_SKIP_BUILD=1 source scripts/setup.sh
  CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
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
    (cd build-fuzz && exec "./${target}_fuzzer" -max_total_time=60 -print_final_stats=1 "$corpus" \
       >"${target}_fuzzer.log" 2>&1) &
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

suite_start=$SECONDS
for s in "${stages[@]}"; do
  echo "=== stage: $s" >&2
  stage_start=$SECONDS
  "run_$s"
  echo "=== stage $s: $((SECONDS - stage_start)) s" >&2
done
echo "=== ${#stages[@]} stages in $((SECONDS - suite_start)) s" >&2
