#!/usr/bin/env python3
"""g(q) of the Panda over joint 2's range (the others held), one curve per joint's torque, with
matplotlib: runs in a Jupyter cell as it is (the figure shows inline), or as a script that
writes gravity.png (--out FILE)."""
import argparse
import os

import numpy as np

import eldyn

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def gravity_sweep(model, joint, q0, samples=200):
    """(angles (S,), g (S, n)): g(q) with q[joint] over its limits, the others at q0."""
    lo, hi = model.lower_limits[joint], model.upper_limits[joint]
    angles = np.linspace(lo, hi, samples)
    Q = np.repeat(q0[None, :], samples, axis=0)
    Q[:, joint] = angles
    return angles, eldyn.batch.gravity(model, Q)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--joint", type=int, default=1, help="index of the swept joint")
    parser.add_argument("--out", default="gravity.png")
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    model = eldyn.load(os.path.join(ROOT, "models", "panda.urdf"))
    q0 = np.array([0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8])
    angles, g = gravity_sweep(model, args.joint, q0)
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, name in enumerate(model.joint_names):
        ax.plot(angles, g[:, i], label=name)
    ax.set_xlabel("q[%d] = %s (rad)" % (args.joint, model.joint_names[args.joint]))
    ax.set_ylabel("g(q) (N m)")
    ax.set_title("Panda: gravity torques over a joint's range")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
