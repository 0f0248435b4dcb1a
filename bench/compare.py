#!/usr/bin/env python3
"""Before/after: two builds of bench_eldyn (say, the parent commit's and this one's) on the same
machine, their Google Benchmark runs alternated A B A B ... so that a slow spell of the machine
falls on both, and their callgrind instruction counts per call (load-independent).

  bench/compare.py BEFORE/bench/bench_eldyn AFTER/bench/bench_eldyn [--rounds N]
                   [--filter REGEX] [--min-time S] [--no-callgrind] [--isa VARIANT]
                   [--isa-before VARIANT] [--isa-after VARIANT] [--out DIR]

Prints one Markdown table: per robot and op, the median ns of each build over the rounds, the
ratio after / before, and the instructions per call of each (ELDYN_ISA=x86-64-v3: valgrind
cannot run AVX-512) with their ratio. --isa x86-64 (or any variant the CPU runs) times and counts
both builds on that kernel variant instead of the one the CPU gets; --isa-before and --isa-after
set it for one side (one binary given twice, --isa-before x86-64-v3 --isa-after x86-64: the plain
variant's time over the AVX2 one's). Build a commit's bench_eldyn with
  cmake -S . -B build-bench -DELDYN_BUILD_BENCH=ON -DELDYN_BUILD_TESTS=OFF -DELDYN_BUILD_APPS=OFF
  cmake --build build-bench --target bench_eldyn
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report import read_callgrind  # noqa: E402  (the instruction counts, as scripts/bench reads them)


def run_times(binary, out, min_time, flt, isa):
    """{(robot, op): ns per call} of one Google Benchmark run (kernel variant isa, if given)."""
    path = os.path.join(out, "time.json")
    cmd = [binary, "--out", out, "--library", "eldyn", f"--benchmark_min_time={min_time}",
           "--benchmark_out_format=json", f"--benchmark_out={path}"]
    if flt:
        cmd.append(f"--benchmark_filter={flt}")
    env = dict(os.environ, ELDYN_ISA=isa) if isa else None
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(path) as f:
        data = json.load(f)
    times = {}
    for b in data["benchmarks"]:
        robot, op = b["name"].split("/")[:2]
        scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b.get("time_unit", "ns")]
        times[(robot, op)] = b["cpu_time"] * scale
    return times


def run_callgrind(binary, out, isa):
    """{(robot, op): instructions per call} under callgrind (kernel variant isa, x86-64-v3 if
    not given)."""
    os.makedirs(os.path.join(out, "callgrind"), exist_ok=True)
    env = dict(os.environ, ELDYN_ISA=isa or "x86-64-v3")
    subprocess.run(["valgrind", "--tool=callgrind",
                    f"--callgrind-out-file={out}/callgrind/eldyn.%p",
                    binary, "--out", os.path.join(out, "cg"), "--library", "eldyn",
                    "--callgrind", "64", "192"],
                   check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return {(robot, op): v for (robot, op, _lib), v in read_callgrind(out).items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--filter", default="")
    ap.add_argument("--min-time", default="0.02")
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--isa", default=None, help="kernel variant for both builds (ELDYN_ISA)")
    ap.add_argument("--isa-before", default=None, help="kernel variant of the before side")
    ap.add_argument("--isa-after", default=None, help="kernel variant of the after side")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="eldyn-compare-")
    builds = {"before": a.before, "after": a.after}
    isas = {"before": a.isa_before or a.isa, "after": a.isa_after or a.isa}
    times = {name: [] for name in builds}
    for r in range(a.rounds):  # alternated, the order flipped every round
        order = ["before", "after"] if r % 2 == 0 else ["after", "before"]
        for name in order:
            d = os.path.join(out, f"{name}-{r}")
            os.makedirs(d, exist_ok=True)
            times[name].append(run_times(builds[name], d, a.min_time, a.filter, isas[name]))
        print(f"compare: round {r + 1} of {a.rounds} done", file=sys.stderr)
    ipc = {}
    if not a.no_callgrind:
        for name in builds:
            ipc[name] = run_callgrind(builds[name], os.path.join(out, f"cg-{name}"), isas[name])
            print(f"compare: callgrind {name} done", file=sys.stderr)
    keys = sorted(set(times["before"][0]) & set(times["after"][0]))
    print("| robot | op | ns before | ns after | after/before | instr. before | instr. after |"
          " after/before |")
    print("|---|---|---|---|---|---|---|---|")
    for key in keys:
        tb = statistics.median(t[key] for t in times["before"])
        ta = statistics.median(t[key] for t in times["after"])
        row = [key[0], key[1], f"{tb:.0f}", f"{ta:.0f}", f"{ta / tb:.3f}"]
        ib, ia = ipc.get("before", {}).get(key), ipc.get("after", {}).get(key)
        if ib and ia:
            row += [f"{ib:.0f}", f"{ia:.0f}", f"{ia / ib:.4f}"]
        else:
            row += ["", "", ""]
        print("| " + " | ".join(row) + " |")
    print(f"\n(results in {out})", file=sys.stderr)


if __name__ == "__main__":
    main()
