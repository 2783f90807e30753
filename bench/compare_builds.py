#!/usr/bin/python3
"""Times two builds of pericontact side by side and prints the medians.

    bench/compare_builds.py BEFORE_BUILD AFTER_BUILD [--before-source DIR] [--rounds 3]
                            [--repetitions 3]

Runs the Google Benchmark programs of docs/performance.md (bench_localization, bench_stress,
bench_fft) and the command-line timings of that page from both build folders, alternating
before / after in every round so that both see the same machine, and prints one table: the
median over all repetitions of each benchmark (real time; manual time where the benchmark sets
it) for both builds and their ratio. A whole run of a program is often 20 % faster or slower
than the next on a small shared machine, so the rounds matter more than the repetitions. The commands run on each build's own examples
(--before-source, --after-source: the source trees, default this one). Set
OMP_WAIT_POLICY=PASSIVE as for the tests.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

PROGRAMS = ["bench_localization", "bench_stress", "bench_fft"]
# Command-line timings of docs/performance.md: (label, arguments relative to the source tree).
COMMANDS = [
    ("compare compare_hexagonal", ["compare", "examples/compare_hexagonal.toml"]),
    ("solve fft_dense_hexagonal", ["solve", "examples/fft_dense_hexagonal.toml"]),
    ("stress stress_fig7 (localization)", ["stress", "examples/stress_fig7.toml"]),
]


def run_benchmarks(build, program, repetitions, samples):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([os.path.join(build, "bench", program),
                        f"--benchmark_repetitions={repetitions}",
                        f"--benchmark_out={out.name}", "--benchmark_out_format=json"],
                       check=True, stdout=subprocess.DEVNULL)
        for b in json.load(open(out.name))["benchmarks"]:
            if b.get("run_type") != "iteration":
                continue
            samples.setdefault((program, b["run_name"]), []).append(
                b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]])


def run_command(build, source, label, arguments, samples):
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        subprocess.run([os.path.join(build, "pericontact"), *arguments, "--quiet", "--output", out],
                       cwd=source, check=True)
        samples.setdefault(("command", label), []).append(1e3 * (time.perf_counter() - start))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--programs", nargs="*", default=PROGRAMS, help="a subset of " +
                        ", ".join(PROGRAMS))
    parser.add_argument("--no-commands", action="store_true", help="only the benchmarks")
    parser.add_argument("--repetitions", type=int, default=3)
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    parser.add_argument("--before-source", default=here)
    parser.add_argument("--after-source", default=here)
    args = parser.parse_args()
    samples = {"before": {}, "after": {}}
    for round_ in range(args.rounds):
        for program in args.programs:
            for which in ("before", "after"):
                print(f"round {round_ + 1}/{args.rounds}: {program} ({which})", file=sys.stderr)
                run_benchmarks(getattr(args, which), program, args.repetitions, samples[which])
        for label, arguments in [] if args.no_commands else COMMANDS:
            for which in ("before", "after"):
                run_command(getattr(args, which), getattr(args, which + "_source"), label,
                            arguments, samples[which])
    print("| program | benchmark | before (ms) | after (ms) | after / before |")
    print("|---|---|---|---|---|")
    for key in samples["before"]:
        if key not in samples["after"]:
            continue
        before = statistics.median(samples["before"][key])
        after = statistics.median(samples["after"][key])
        print(f"| {key[0]} | {key[1]} | {before:.4g} | {after:.4g} | {after / before:.3f} |")


if __name__ == "__main__":
    main()
