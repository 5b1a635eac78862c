#!/usr/bin/env bash
# reproduce_paper's bad input: a one-line error naming the value, exit code 2, nothing written.
set -u
bin=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1; shift
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$*: expected one line, got: $err"
  printf '%s\n' "$err" | grep -q -- "$pattern" || fail "$*: '$err' does not name '$pattern'"
}

expect_error "unknown scenario 'square'" --only square --out "$scratch/a"
expect_error "unknown variant 'AF_PID'" --only sine,AF_PID --out "$scratch/b"
expect_error "jobs -1" --jobs -1 --out "$scratch/c"
expect_error "unknown plant 'mujoco'" --plant mujoco --out "$scratch/d"
expect_error "unknown integrator 'euler'" --integrator euler --out "$scratch/e"
expect_error "unknown sensors 'perfect'" --sensors perfect --out "$scratch/f"
expect_error "--atol: '1e309' is out of the range of doubles" --integrator rk45 --atol 1e309 --out "$scratch/g"
expect_error "rtol = 1e-300 is below 100 eps" --integrator rk45 --rtol 1e-300 --out "$scratch/h"
expect_error "--seed: '-1' must be a whole number >= 0" --seed -1 --out "$scratch/i"
touch "$scratch/file"
expect_error "cannot create output folder '$scratch/file/out'" --out "$scratch/file/out"
printf 'controller:\n  k1: [300, 300]\n  k3: [1, 1]\n' >"$scratch/typo.yaml"
expect_error "$scratch/typo.yaml:3: key 'controller.k3': unknown key (valid: period_s, c1," --params "$scratch/typo.yaml" --out "$scratch/j"
printf 'sensors:\n  adc_bits: 40\n' >"$scratch/bits.yaml"
expect_error "$scratch/bits.yaml:2: key 'sensors.adc_bits': 40, must be in \[1, 32\]" --params "$scratch/bits.yaml" --out "$scratch/k"
expect_error "cannot open '$scratch/none.yaml'" --params "$scratch/none.yaml" --out "$scratch/l"
for d in a b c d e f g h i j k l; do [ ! -e "$scratch/$d" ] || fail "--out $scratch/$d was created for a bad argument"; done

# A good run of one scenario and variant writes the files docs/paper.md lists.
"$bin" --only sine,AF_DSC --plant analytic --out "$scratch/ok" >/dev/null 2>"$scratch/progress" || fail "good run failed"
grep -q "sine" "$scratch/progress" || fail "no progress line on stderr"
for f in summary.csv report.md logs/sine_AF_DSC.csv diagrams/AF_DSMC_DF.dot; do
  [ -s "$scratch/ok/$f" ] || fail "missing $f"
done
if command -v dot >/dev/null; then  # one dot lays out all five diagrams, named VARIANT.svg
  for v in AF_DSC AF_DSMC AF_DSMC_D AF_DSMC_DF AF_DSC_DF; do
    [ -s "$scratch/ok/diagrams/$v.svg" ] || fail "missing diagrams/$v.svg"
  done
  ! ls "$scratch/ok/diagrams" | grep -q '\.dot\.svg$' || fail "dot's own output names left in diagrams/"
fi
[ "$(head -1 "$scratch/ok/summary.csv")" = "scenario,variant,rms_q1_rad,rms_q2_rad,paper_q1_rad,paper_q2_rad,wall_s,outcome,stop_time_s,stop_reason" ] \
  || fail "summary.csv header"
# The run's outcome: completed at T = 20 s, no reason.
sed -n 2p "$scratch/ok/summary.csv" | grep -Eq '^sine,AF_DSC,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,completed,20,$' \
  || fail "summary.csv row: $(sed -n 2p "$scratch/ok/summary.csv")"

