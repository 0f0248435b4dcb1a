#!/usr/bin/env python3
"""Builds the benchmark table from the results directory written by scripts/bench.

Reads <out>/time_<library>.json (Google Benchmark JSON, the "median" aggregates, cpu_time),
<out>/callgrind/<library>.* (callgrind dumps named "<library> <robot> <op> <K>") and
<out>/checks_<library>.json (the sanity checks against eldyn at state 0). Prints one Markdown
table, robot x op, with eldyn's and every peer's ns per call, the eldyn/peer ratios and (when
callgrind ran) instructions per call, then the scaling study and the checks; --json FILE also
writes the list of records {"robot", "op", "library", "ns_per_call",
"instructions_per_call"} (null where not measured).
"""
import argparse
import glob
import json
import math
import os
import re
import sys

LIBS = ["eldyn", "eldyn_x86-64", "eldyn_native", "kdl", "mujoco", "dart"]
LIB_NAMES = {"eldyn": "eldyn", "eldyn_x86-64": "eldyn x86-64", "eldyn_native": "eldyn native",
             "kdl": "KDL", "mujoco": "MuJoCo", "dart": "DART"}
PEERS = ["kdl", "mujoco", "dart"]
ROBOTS = ["panda", "ur5", "iiwa14", "chain30", "tree20", "chain10", "chain20", "chain40"]
OPS = ["rnea", "crba", "gravity", "coriolis_forces", "coriolis_matrix", "christoffel", "aba",
       "minv", "jacobians", "rk4_step", "rk4_ct_step"]
SCALING = {"chains": [("chain10", 10), ("chain20", 20), ("chain40", 40)],
           "ops": ["rnea", "aba", "crba", "coriolis_matrix", "christoffel"]}
