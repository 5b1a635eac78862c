# Sourced by the CLI tests that interrupt a run mid-way (robustness_study_cli.sh, tune_gains_cli.sh).

# wait_for_rows DB TABLE N: until DB's TABLE holds N rows, for at most 60 s (a run that ends
# first leaves the caller's checks to fail).
wait_for_rows() {
  local n
  for _ in $(seq 1200); do
    n=$(sqlite3 "$1" "SELECT count(*) FROM $2" 2>/dev/null || echo 0)
    [ "${n:-0}" -ge "$3" ] && return 0
    sleep 0.05
  done
}
