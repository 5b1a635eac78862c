#!/usr/bin/env bash
# robustness_study end to end: bad input (exit 2, nothing written), a threaded study, a study
# killed with SIGKILL and resumed (nothing lost, the database intact and equal to an
# uninterrupted run's), another study refused on the same database, 2 MPI ranks giving the
# same database, number for number, as threads, and the 3-joint arm's shipped study.
set -u
bin=$1
scratch=$(mktemp -d)
trap 'kill -9 "${pid:-}" 2>/dev/null; rm -rf "$scratch"' EXIT
. "$(dirname "$0")/wait_for_rows.sh"
fail() { echo "FAIL: $*"; exit 1; }
command -v sqlite3 >/dev/null || fail "sqlite3 is not installed (scripts/setup.sh installs it)"

study="$scratch/study.yaml"
cat >"$study" <<'YAML'
scenarios: [circle]
variants: [AF_DSMC, AF_DSMC_DF]
samples_per_cell: 6
seed: 5
plant: analytic
integrator: {scheme: rk45, rtol: 1.0e-6, atol: 1.0e-12}
database: unused.sqlite
uncertainty:
  friction_sigma0: {uniform_percent: 20}
  motor_resistance: {normal_percent: 5, truncate_percent: 15}
YAML

expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1; shift
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2 ($err)"
  printf '%s\n' "$err" | grep -q -- "$pattern" || fail "$*: '$err' does not name '$pattern'"
}
expect_error "--samples 0: must be >= 1" "$study" --samples 0 --db "$scratch/a.sqlite" --out "$scratch/a"
expect_error "cannot open database '/nonexistent/x.sqlite'" "$study" --db /nonexistent/x.sqlite --out "$scratch/b"
expect_error "cannot open study file" "$scratch/missing.yaml" --db "$scratch/c.sqlite" --out "$scratch/c"
sed 's/samples_per_cell: 6/samples_per_cel: 6/' "$study" >"$scratch/typo.yaml"
expect_error "typo.yaml:3: key 'samples_per_cel': unknown key" "$scratch/typo.yaml" --db "$scratch/d.sqlite" --out "$scratch/d"
sed 's/uniform_percent: 20/uniform_percent: 120/' "$study" >"$scratch/negative.yaml"
expect_error "friction_sigma0_1: uniform_percent 120 around 5400 can reach -1080" "$scratch/negative.yaml" --db "$scratch/e.sqlite" --out "$scratch/e"
touch "$scratch/afile"  # an output folder below a file cannot be made, even as root
expect_error "cannot create the output folder '$scratch/afile/f'" "$study" --db "$scratch/f.sqlite" --out "$scratch/afile/f"
for f in a b c d e f; do
  [ ! -e "$scratch/$f.sqlite" ] && [ ! -e "$scratch/$f" ] || fail "something was written for bad input ($f)"
done

# The samples of two databases, every column but the wall time, compared inside SQLite (REALs
# compare as the doubles they are): prints the number of rows that differ or are missing.
differing() {
  local cols where
  cols=$(sqlite3 "$1" "SELECT name FROM pragma_table_info('samples') WHERE name != 'wall_s'")
  where=$(for c in $cols; do printf ' OR a."%s" IS NOT b."%s"' "$c" "$c"; done)
  sqlite3 "$1" "ATTACH '$2' AS other;
    SELECT (SELECT count(*) FROM samples a LEFT JOIN other.samples b USING (cell, sample_index)
            WHERE b.cell IS NULL $where)
         + (SELECT count(*) FROM other.samples b LEFT JOIN samples a USING (cell, sample_index)
            WHERE a.cell IS NULL);"
}

# A threaded study: 2 cells × 6 samples, the summary and the box plots.
"$bin" "$study" --db "$scratch/threads.sqlite" --out "$scratch/threads" --jobs 2 \
  >"$scratch/threads.out" 2>"$scratch/threads.err" || fail "threaded study failed: $(cat "$scratch/threads.err")"
[ "$(sqlite3 "$scratch/threads.sqlite" 'SELECT count(*) FROM samples')" -eq 12 ] || fail "expected 12 samples"
[ "$(sqlite3 "$scratch/threads.sqlite" "SELECT count(DISTINCT seed) FROM samples")" -eq 6 ] \
  || fail "sample i of each cell should share its seed (6 seeds)"