# The order each op should grow with on a chain, and the chains whose instruction counts are
# fitted by a polynomial of that degree (so that the leading term's share can be shown).
ORDER = {"rnea": 1, "aba": 1, "crba": 2, "coriolis_matrix": 2, "christoffel": 3}
FIT_CHAINS = [("chain10", 10), ("chain20", 20), ("chain30", 30), ("chain40", 40)]
UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def read_times(out):
    times = {}
    for lib in LIBS:
        path = os.path.join(out, f"time_{lib}.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            data = json.load(f)
        single = {}
        for b in data.get("benchmarks", []):
            name = b.get("run_name", b["name"])
            robot, op = name.split("/")[:2]
            ns = b["cpu_time"] * UNIT[b.get("time_unit", "ns")]
            if b.get("aggregate_name") == "median":
                times[(robot, op, lib)] = ns
            elif b.get("run_type") == "iteration":
                single.setdefault((robot, op, lib), []).append(ns)
        for key, v in single.items():  # no repetitions: the median of the runs
            times.setdefault(key, sorted(v)[len(v) // 2])
    return times


def read_callgrind(out):
    """{(robot, op, lib): instructions per call} from the K1/K2 dumps."""
    counts = {}
    for path in glob.glob(os.path.join(out, "callgrind", "*")):
        desc, total = None, None
        with open(path, errors="replace") as f:
            for line in f:
                m = re.match(r"desc: Trigger: Client Request: (.*)", line)
                if m:
                    desc = m.group(1).strip()
                m = re.match(r"summary: (\d+)", line)  # the event total of this dump
                if m:
                    total = int(m.group(1))
        if desc and total is not None:
            parts = desc.split()
            if len(parts) == 4:
                lib, robot, op, k = parts
                counts.setdefault((robot, op, lib), {})[int(k)] = total
    ipc = {}
    for key, by_k in counts.items():
        if len(by_k) >= 2:
            k1, k2 = min(by_k), max(by_k)
            ipc[key] = (by_k[k2] - by_k[k1]) / (k2 - k1)
    return ipc


def read_checks(out):
    checks = []
    for lib in LIBS:
        path = os.path.join(out, f"checks_{lib}.json")
        if os.path.exists(path):
            with open(path) as f:
                checks.extend(json.load(f))
    return checks


def fmt_ns(v):
    if v is None:
        return "—"
    return f"{v:,.0f}" if v >= 100 else f"{v:.1f}"


def fmt_ratio(a, b):
    return "—" if a is None or b is None or b == 0 else f"{a / b:.2f}"


def fmt_ir(v):
    return "—" if v is None else f"{v:,.0f}"


def fit_exponent(points):
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def fit_polynomial(points, degree):
    """Least-squares coefficients c_0..c_degree of sum c_k n^k (normal equations, pure Python)."""
    m = degree + 1
    A = [[sum(float(n) ** (i + j) for n, _ in points) for j in range(m)] for i in range(m)]
    b = [sum(y * float(n) ** i for n, y in points) for i in range(m)]
    for c in range(m):  # Gaussian elimination with partial pivoting
        piv = max(range(c, m), key=lambda r: abs(A[r][c]))
        A[c], A[piv], b[c], b[piv] = A[piv], A[c], b[piv], b[c]
        for r in range(c + 1, m):
            f = A[r][c] / A[c][c]
            A[r] = [a - f * ac for a, ac in zip(A[r], A[c])]
            b[r] -= f * b[c]
    x = [0.0] * m
    for r in reversed(range(m)):
        x[r] = (b[r] - sum(A[r][k] * x[k] for k in range(r + 1, m))) / A[r][r]
    return x


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True, help="results directory")
    ap.add_argument("--json", help="write the records here")
    args = ap.parse_args()

    times = read_times(args.out)
    ipc = read_callgrind(args.out)
    checks = read_checks(args.out)
    have_cg = bool(ipc)
    peers = [lib for lib in PEERS if any(k[2] == lib for k in times)]
    # eldyn as built by the README, its plain x86-64 variant (the peers' flags), native kernels
    mine = [lib for lib in LIBS if lib not in PEERS and any(k[2] == lib for k in times)]
    plain = "eldyn_x86-64" if "eldyn_x86-64" in mine else None

    head = ["robot", "op"] + [f"{LIB_NAMES[m]} ns" for m in mine] + \
           [f"{LIB_NAMES[p]} ns" for p in peers] + [f"eldyn/{LIB_NAMES[p]}" for p in peers]
    if plain:
        head += [f"x86-64/{LIB_NAMES[p]}" for p in peers]
    if have_cg:
        head += ["eldyn instr"] + [f"{LIB_NAMES[p]} instr" for p in peers]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    records = []
    for robot in ROBOTS:
        for op in OPS:
            row_has = any((robot, op, lib) in times or (robot, op, lib) in ipc for lib in LIBS)
            if not row_has:
                continue
            e = times.get((robot, op, "eldyn"))
            cells = [robot, op] + [fmt_ns(times.get((robot, op, m))) for m in mine]
            cells += [fmt_ns(times.get((robot, op, p))) for p in peers]
            cells += [fmt_ratio(e, times.get((robot, op, p))) for p in peers]
            if plain:
                g = times.get((robot, op, plain))
                cells += [fmt_ratio(g, times.get((robot, op, p))) for p in peers]
            if have_cg:
                cells += [fmt_ir(ipc.get((robot, op, lib))) for lib in ["eldyn"] + peers]
            lines.append("| " + " | ".join(cells) + " |")
            for lib in LIBS:
                records.append({"robot": robot, "op": op, "library": lib,
                                "ns_per_call": times.get((robot, op, lib)),
                                "instructions_per_call": ipc.get((robot, op, lib))})
    print("## Median ns per call (cpu time)" + (" and instructions per call (callgrind)" if have_cg else ""))
    print()
    variants = {}
    for m in mine:
        with open(os.path.join(args.out, f"time_{m}.json")) as f:
            variants[m] = json.load(f).get("context", {}).get("kernel_variant", "?")
    if variants:
        print("eldyn's kernel variants: " +
              ", ".join(f"{LIB_NAMES[m]}: {v}" for m, v in variants.items()) +
              "; the peers are Debian's plain x86-64 builds.")
        print()
    print("\n".join(lines))

    print()
    print("## Scaling (eldyn, chains)")
    print()
    ns = [n for _, n in SCALING["chains"]]
    print("| op | " + " | ".join(f"n = {n} ns" for n in ns) +
          " | fitted exponent | expected order | instructions fitted on n = 10, 20, 30, 40 "
          "| leading term's share at n = 40 |")
    print("|---|" + "---|" * (len(ns) + 4))
    for op in SCALING["ops"]:
        pts = [(n, times.get((robot, op, "eldyn"))) for robot, n in SCALING["chains"]]
        vals = " | ".join(fmt_ns(t) for _, t in pts)
        good = [(n, t) for n, t in pts if t]
        exp = f"{fit_exponent(good):.2f}" if len(good) >= 2 else "—"
        k = ORDER[op]
        cg = [(n, ipc.get((robot, op, "eldyn"))) for robot, n in FIT_CHAINS]
        cg = [(n, c) for n, c in cg if c]
        fit, share = "—", "—"
        if len(cg) > k:
            c = fit_polynomial(cg, k)
            fit = " + ".join(f"{c[d]:.3g} n^{d}" if d else f"{c[d]:.3g}" for d in range(k + 1))
            total = sum(c[d] * 40.0 ** d for d in range(k + 1))
            share = f"{100 * c[k] * 40.0 ** k / total:.0f} %"
        print(f"| {op} | {vals} | {exp} | n^{k} | {fit} | {share} |")

    print()
    print("## Sanity checks at state 0 (max relative difference to eldyn; eldyn: to the textbook path)")
    print()
    bad = [c for c in checks if c.get("ok") is False]
    worst = {}
    for c in checks:
        if c.get("max_rel_diff") is None:
            continue
        key = (c["library"], c["op"])
        worst[key] = max(worst.get(key, 0.0), c["max_rel_diff"])
    for lib in LIBS:
        items = [f"{op} {worst[(lib, op)]:.1e}" for op in OPS if (lib, op) in worst]
        if items:
            print(f"- {LIB_NAMES[lib]}: " + ", ".join(items))
    if bad:
        print()
        print("MISMATCHES (> 1e-6):")
        for c in bad:
            print(f"- {LIB_NAMES[c['library']]} {c['robot']} {c['op']}: {c['max_rel_diff']} ({c['what']})")
    else:
        print("- all checks below 1e-6")

    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
            f.write("\n")
        print(f"\nwrote {len(records)} records to {args.json}", file=sys.stderr)


if __name__ == "__main__":
    main()
