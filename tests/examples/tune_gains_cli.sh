#!/usr/bin/env bash
# tune_gains end to end: bad input (exit 2, no database), a tuning on 2 threads and on 1 giving
# the same evaluations and gains file byte for byte (and on 2 MPI ranks), a tuning killed with SIGKILL and resumed
# (nothing run twice, nothing lost, the same gains as the uninterrupted one), another tuning
# refused on the same database, the outputs (gains, evaluations, figure, validation), and loop
# bounds (the best's loop reported; a bound nobody meets: none feasible, the margin named).
set -u
bin=$1
scratch=$(mktemp -d)
trap 'kill -9 "${pid:-}" 2>/dev/null; rm -rf "$scratch"' EXIT
. "$(dirname "$0")/wait_for_rows.sh"
fail() { echo "FAIL: $*"; exit 1; }
command -v sqlite3 >/dev/null || fail "sqlite3 is not installed (scripts/setup.sh installs it)"

# Gains that track under the chain around the two tuned (CONTROL.md's diverge there).
tuning="$scratch/tuning.yaml"
cat >"$tuning" <<'YAML'
variants: [AF_DSC]
scenarios: [sine]
samples_per_cell: 2
seed: 3
plant: analytic
sensors: realistic
database: unused.sqlite
controller: {tau3: [0.0011, 0.0011], eta_w2: [50, 50], laws: {rho3: {gain: [2841, 2841]}}}
uncertainty:
  link_mass: {uniform_percent: 10}
parameters:
  - {name: controller.tau2, lower: 0.001, upper: 0.01, log: true}
  - {name: controller.k1, lower: 100, upper: 1000, log: true}
global: {algorithm: direct_l, evaluations: 4}
local: {algorithm: cobyla, evaluations: 3}
validate: {scenarios: [circle]}
YAML

expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1; shift
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2 ($err)"
  printf '%s\n' "$err" | grep -q -- "$pattern" || fail "$*: '$err' does not name '$pattern'"
}
expect_error "--jobs -1: must be >= 0" "$tuning" --jobs -1 --db "$scratch/a.sqlite" --out "$scratch/a"
expect_error "--validate -1: must be >= 0" "$tuning" --validate -1 --db "$scratch/b.sqlite" --out "$scratch/b"
expect_error "--validate 1000000000000: 1e+12 runs are more than this machine can hold" "$tuning" \
  --validate 1000000000000 --db "$scratch/b.sqlite" --out "$scratch/b"
expect_error "cannot open tuning file" "$scratch/missing.yaml" --db "$scratch/c.sqlite" --out "$scratch/c"
sed 's/upper: 0.01, log/upper: 0.0001, log/' "$tuning" >"$scratch/reversed.yaml"
expect_error "reversed.yaml:12: key 'parameters\[0\]': tuning parameter 'controller.tau2': lower 0.001 must be below upper 1e-04" \
  "$scratch/reversed.yaml" --db "$scratch/d.sqlite" --out "$scratch/d"
sed 's/controller.k1/controller.kone/' "$tuning" >"$scratch/unknown.yaml"
expect_error "unknown.yaml:13: key 'parameters\[1\].name': no number field 'controller.kone'" \
  "$scratch/unknown.yaml" --db "$scratch/e.sqlite" --out "$scratch/e"
for f in a b c d e; do
  [ ! -e "$scratch/$f.sqlite" ] && [ ! -e "$scratch/$f" ] || fail "something was written for bad input ($f)"
done

