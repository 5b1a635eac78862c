#!/usr/bin/env python3
"""A user-written gain sweep: AF_DSMC_DF on the sine for a range of step-1 gains c1 (both
joints), first in a plain loop, then the same sweep through the Monte Carlo API on threads (the
GIL is released while each run's C++ goes on). Prints both tables (they agree bit for bit) and
plots RMS against c1."""
import argparse
import pathlib
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import blocksim as bs  # noqa: E402


def run(c1, scenario="sine"):
    options = bs.ExperimentOptions()
    options.backend = bs.ArmBackend.kAnalytic
    options.estimates_log_period_s = 0  # only the RMS is needed
    options.w2_log_period_s = 0
    params = bs.ControllerParams.Paper()
    params.c1 = np.full(2, c1)
    options.controller = params
    return bs.RunExperiment(bs.ScenarioByName(scenario), bs.Variant.kAfDsmcDf, options)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gains", default="10,20,40,80,160", help="c1 values [1/s]")
    parser.add_argument("--threads", type=int, default=0, help="Monte Carlo threads (0: one per core)")
    parser.add_argument("--out", default="out/python/gain_sweep", help="output folder")
    args = parser.parse_args()
    gains = [float(g) for g in args.gains.split(",")]
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    start = time.perf_counter()
    loop = [run(c1) for c1 in gains]
    loop_s = time.perf_counter() - start

    def sample(index, seed):  # the seed is unused: the sweep is deterministic
        r = run(gains[index])
        return bs.SampleOutput([r.rms_rad[0], r.rms_rad[1]], r.stop_reason)

    start = time.perf_counter()
    study = bs.RunMonteCarlo(len(gains), sample, bs.MonteCarloOptions(num_threads=args.threads))
    study_s = time.perf_counter() - start

    print(f"{'c1':>6} {'RMS link 1':>11} {'RMS link 2':>11}")
    for c1, r, s in zip(gains, loop, study):
        if s.error:
            raise SystemExit(f"sample {s.index} failed: {s.error}")
        if list(r.rms_rad) != s.output.values:
            raise SystemExit(f"c1 = {c1}: the loop and the Monte Carlo API disagree")
        print(f"{c1:6g} {r.rms_rad[0]:11.3e} {r.rms_rad[1]:11.3e}" + ("  diverged" if r.diverged else ""))
    print(f"loop: {loop_s:.2f} s; Monte Carlo API on threads: {study_s:.2f} s (identical results)")

    rms = np.array([r.rms_rad for r in loop])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(gains, rms[:, 0], "o-", label="link 1")
    ax.loglog(gains, rms[:, 1], "s-", label="link 2")
    ax.set_xlabel("c1 [1/s]")
    ax.set_ylabel("RMS error [rad]")
    ax.set_title("AF_DSMC_DF on the sine: step-1 gain sweep")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "gain_sweep.png", dpi=120)
    print(f"wrote {out / 'gain_sweep.png'}")


if __name__ == "__main__":
    main()
