#!/usr/bin/python3
"""Figures for results/sysid/: a Fig.-3-like comparison (Ma, Wu & Ding 2017)
of measured vs model roll, pitch and yaw rate on a held-out record, and the
noise sweep. Usage: /usr/bin/python3 scripts/plot_sysid.py results/sysid"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    return {h: [float(r[i]) if r[i] not in ("", "nan") else math.nan for r in data]
            for i, h in enumerate(header) if h not in ("worst_parameter",)}, header, data


def main(out):
    cols, _, _ = read_csv(f"{out}/fig3-trace.csv")
    t = cols["time"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    deg = 180.0 / math.pi
    for ax, key, label in zip(axes, ("phi", "theta", "r"),
                              ("roll angle (deg)", "pitch angle (deg)", "yaw rate (deg/s)")):
        ax.plot(t, [v * deg for v in cols[f"{key}_measured"]], lw=0.8, label="measured")
        ax.plot(t, [v * deg for v in cols[f"{key}_model"]], lw=0.8, ls="--", label="identified model")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Held-out record: measured vs simulated with the recorded inputs")
    fig.tight_layout()
    fig.savefig(f"{out}/fig3-validation.png", dpi=110)

    sweep, _, rows = read_csv(f"{out}/noise-sweep.csv")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    noise = sweep["noise"]
    ax[0].semilogy(noise, [max(v, 1e-7) * 100 for v in sweep["max_abs_relative_error"]], "o-",
                   label="worst parameter")
    ax[0].semilogy(noise, [max(v, 1e-7) * 100 for v in sweep["median_abs_relative_error"]], "s-",
                   label="median parameter")
    ax[0].axhline(1.0, color="grey", ls=":", lw=1)
    ax[0].set_xlabel("noise level (x stated sensor noise and vibration)")
    ax[0].set_ylabel("|relative error| (%)")
    ax[0].legend()
    ax[0].grid(alpha=0.3, which="both")
    for key in ("fit_phi", "fit_theta", "fit_r"):
        ax[1].plot(noise, sweep[key], "o-", label=key[4:])
    ax[1].set_xlabel("noise level")
    ax[1].set_ylabel("validation fit (%)")
    ax[1].legend()
    ax[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(f"{out}/noise-sweep.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/sysid")