evaluations() { sqlite3 "$1" "SELECT count(*) FROM evaluations"; }
# Every evaluation and run, all columns but the wall times, in one text (REALs as %.17g).
dump() {
  sqlite3 "$1" "SELECT variant, evaluation, stage, printf('%.17g %.17g', \"controller.tau2\", \"controller.k1\"),
                       printf('%.17g', objective), printf('%.17g', \"constraint\"), feasible, note
                FROM evaluations ORDER BY variant, evaluation;
                SELECT variant, evaluation, scenario, sample_index, seed, printf('%.17g %.17g %.17g', rms_q1_rad,
                       rms_q2_rad, max_abs_error_rad), diverged, reason FROM runs ORDER BY 1, 2, 3, 4;"
}

# Uninterrupted, on 2 threads, with a validation.
"$bin" "$tuning" --jobs 2 --db "$scratch/two.sqlite" --out "$scratch/two" --validate 3 >"$scratch/two.txt" 2>&1 \
  || fail "the tuning exited $? ($(tail -3 "$scratch/two.txt"))"
total=$(evaluations "$scratch/two.sqlite")  # the budget, less a local start answered from the records
[ "$total" -ge 5 ] && [ "$total" -le 7 ] || fail "expected 5 to 7 evaluations, found $total"
gains="$scratch/two/realistic_AF_DSC.yaml"
[ -s "$gains" ] || fail "no gains file"
grep -q "^  tau2: \[" "$gains" && grep -q "^  k1: \[" "$gains" || fail "the gains file lacks the tuned fields: $(cat "$gains")"
[ -s "$scratch/two/AF_DSC_evaluations.csv" ] && [ -s "$scratch/two/AF_DSC_best_runs.csv" ] || fail "no evaluations or best runs CSV"
[ "$(wc -l <"$scratch/two/AF_DSC_validation.csv")" -eq 4 ] || fail "expected 3 validation runs"
grep -q "Validation on 3 fresh plants" "$scratch/two/summary.md" || fail "no validation in the summary"
# k of N with the Clopper-Pearson bound at 99 %: with 0 of 3, 1 - 0.01^(1/3) = 78.5 %.
grep -Eq "^\| circle \| 3 \| [0-3] \| [0-9.]+ % observed, < [0-9.]+ % with 99 % confidence \|" "$scratch/two/summary.md" ||
  fail "the validation row lacks k of N and its bound: $(grep '| circle |' "$scratch/two/summary.md")"
if command -v gnuplot >/dev/null; then
  [ -s "$scratch/two/AF_DSC_convergence.png" ] || fail "no convergence figure"
fi

# Another tuning on that database is refused, naming what differs; the database is left as it is.
sed 's/evaluations: 3/evaluations: 5/' "$tuning" >"$scratch/other.yaml"
expect_error "holds another tuning's evaluations; it differs in:" "$scratch/other.yaml" --db "$scratch/two.sqlite" --out "$scratch/other"
[ "$(evaluations "$scratch/two.sqlite")" -eq "$total" ] || fail "the refused tuning changed the database"

# The sanitizer stage stops here (BLOCKSIM_CLI_SCOPE=inputs): what follows are longer runs of
# code the lines above took already; the release stage runs every line (docs/testing.md).
[ "${BLOCKSIM_CLI_SCOPE:-all}" = inputs ] && { echo "tune_gains cli: input handling checked (scope: inputs)"; exit 0; }

# On 1 thread: the same search, number for number, and the same gains file byte for byte.
"$bin" "$tuning" --jobs 1 --db "$scratch/one.sqlite" --out "$scratch/one" >/dev/null 2>&1 || fail "the 1-thread tuning failed"
[ "$(dump "$scratch/one.sqlite")" = "$(dump "$scratch/two.sqlite")" ] || fail "1 and 2 threads stored different evaluations"
cmp -s "$gains" "$scratch/one/realistic_AF_DSC.yaml" || fail "1 and 2 threads wrote different gains"

# On 2 MPI ranks (rank 0 with 1 thread, rank 1): the same evaluations, validation and gains; a
# rank that cannot start stops them all.
. "$(dirname "$0")/mpi.sh"
if have_mpi "$bin"; then
  mpirun2 "$bin" "$tuning" --db "$scratch/mpi.sqlite" --out "$scratch/mpi" --validate 3 \
    >"$scratch/mpi.txt" 2>&1 || fail "mpirun -n 2 failed: $(tail -5 "$scratch/mpi.txt")"
  grep -q "^2 ranks" "$scratch/mpi.txt" || fail "the MPI tuning did not use 2 ranks: $(cat "$scratch/mpi.txt")"
  [ "$(dump "$scratch/mpi.sqlite")" = "$(dump "$scratch/two.sqlite")" ] || fail "2 MPI ranks stored other evaluations than threads"
  validation() {
    sqlite3 "$1" "SELECT variant, scenario, sample_index, seed, printf('%.17g %.17g %.17g', rms_q1_rad, rms_q2_rad,
                  max_abs_error_rad), diverged, reason FROM validation ORDER BY 1, 2, 3"
  }
  [ "$(validation "$scratch/mpi.sqlite")" = "$(validation "$scratch/two.sqlite")" ] || fail "2 MPI ranks validated otherwise"
  cmp -s "$gains" "$scratch/mpi/realistic_AF_DSC.yaml" || fail "2 MPI ranks wrote other gains"
  expect_lone_rank_failure "$bin" "$tuning" "$scratch" "cannot open tuning file"
  [ "$(evaluations "$scratch/alone.sqlite")" -eq 0 ] || fail "a tuning that could not start ran"
  echo "mpi: 2 ranks agree with threads; a rank that cannot start stops them all"
else
  echo "mpi: skipped (no mpirun or built without MPI)"
fi

# Killed with SIGKILL after 3 evaluations, then resumed.
"$bin" "$tuning" --jobs 2 --db "$scratch/killed.sqlite" --out "$scratch/killed" >/dev/null 2>&1 &
pid=$!
wait_for_rows "$scratch/killed.sqlite" evaluations 3
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
stored=$(evaluations "$scratch/killed.sqlite")
[ "$stored" -ge 3 ] && [ "$stored" -lt "$total" ] || fail "the kill came at $stored evaluations (expected 3 to $((total - 1)))"
[ "$(sqlite3 "$scratch/killed.sqlite" "PRAGMA integrity_check")" = ok ] || fail "the killed database is corrupt"
"$bin" "$tuning" --jobs 2 --db "$scratch/killed.sqlite" --out "$scratch/killed" >"$scratch/resumed.txt" 2>&1 \
  || fail "the resumed tuning exited $? ($(tail -3 "$scratch/resumed.txt"))"
