#!/usr/bin/env bash
# loop_analysis from the command line: a report with its files and figures data, a sweep with
# its CSV, and misuse refused with exit code 2 before anything runs.
#   loop_analysis_cli.sh LOOP_ANALYSIS
set -u
bin=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect_2() {  # ARGS... and a word the one line must name
  local word=$1; shift
  err=$("$bin" "$@" --out "$out/bad" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2 ($err)"
  printf '%s\n' "$err" | grep -q -- "$word" || fail "$*: '$err' does not name $word"
}
expect_2 "controller.kk" --sweep controller.kk=1:2:3
expect_2 "N must be" --sweep controller.k1=1:2:1
expect_2 "LOW > 0" --sweep controller.k1=0:2:log:3
expect_2 "must be > 0" --sweep controller.k1=-1:2:3
expect_2 "whole number" --sweep sensors.adc_bits=10:11:3
expect_2 "AF_XYZ" --variant AF_XYZ
expect_2 "circle_x" --scenario circle_x
expect_2 "past the end of the sine run (20 s)" --at 100  # it analysed past the run's end
expect_2 "at_s = 1e+09 s is past the end" --at 1e9    # and this ran for hours
expect_2 ">= the start" --at -100                     # exit 1 after creating its folder
[ ! -e "$out/bad" ] || fail "a refused command wrote $out/bad"

report=$("$bin" --variant AF_DSC --plant analytic --at 0.5 --out "$out/one" 2>&1) || fail "a report exited $?: $report"
for line in "spectral radius" "stable" "least stable modes" "joint  GM" "MIMO disk" "one more sample of delay"; do
  printf '%s\n' "$report" | grep -q "$line" || fail "the report has no '$line': $report"
done
for f in multipliers.csv loop_bode.csv loop_nyquist.csv bode.gp nyquist.gp; do
  [ -s "$out/one/$f" ] || fail "no $f"
done
head -1 "$out/one/loop_bode.csv" | grep -q "omega_rad_s,L1_db,L1_phase_deg,L2_db,L2_phase_deg" || fail "loop_bode.csv header"

# The sanitizer stage stops here (BLOCKSIM_CLI_SCOPE=inputs): what follows are longer runs of
# code the lines above took already; the release stage runs every line (docs/testing.md).
[ "${BLOCKSIM_CLI_SCOPE:-all}" = inputs ] && { echo "loop_analysis cli: input handling checked (scope: inputs)"; exit 0; }

"$bin" --variant AF_DSC --plant analytic --at 0.5 --sweep controller.k1=100:400:3 --out "$out/sweep" >/dev/null 2>&1 ||
  fail "a sweep exited $?"
[ "$(wc -l < "$out/sweep/sweep.csv")" -eq 4 ] || fail "sweep.csv: expected a header and 3 rows"
head -1 "$out/sweep/sweep.csv" | grep -q "^controller.k1,spectral_radius,stable" || fail "sweep.csv header"

# A run that stops before the time asked for: exit 1 with the reason.
err=$("$bin" --variant AF_DSMC_DF --plant analytic --table2-literal --at 5 --out "$out/late" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 1 ] || fail "a diverging run exited $rc, expected 1 ($err)"
printf '%s\n' "$err" | grep -q -e "stopped" -e "diverged" || fail "'$err' does not say the run stopped"
echo "loop_analysis cli: ok"
