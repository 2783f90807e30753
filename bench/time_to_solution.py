#!/usr/bin/env python3
"""Time to solution of `pericontact solve` with the FFT method, in FFT-pair times.

The unit is the time of one FFT pair (a measured 2-D real-to-complex transform and its inverse,
bench/fft_pair_time) on the same grid and threads, with the runtime settings pericontact gives
itself (huge pages, sleeping threads), measured in the same run before and after the solves
(their mean). Each case is run cold (an empty FFTW wisdom cache) and warm (the cache
the cold run left), with every field written; the peak resident memory of the whole process is
given in doubles per pixel.

    bench/time_to_solution.py [--build build] [--threads 2] [--big]

Cases:
  seed     the seed's hexagonal lattice, l' = 0.5, pbar' = 0.12, grid 1024 x 1764, tolerance 1e-8
  rough    a random self-affine surface (H = 0.8, rms slope 0.1, seed 1) on 1024 x 1024,
           pbar / E* = 0.005 (about 10 % contact), tolerance 1e-8
  rough2k  the same on 2048 x 2048 (memory per pixel)
  --big    also the rough surface on 8192 x 8192 (about 2 minutes and 6 GB)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

SEED = """title = "seed case, 1024 x 1764"
[material]
contact_modulus = 1.0
[lattice]
kind = "hexagonal"
pitch = 0.5
[indenter]
shape = "sphere"
radius = 1.0
[load]
pbar_prime = 0.12
[solver]
method = "fft"
grid = [1024, 1764]
tolerance = 1e-8
threads = {threads}
"""

ROUGH = """title = "random self-affine surface, {n} x {n}"
[material]
contact_modulus = 1.0
[surface]
size = [1.0, 1.0]
generate = {{ hurst = 0.8, rms_slope = 0.1, grid = [{n}, {n}], seed = 1 }}
[load]
nominal_pressure = 0.005
[solver]
method = "fft"
tolerance = 1e-8
threads = {threads}
"""


def pair_seconds(build, nx, ny, threads):
    # the runtime settings pericontact gives itself (huge pages, sleeping threads), so that the
    # pair is measured as the solver's transforms run
    env = dict(os.environ)
    env.setdefault("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1")
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    out = subprocess.run([os.path.join(build, "bench", "fft_pair_time"), str(nx), str(ny),
                          str(threads)], check=True, capture_output=True, text=True, env=env)
    return float(out.stdout.strip())


def run(build, case, out, cache):
    env = dict(os.environ, XDG_CACHE_HOME=cache)
    start = time.perf_counter()
    child = subprocess.Popen([os.path.join(build, "pericontact"), "solve", case, "-o", out,
                              "--force", "-q"], env=env)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("pericontact failed on %s (exit %d)" % (case, os.waitstatus_to_exitcode(status)))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return wall, usage.ru_maxrss * 1024, summary


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--big", action="store_true")
    args = parser.parse_args()
    cases = [("seed", SEED.format(threads=args.threads), 1024, 1764),
             ("rough", ROUGH.format(n=1024, threads=args.threads), 1024, 1024),
             ("rough2k", ROUGH.format(n=2048, threads=args.threads), 2048, 2048)]
    if args.big:
        cases.append(("rough8k", ROUGH.format(n=8192, threads=args.threads), 8192, 8192))
    print("threads %d; times in FFT pairs of the grid (pair measured before and after)"
          % args.threads)
    print("%-8s %-11s %9s %8s %8s %8s %6s %6s %8s %8s" % (
        "case", "grid", "pair_ms", "cold", "warm", "fine", "iter", "conv", "warm_s",
        "doubles"))
    with tempfile.TemporaryDirectory() as work:
        for name, text, nx, ny in cases:
            case = os.path.join(work, name + ".toml")
            with open(case, "w") as f:
                f.write(text)
            cache = os.path.join(work, "cache-" + name)
            before = pair_seconds(args.build, nx, ny, args.threads)
            cold, _, _ = run(args.build, case, os.path.join(work, name + "-cold"), cache)
            warm, rss, summary = run(args.build, case, os.path.join(work, name + "-warm"), cache)
            after = pair_seconds(args.build, nx, ny, args.threads)
            pair = 0.5 * (before + after)
            solver = summary["solver"]
            print("%-8s %-11s %9.3f %8.0f %8.0f %8.0f %6d %6d %8.2f %8.1f" % (
                name, "%dx%d" % (nx, ny), 1e3 * pair, cold / pair, warm / pair,
                solver["solve_seconds"] / pair, solver["iterations"], solver["convolutions"],
                warm, rss / (8.0 * nx * ny)))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
