#!/usr/bin/env python3
"""The table of bench_codegen: generated code beside eldyn, ratios and operation counts.

Usage: report.py TIME_JSON GEN_DIR
  TIME_JSON  bench_codegen's Google Benchmark JSON (--benchmark_out), medians of repetitions
  GEN_DIR    the directory of the generated code (NAME.json: operation counts per function)
Prints one Markdown table per robot: ns per call of the generated code (-O2, its functions
cloned per instruction set; -O2 -DELDYN_CODEGEN_NO_CLONES, plain x86-64; -O2 -march=native)
and of eldyn, the generated/eldyn ratios, and the operations (adds + muls,
sin/cos) of the generated functions.
"""
import json
import os
import sys

UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
ROWS = [  # (op, what, eldyn's op, generated functions)
    ("M+C+g", "M, C, g: three calls", "M+C+g", ["mass_matrix", "coriolis_matrix", "gravity"]),
    ("MCg", "M, C, g: `mass_coriolis_gravity`", "M+C+g", ["mass_coriolis_gravity"]),
    ("tau", "τ (`inverse_dynamics` / `rnea`)", "tau", ["inverse_dynamics"]),
    ("M", "M (/ `crba`)", "M", ["mass_matrix"]),
    ("C", "C (/ `coriolis_matrix`)", "C", ["coriolis_matrix"]),
    ("g", "g (/ `gravity`)", "g", ["gravity"]),
    ("christoffel", "c_ijk (/ `christoffel`)", "christoffel", ["christoffel"]),
    ("dtau", "∂τ/∂q, ∂τ/∂q̇ (/ `inverse_dynamics_derivatives`)", "dtau",
     ["inverse_dynamics_derivatives"]),
    ("dqdd", "∂q̈/∂q, ∂q̈/∂q̇, M⁻¹ (/ `forward_dynamics_derivatives`)", "dqdd",
     ["forward_dynamics_derivatives"]),
]


def main():
    time_json, gen_dir = sys.argv[1], sys.argv[2]
    with open(time_json) as f:
        data = json.load(f)
    times, order = {}, {}  # order: each robot's first benchmark as registered
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median" and b.get("run_type") == "aggregate":
            continue
        robot, op, impl = b.get("run_name", b["name"]).split("/")[:3]
        order[robot] = min(order.get(robot, 1 << 30), b.get("family_index", 0))
        times[(robot, op, impl)] = b["cpu_time"] * UNIT[b.get("time_unit", "ns")]
    robots = sorted(order, key=order.get)  # as bench/codegen/models.cmake lists them
    ctx = data.get("context", {})
    print(f"bench_codegen: {ctx.get('date', '')}, {ctx.get('num_cpus', '?')} CPUs at "
          f"{ctx.get('mhz_per_cpu', '?')} MHz, load {ctx.get('load_avg', '?')}, eldyn's kernel "
          f"variant {ctx.get('kernel_variant', '?')}; ns per call (median)\n")
    fmt = lambda v: "—" if v is None else (f"{v:,.0f}" if v >= 100 else f"{v:.1f}")
    ratio = lambda a, b: "—" if a is None or not b else f"{a / b:.2f}"
    for robot in robots:
        with open(os.path.join(gen_dir, robot + ".json")) as f:
            gen = json.load(f)
        print(f"### {robot} (n = {gen['n']}; derivation and generation {gen['seconds']:.2f} s)\n")
        print("| op | generated -O2 | generated x86-64 only | generated -march=native | eldyn "
              "| -O2 / eldyn | x86-64 / eldyn | native / eldyn "
              "| operations (adds + muls, sin/cos) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for op, what, ref, fns in ROWS:
            g = times.get((robot, op, "generated"))
            x = times.get((robot, op, "generated_x86"))
            n = times.get((robot, op, "generated_native"))
            e = times.get((robot, ref, "eldyn"))
            if g is None:
                continue
            ops = [gen["ops"][fn] for fn in fns]
            count = " + ".join(f"{o['adds'] + o['muls']:,}" for o in ops)
            trig = " + ".join(str(o["trig"]) for o in ops)
            print(f"| {what} | {fmt(g)} | {fmt(x)} | {fmt(n)} | {fmt(e)} | {ratio(g, e)} "
                  f"| {ratio(x, e)} | {ratio(n, e)} | {count} ({trig}) |")
        print()


if __name__ == "__main__":
    main()