[ "$(sqlite3 "$scratch/threads.sqlite" "SELECT count(*) FROM samples WHERE friction_sigma0_1 < 4320 OR friction_sigma0_1 > 6480")" -eq 0 ] \
  || fail "a sampled sigma0 left its ±20 % band"
[ "$(wc -l <"$scratch/threads/summary.csv")" -eq 3 ] || fail "summary.csv: header and 2 cells"
grep -q "circle/AF_DSMC_DF | 6 |" "$scratch/threads.out" || fail "no summary row for circle/AF_DSMC_DF"
grep -q "samples/s" "$scratch/threads.err" || fail "no progress line"
if command -v gnuplot >/dev/null; then
  [ -s "$scratch/threads/rms_boxplots.png" ] || fail "no box plots"
fi
# Run again: nothing left to do, nothing changes.
"$bin" "$study" --db "$scratch/threads.sqlite" --out "$scratch/threads" >/dev/null 2>"$scratch/again.err" || fail "rerun failed"
grep -q "12 already in" "$scratch/again.err" || fail "the rerun did not see the 12 finished samples: $(cat "$scratch/again.err")"

# Another program's SQLite file is refused before anything is written to it.
sqlite3 "$scratch/theirs.sqlite" 'CREATE TABLE samples (x INTEGER); INSERT INTO samples VALUES (42);'
sum=$(md5sum <"$scratch/theirs.sqlite")
expect_error "theirs.sqlite' is not a blocksim study database" "$study" --db "$scratch/theirs.sqlite" --out "$scratch/g"
[ "$(md5sum <"$scratch/theirs.sqlite")" = "$sum" ] && [ ! -e "$scratch/theirs.sqlite-wal" ] || fail "another program's database was changed"

# A sample count the machine cannot list is refused by its limit, before a database exists.
expect_error "more than this machine can list: at most" "$study" --samples 1000000000000 \
  --db "$scratch/huge.sqlite" --out "$scratch/huge"
[ ! -e "$scratch/huge.sqlite" ] && [ ! -e "$scratch/huge" ] || fail "a refused study left files behind"

# Another study on the same database is refused, saying what differs.
sed 's/seed: 5/seed: 6/' "$study" >"$scratch/other.yaml"
expect_error "seed: database '5', study '6'" "$scratch/other.yaml" --db "$scratch/threads.sqlite" --out "$scratch/f"

# The sanitizer stage stops here (BLOCKSIM_CLI_SCOPE=inputs): what follows are longer runs of
# code the lines above took already; the release stage runs every line (docs/testing.md).
[ "${BLOCKSIM_CLI_SCOPE:-all}" = inputs ] && { echo "robustness_study cli: input handling checked (scope: inputs)"; exit 0; }

# SIGKILL in the middle of a longer study (16 samples per cell), then resume: nothing finished
# is lost, the file is intact, and the end result equals an uninterrupted run.
"$bin" "$study" --samples 16 --db "$scratch/whole.sqlite" --out "$scratch/whole" >/dev/null 2>&1 \
  || fail "uninterrupted 16-sample study failed"
"$bin" "$study" --samples 16 --db "$scratch/killed.sqlite" --out "$scratch/killed" >/dev/null 2>&1 &
pid=$!
wait_for_rows "$scratch/killed.sqlite" samples 4
# A second process on the database the first is writing is refused, naming the first; it
# runs nothing and stores nothing.
expect_error "killed.sqlite' is in use by process $pid (.*robustness_study" "$study" --samples 16 \
  --db "$scratch/killed.sqlite" --out "$scratch/second"
[ ! -e "$scratch/second" ] || fail "the refused second study wrote its output folder"
kill -9 "$pid"; wait "$pid" 2>/dev/null
before=$(sqlite3 "$scratch/killed.sqlite" 'SELECT count(*) FROM samples')
[ "$before" -ge 4 ] && [ "$before" -lt 32 ] || fail "the kill did not land mid-study ($before of 32 samples)"
[ "$(sqlite3 "$scratch/killed.sqlite" 'PRAGMA integrity_check')" = "ok" ] || fail "database corrupt after SIGKILL"
"$bin" "$study" --samples 16 --db "$scratch/killed.sqlite" --out "$scratch/killed" >/dev/null 2>"$scratch/resume.err" \
  || fail "resume failed: $(cat "$scratch/resume.err")"