# --print-params → edit → --params: the file's values are the run's, and a file that repeats the
# defaults gives the same run bit for bit; options given on the command line win over the file.
"$bin" --print-params --plant analytic >"$scratch/params.yaml" || fail "--print-params failed"
grep -q "^backend: analytic" "$scratch/params.yaml" || fail "--print-params lost --plant: $(grep backend "$scratch/params.yaml")"
"$bin" --only sine,AF_DSC --params "$scratch/params.yaml" --out "$scratch/same" >/dev/null 2>&1 || fail "run from the params file failed"
[ "$(cut -d, -f1-4 "$scratch/same/summary.csv")" = "$(cut -d, -f1-4 "$scratch/ok/summary.csv")" ] || fail "the defaults' params file changed the run"
grep -q "controller from \`$scratch/params.yaml\`" "$scratch/same/report.md" || fail "report.md does not name the params file"
sed 's/^  k1: \[300, 300\]/  k1: [150, 150]/' "$scratch/params.yaml" >"$scratch/edited.yaml"
grep -q "k1: \[150, 150\]" "$scratch/edited.yaml" || fail "the test could not edit k1"
"$bin" --print-params --params "$scratch/edited.yaml" --integrator rk45 >"$scratch/reread.yaml" || fail "--print-params of the edited file failed"
grep -q "k1: \[150, 150\]" "$scratch/reread.yaml" || fail "the edited k1 is not in force"
grep -q "scheme: rk45" "$scratch/reread.yaml" || fail "--integrator did not win over the file"
"$bin" --only sine,AF_DSC --params "$scratch/edited.yaml" --out "$scratch/edited" >/dev/null 2>&1 || fail "run from the edited file failed"
[ "$(cut -d, -f3 "$scratch/edited/summary.csv" | sed -n 2p)" != "$(cut -d, -f3 "$scratch/ok/summary.csv" | sed -n 2p)" ] \
  || fail "the edited k1 did not change the run"

# The sanitizer stage stops here (BLOCKSIM_CLI_SCOPE=inputs): what follows are longer runs of
# code the lines above took already; the release stage runs every line (docs/testing.md).
[ "${BLOCKSIM_CLI_SCOPE:-all}" = inputs ] && { echo "reproduce_paper cli: input handling checked (scope: inputs)"; exit 0; }

# The sine runs draw Figs 3-5; each figure's data holds what it plots, from t = 0.
if command -v gnuplot >/dev/null; then
  "$bin" --only sine --plant analytic --integrator rk45 --out "$scratch/sine" >/dev/null 2>&1 || fail "sine runs failed"
  for f in fig3_sine_dsc_vs_dsmc fig4_sine_compensation fig5_sine_estimates; do
    for ext in png gp csv; do [ -s "$scratch/sine/figures/$f.$ext" ] || fail "missing figures/$f.$ext"; done
  done
  data="$scratch/sine/figures/fig4_sine_compensation.csv"
  # t, then e1 and e2 of AF_DSMC, AF_DSMC_D, AF_DSMC_DF
  [ "$(head -1 "$data" | tr ',' '\n' | wc -l)" -eq 7 ] || fail "fig4 data columns: $(head -1 "$data")"
  [ "$(sed -n 2p "$data" | cut -d, -f1)" = "0" ] || fail "fig4 data does not start at t = 0: $(sed -n 2p "$data")"
fi
# With a measurement chain, each run is also run ideal and the sine AF_DSC and AF_DSMC_DF with
# each effect alone (the ablation); summary.csv keeps the tables' runs only.
# A seed above 2^32 is kept whole (it was printed through an int).
"$bin" --only sine --plant analytic --integrator rk45 --sensors encoders --seed 4294967297 --out "$scratch/chain" \
  >/dev/null 2>&1 || fail "sine runs with encoders failed"
report="$scratch/chain/report.md"
grep -q "Noise seed 4294967297;" "$report" || fail "the report does not give the seed 4294967297"
grep -q "Table 3: RMS tracking error, sine command, sensors \`encoders\`" "$report" || fail "no Table 3 for the chain"
grep -q "| ideal Link1 (rad) | ideal Link2 (rad) |" "$report" || fail "no ideal columns beside the chain's"
[ "$(grep -c '^| \(none (ideal)\|encoders\|velocity estimate\|current noise and ADC\|one sample of delay\|DAC and amplifier\|all (realistic)\) |' "$report")" -eq 7 ] \
  || fail "the ablation does not have its 7 rows"
[ "$(wc -l <"$scratch/chain/summary.csv")" -eq 6 ] || fail "summary.csv holds more than the 5 sine runs"
for f in logs/sine_AF_DSC.csv logs/ideal/sine_AF_DSMC.csv logs/delay/sine_AF_DSMC_DF.csv logs/realistic/sine_AF_DSC.csv; do
  [ -s "$scratch/chain/$f" ] || fail "missing $f"
done
# The ablation's encoders row is the tables' run, and its ideal row the ideal column's.
main=$(grep '^| AF_DSC |' "$report" | head -1 | cut -d'|' -f3,4)
ideal=$(grep '^| AF_DSC |' "$report" | head -1 | cut -d'|' -f7,8)
[ "$(grep '^| encoders |' "$report" | cut -d'|' -f3,4)" = "$main" ] || fail "ablation encoders row differs from Table 3"
[ "$(grep '^| none (ideal) |' "$report" | cut -d'|' -f3,4)" = "$ideal" ] || fail "ablation ideal row differs from the ideal column"
if command -v gnuplot >/dev/null; then
  [ -s "$scratch/chain/figures/sine_ideal_vs_sensors.png" ] || fail "no figure of ideal against the chain"