grep -q "$stored read back" "$scratch/resumed.txt" || fail "the resumed tuning did not read back the $stored stored: $(cat "$scratch/resumed.txt")"
[ "$(dump "$scratch/killed.sqlite")" = "$(dump "$scratch/one.sqlite")" ] || fail "the resumed tuning differs from the uninterrupted one"
[ "$(sqlite3 "$scratch/killed.sqlite" "SELECT count(*) FROM (SELECT DISTINCT variant, evaluation FROM evaluations)")" -eq "$total" ] \
  || fail "an evaluation was stored twice or lost"

# Ctrl-C (SIGINT) after an evaluation: exit 130 and one line saying what was stored, where, and
# that the same command resumes; it does.
"$bin" "$tuning" --jobs 2 --db "$scratch/int.sqlite" --out "$scratch/int" >/dev/null 2>"$scratch/int.txt" &
pid=$!
wait_for_rows "$scratch/int.sqlite" evaluations 1
kill -INT "$pid" 2>/dev/null; wait "$pid"; rc=$?
[ "$rc" -eq 130 ] || fail "Ctrl-C exited $rc, expected 130"
line=$(grep "interrupted" "$scratch/int.txt") || fail "Ctrl-C said nothing: $(tail -2 "$scratch/int.txt")"
said=$(printf '%s\n' "$line" | sed -n 's/^tune_gains: interrupted after storing \([0-9]*\) evaluations in .*int.sqlite in this run; the same command resumes from there$/\1/p')
stored=$(evaluations "$scratch/int.sqlite")
[ -n "$said" ] && [ "$said" -le "$stored" ] || fail "'$line' (stored: $stored)"
"$bin" "$tuning" --jobs 2 --db "$scratch/int.sqlite" --out "$scratch/int" >/dev/null 2>&1 || fail "the resumed tuning exited $?"
[ "$(dump "$scratch/int.sqlite")" = "$(dump "$scratch/one.sqlite")" ] || fail "the tuning resumed after Ctrl-C differs"
cmp -s "$gains" "$scratch/killed/realistic_AF_DSC.yaml" || fail "the resumed tuning wrote other gains"

# Loop bounds (2 evaluations: each loop analysis costs about an evaluation's runs): the best
# candidate's loop in the summary, every evaluation's loop stored, and all of it read back, not
# run, by a second run; a bound no candidate meets leaves none feasible (exit 1), the summary
# naming the margin.
sed 's/^local: .*/local: {algorithm: cobyla, evaluations: 0}/; s/evaluations: 4/evaluations: 2/' "$tuning" >"$scratch/loop.yaml"
echo "loop: {min_disk_margin: 0.01, scenarios: [sine]}" >>"$scratch/loop.yaml"
"$bin" "$scratch/loop.yaml" --jobs 2 --db "$scratch/loop.sqlite" --out "$scratch/loop" >"$scratch/loop.txt" 2>&1 \
  || fail "the loop-bounded tuning exited $? ($(tail -3 "$scratch/loop.txt"))"
grep -q "Its loop on the nominal plant at t = 0 s" "$scratch/loop/summary.md" || fail "no loop table: $(cat "$scratch/loop/summary.md")"
[ "$(sqlite3 "$scratch/loop.sqlite" "SELECT count(*) FROM loops WHERE error = '' AND disk_margin > 0")" -eq \
  "$(evaluations "$scratch/loop.sqlite")" ] || fail "not every evaluation's loop was stored"
cp "$scratch/loop/summary.md" "$scratch/loop_first.md"
stored_loops() { sqlite3 "$1" "SELECT * FROM evaluations; SELECT * FROM loops"; }  # wall times too
before=$(stored_loops "$scratch/loop.sqlite")
"$bin" "$scratch/loop.yaml" --jobs 2 --db "$scratch/loop.sqlite" --out "$scratch/loop" >"$scratch/loop2.txt" 2>&1 \
  || fail "the replayed loop-bounded tuning exited $? ($(tail -3 "$scratch/loop2.txt"))"
[ "$(stored_loops "$scratch/loop.sqlite")" = "$before" ] || fail "the replayed loop-bounded tuning changed its database"
cmp -s "$scratch/loop/summary.md" "$scratch/loop_first.md" || fail "the replayed loop-bounded tuning reports otherwise"
sed 's/min_disk_margin: 0.01/min_disk_margin: 50/; s/evaluations: 2/evaluations: 1/' "$scratch/loop.yaml" >"$scratch/unmet.yaml"
"$bin" "$scratch/unmet.yaml" --jobs 2 --db "$scratch/unmet.sqlite" --out "$scratch/unmet" >"$scratch/unmet.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "a tuning with an unmet loop bound exited $rc, expected 1"
grep -q "none feasible.*sine loop: disk margin .* < 50" "$scratch/unmet/summary.md" || fail "the unmet bound is not named: $(cat "$scratch/unmet/summary.md")"

echo "tune_gains CLI: all checks passed"