after_kill=$(sqlite3 "$scratch/killed.sqlite" 'SELECT count(*) FROM samples')
grep -q "$before already in" "$scratch/resume.err" || fail "resume did not skip the $before finished samples"
[ "$after_kill" -eq 32 ] || fail "resumed study has $after_kill samples, expected 32"
[ "$(differing "$scratch/killed.sqlite" "$scratch/whole.sqlite")" -eq 0 ] || fail "killed and resumed study differs from the uninterrupted one"

# Ctrl-C (SIGTERM alike) mid-study: exit 130, one line saying how many samples this run stored
# where, and that the same command resumes; it does, to the uninterrupted study.
"$bin" "$study" --samples 16 --db "$scratch/int.sqlite" --out "$scratch/int" >/dev/null 2>"$scratch/int.err" &
pid=$!
wait_for_rows "$scratch/int.sqlite" samples 4
kill -INT "$pid"; wait "$pid"; rc=$?
[ "$rc" -eq 130 ] || fail "Ctrl-C exited $rc, expected 130"
stored=$(sqlite3 "$scratch/int.sqlite" 'SELECT count(*) FROM samples')
said=$(sed -n 's/^robustness_study: interrupted after storing \([0-9]*\) samples in .*int.sqlite in this run; the same command resumes from there$/\1/p' "$scratch/int.err")
[ -n "$said" ] && [ "$said" -le "$stored" ] || fail "Ctrl-C said '$(tail -1 "$scratch/int.err")' (stored: $stored)"
"$bin" "$study" --samples 16 --db "$scratch/int.sqlite" --out "$scratch/int" >/dev/null 2>&1 || fail "resume after Ctrl-C failed"
[ "$(differing "$scratch/int.sqlite" "$scratch/whole.sqlite")" -eq 0 ] || fail "the study resumed after Ctrl-C differs"

# Two MPI ranks: the same database as threads; a rank that cannot start stops them all.
. "$(dirname "$0")/mpi.sh"
if have_mpi "$bin"; then
  mpirun2 "$bin" "$study" --samples 16 --db "$scratch/mpi.sqlite" --out "$scratch/mpi" \
    >/dev/null 2>"$scratch/mpi.err" || fail "mpirun -n 2 failed: $(cat "$scratch/mpi.err")"
  grep -q "on 2 ranks" "$scratch/mpi.err" || fail "the MPI run did not use 2 ranks: $(cat "$scratch/mpi.err")"
  [ "$(differing "$scratch/mpi.sqlite" "$scratch/whole.sqlite")" -eq 0 ] || fail "2 MPI ranks differ from threads"
  expect_lone_rank_failure "$bin" "$study" "$scratch" "cannot open study file"
  echo "mpi: 2 ranks give the threaded database; a rank that cannot start stops them all"
else
  echo "mpi: skipped (no mpirun or built without MPI)"
fi
# The 3-joint arm's shipped study, run as a user runs it (from the checkout, its robot path
# relative), one sample per cell: five cells, a column per joint.
root=$(cd "$(dirname "$0")/../.." && pwd)
(cd "$root" && "$bin" studies/three_link_robustness.yaml --samples 1 --db "$scratch/robot.sqlite" \
   --out "$scratch/robot" >"$scratch/robot.out" 2>&1) || fail "the 3-joint study failed: $(cat "$scratch/robot.out")"
head -1 "$scratch/robot/summary.csv" | grep -q ",rms_q3_median_rad,rms_q3_p95_rad,rms_q3_max_rad$" \
  || fail "summary.csv has no joint 3: $(head -1 "$scratch/robot/summary.csv")"
[ "$(sqlite3 "$scratch/robot.sqlite" "SELECT count(*) FROM samples")" -eq 5 ] || fail "expected 5 samples"
[ "$(sqlite3 "$scratch/robot.sqlite" "SELECT count(link_mass_3) FROM samples WHERE typeof(rms_q3_rad) IN ('real', 'null')")" -eq 5 ] \
  || fail "the robot's columns are missing"
echo "1 passed, 0 failed"