fi

# A figure whose script fails in gnuplot is reported, and the others are still drawn: a gnuplot
# that adds a failing plot inside Fig. 3's multiplot before loading it (with one job, Fig. 3 is
# queued first, so the figures after it show that the failed multiplot was closed).
if command -v gnuplot >/dev/null; then
  real=$(command -v gnuplot)
  broken="$scratch/brokenbin"
  mkdir -p "$broken"
  cat >"$broken/gnuplot" <<EOS
#!/bin/sh
while IFS= read -r line; do
  case "\$line" in
    "load '"*fig3_sine_dsc_vs_dsmc.gp"'") f=\${line#load \'}; sed -i 's/^unset multiplot\$/plot undefined_function(x)\\nunset multiplot/' "\${f%\'}" ;;
  esac
  printf '%s\n' "\$line"
done | "$real"
EOS
  chmod +x "$broken/gnuplot"
  PATH="$broken:$PATH" "$bin" --only sine --plant analytic --integrator rk45 --jobs 1 --out "$scratch/broken" \
    >/dev/null 2>"$scratch/broken.err" || fail "sine runs with a failing figure script failed"
  grep -q "could not draw fig3_sine_dsc_vs_dsmc" "$scratch/broken.err" || fail "no warning for the failed figure"
  [ ! -e "$scratch/broken/figures/fig3_sine_dsc_vs_dsmc.png" ] || fail "the failed figure left a PNG"
  for f in fig4_sine_compensation fig5_sine_estimates; do
    [ -s "$scratch/broken/figures/$f.png" ] || fail "$f not drawn after fig3's script failed"
  done
fi
# A gnuplot that fails draws nothing: a PNG left from an earlier run is not reported as drawn.
fake="$scratch/fakebin"
mkdir -p "$fake" "$scratch/stale/figures"
printf '#!/bin/sh\ncat >/dev/null\nexit 1\n' >"$fake/gnuplot"
chmod +x "$fake/gnuplot"
echo "old" >"$scratch/stale/figures/fig3_sine_dsc_vs_dsmc.png"
PATH="$fake:$PATH" "$bin" --only sine --plant analytic --integrator rk45 --out "$scratch/stale" \
  >/dev/null 2>"$scratch/stale.err" || fail "sine runs with a failing gnuplot failed"
grep -q "could not draw fig3_sine_dsc_vs_dsmc" "$scratch/stale.err" || fail "no warning for the undrawn figure"
[ ! -e "$scratch/stale/figures/fig3_sine_dsc_vs_dsmc.png" ] || fail "the stale PNG was left in place"
! grep -q "fig3_sine_dsc_vs_dsmc.png" "$scratch/stale/report.md" || fail "report.md shows an undrawn figure"
# --tuned-gains: a folder without a variant's file is refused before anything runs; the shipped
# gains (studies/gains) run each variant with its own on the realistic chain, beside CONTROL.md's.
gains_dir="$(dirname "$0")/../../studies/gains"
expect_error "--tuned-gains '$scratch/nowhere': not a folder" --sensors realistic --tuned-gains "$scratch/nowhere" --out "$scratch/t1"
mkdir "$scratch/some_gains" && cp "$gains_dir/realistic_AF_DSC.yaml" "$scratch/some_gains/"
expect_error "--tuned-gains: no $scratch/some_gains/realistic_AF_DSMC.yaml" --sensors realistic --tuned-gains "$scratch/some_gains" --out "$scratch/t2"
expect_error "--tuned-gains: no $gains_dir/ideal_AF_DSC.yaml" --tuned-gains "$gains_dir" --out "$scratch/t3"
for f in t1 t2 t3; do [ ! -e "$scratch/$f" ] || fail "something was written for bad --tuned-gains ($f)"; done
"$bin" --plant analytic --sensors realistic --tuned-gains "$gains_dir" --only sine,AF_DSC_DF --out "$scratch/tuned" \
  >"$scratch/tuned.txt" 2>&1 || fail "the tuned sine run failed: $(tail -3 "$scratch/tuned.txt")"
grep -q "sine,AF_DSC_DF,.*,completed" "$scratch/tuned/summary.csv" || fail "the tuned run did not complete"
grep -q "(tuned gains)" "$scratch/tuned.txt" || fail "the run does not say it has tuned gains"
[ -s "$scratch/tuned/logs/realistic/sine_AF_DSC_DF.csv" ] || fail "no run with CONTROL.md's gains beside the tuned one"
echo "1 passed, 0 failed"
