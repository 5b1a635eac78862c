# The MPI part of the CLI tests (sourced by robustness_study_cli.sh and tune_gains_cli.sh, which
# define `fail`). OpenMPI refuses root unless told, told here only; its own allocations at exit are
# not ours to report under AddressSanitizer.

# have_mpi BIN: mpirun is installed and BIN was built with MPI.
have_mpi() { command -v mpirun >/dev/null && ldd "$1" | grep -q libmpi; }

# mpirun2 ARGS...: mpirun -n 2 on this machine; a hang ends after 10 min (exit 124).
mpirun2() {
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    timeout 600 mpirun -n 2 --oversubscribe "$@"
}

# expect_lone_rank_failure BIN FILE SCRATCH MESSAGE: BIN FILE on 2 ranks, with FILE missing on
# rank 1 alone, stops both ranks (no hang), rank 1 naming itself and MESSAGE.
expect_lone_rank_failure() {
  local bin=$1 file=$2 scratch=$3 message=$4 rc
  cat >"$scratch/rank1_missing.sh" <<WRAPPER
f="$file"; [ "\$OMPI_COMM_WORLD_RANK" = 1 ] && f="$scratch/missing.yaml"
exec "$bin" "\$f" --db "$scratch/alone.sqlite" --out "$scratch/alone"
WRAPPER
  mpirun2 bash "$scratch/rank1_missing.sh" >/dev/null 2>"$scratch/alone.err"
  rc=$?
  [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] || fail "a file rank 1 cannot read: exit $rc (124: it hung)"
  grep -q "rank 1: error: $message" "$scratch/alone.err" || fail "rank 1's error is not shown: $(cat "$scratch/alone.err")"
}
