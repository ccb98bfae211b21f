"""Tune the helicopter hover controller from Python and plot its step responses.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/tune_helicopter.py \
        --budget 4000 --seed 1 --out helicopter_steps.png

Runs ABC with the paper's preset (Ma, Wu & Ding 2017) on the "helicopter"
problem, prints the design of the best weights (gains K, F, conversion unit
G_a, closed-loop eigenvalues) and plots the three 1 m position steps.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import optbench  # noqa: E402
from optbench import helicopter  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=4000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--optimizer", default="abc")
    parser.add_argument("--out", default="helicopter_steps.png")
    args = parser.parse_args()

    params = {"preset": "ma2017"} if args.optimizer == "abc" else None

    def progress(iteration, evaluations, best):
        if iteration % 20 == 0:
            print(f"  iteration {iteration:4d}  evaluations {evaluations:6d}  best F {best:.6g}")

    result = optbench.optimize(args.optimizer, "helicopter", budget=args.budget, seed=args.seed,
                               params=params, callback=progress)
    print(result)
    z = result.best_x
    print("best z = log10(n1..n8):", np.array2string(z, precision=4))

    design = helicopter.design(z=z)
    fit = helicopter.evaluate(z=z)
    np.set_printoptions(precision=4, suppress=True, linewidth=120)
    print(f"F = {fit['f']:.6g} (ITAE {fit['itae']:.6g}, effort {fit['effort']:.6g}), "
          f"stable: {design.stable}, max Re(eig) = {design.max_real_eig:.4g}")
    print("inner LQI gain K = [K_x K_i] (3 x 11):\n", design.K)
    print("outer LQI gain F (3 x 9):\n", design.F)
    print("conversion unit G_a (3 x 3), condition", f"{design.G_a_condition:.3g}:\n", design.G_a)
    print("closed-loop eigenvalues (20):\n", np.sort_complex(design.eigenvalues))

    fig, axes = plt.subplots(2, 3, figsize=(13, 6), sharex=True)
    names = ["N", "E", "D"]
    inputs = ["col", "lat", "lon", "ped"]
    for axis in range(3):
        step = helicopter.step_response(design, axis, duration=20.0, dt=0.01)
        t = step["time"]
        for i in range(3):
            axes[0, axis].plot(t, step["position"][i], label=names[i])
        axes[0, axis].axhline(1.0, color="k", lw=0.5, ls="--")
        axes[0, axis].set_title(f"1 m step in {names[axis]}")
        axes[0, axis].set_ylabel("position (m)")
        for i in range(4):
            axes[1, axis].plot(t, step["inputs"][i], label=inputs[i])
        axes[1, axis].set_xlabel("time (s)")
        axes[1, axis].set_ylabel("plant input")
    axes[0, 0].legend()
    axes[1, 0].legend()
    fig.suptitle(f"{result.optimizer}, {result.evaluations} evaluations, seed {args.seed}: "
                 f"F = {fit['f']:.4g}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("step responses written to", args.out)


if __name__ == "__main__":
    main()
