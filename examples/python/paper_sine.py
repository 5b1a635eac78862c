#!/usr/bin/env python3
"""The paper's sine experiment for two controller variants (default AF_DSC and AF_DSMC_DF), their
RMS errors printed beside the paper's Table 3 and their tracking errors plotted."""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import blocksim as bs  # noqa: E402

PAPER_TABLE3 = {"AF_DSC": (1.83e-4, 2.95e-4), "AF_DSMC": (1.51e-4, 2.43e-4),
                "AF_DSMC_D": (1.05e-4, 1.69e-4), "AF_DSMC_DF": (0.75e-4, 1.06e-4)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default="AF_DSC,AF_DSMC_DF", help="two or more variant names")
    parser.add_argument("--plant", default="analytic", help="simbody | analytic")
    parser.add_argument("--out", default="out/python/paper_sine", help="output folder")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    options = bs.ExperimentOptions()
    options.backend = bs.ParseArmBackend(args.plant)
    sine = bs.ScenarioByName("sine")
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    print(f"{'variant':<12} {'RMS link 1':>11} {'RMS link 2':>11}   paper")
    for name in args.variants.split(","):
        result = bs.RunExperiment(sine, bs.ParseVariant(name), options)
        paper = PAPER_TABLE3.get(name)
        paper_text = f"{paper[0]:.2e} {paper[1]:.2e}" if paper else "-"
        status = f"  diverged: {result.stop_reason}" if result.diverged else ""
        print(f"{name:<12} {result.rms_rad[0]:11.2e} {result.rms_rad[1]:11.2e}   {paper_text}{status}")
        log = result.tracking
        window = log.times >= 0
        for j, ax in enumerate(axes):
            error = log.column(f"q{j + 1}") - log.column(f"qd{j + 1}")
            ax.plot(log.times[window], error[window], lw=0.8, label=name)
    for j, ax in enumerate(axes):
        ax.set_ylabel(f"e{j + 1} [rad]")
        ax.legend(loc="upper right")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Sine tracking errors ({args.plant} plant, RK4 10 kHz)")
    fig.tight_layout()
    fig.savefig(out / "sine_errors.png", dpi=120)
    print(f"wrote {out / 'sine_errors.png'}")


if __name__ == "__main__":
    main()
