"""Runs the commands the documentation shows, as a reader would, and fails on any that does not
work.

    python3 tests/docs_commands.py SOURCE BUILD [--list]

Collected, in the order written: the lines of every ```sh block and every ```python block of
README.md and docs/*.md, the `pericontact <command> examples/...` commands quoted in their text,
and the "Run:" commands in the comments of examples/*.toml. Each shell line runs in one scratch
folder (holding `examples` and `build` as links to the real ones, `pericontact` on PATH, and
PYTHONPATH set as the docs say), so a `plot` of a folder a `solve` above it wrote finds it;
each Python block runs there too, after `import pericontact as pc` and `import numpy as np` (what
the pages' first blocks import). A command must exit 0.

Not run, and listed as such: lines with placeholders (CASE.toml, DIR, KEY=VALUE), the build and
test scripts (CI runs them), benchmarks, git, bare `export` and interpreter lines (their
settings are applied), and the seed's figures (tests/python/test_figures.py makes them).
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time

SKIPPED = (
    (re.compile(r"\b(CASE\.toml|DIR|KEY=VALUE|SIZE)\b|<[a-z ]+>"), "placeholder"),
    (re.compile(r"^(scripts/|\./scripts/)"), "build/test script, run by CI"),
    (re.compile(r"(^|\s)(build/bench/|bench/)|compare_builds|time_to_solution"), "benchmark"),
    (re.compile(r"^git\b"), "git"),
    (re.compile(r"^export\b"), "environment (applied)"),
    (re.compile(r"^/usr/bin/python3\s*(#.*)?$"), "interactive interpreter"),
    (re.compile(r"-m pericontact\.figures"), "the figures (tests/python/test_figures.py)"),
)


def strip_comment(line):
    """A shell line without its trailing comment (a # outside quotes after a blank)."""
    out, quote = [], None
    for k, c in enumerate(line):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == "#" and (k == 0 or line[k - 1].isspace()):
            break
        out.append(c)
    return "".join(out).strip()


def collect(source):
    """[(where, kind, text)] in reading order: kind "sh" or "python"."""
    items = []
    pages = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs",
                                                                                 "*.md")))
    for page in pages:
        text = open(page, encoding="utf-8").read()
        name = os.path.relpath(page, source)
        blocks = []
        for m in re.finditer(r"^```(sh|bash|python)\n(.*?)^```", text, re.S | re.M):
            line = text.count("\n", 0, m.start()) + 2
            blocks.append((m.start(), m.end()))
            if m.group(1) == "python":
                items.append(("%s:%d" % (name, line), "python", m.group(2)))
                continue
            pending = ""
            for k, raw in enumerate(m.group(2).splitlines()):
                if raw.rstrip().endswith("\\"):
                    pending += raw.rstrip()[:-1] + " "
                    continue
                command = strip_comment(pending + raw)
                pending = ""
                if command:
                    items.append(("%s:%d" % (name, line + k), "sh", command))
        # commands quoted in the text, outside the blocks
        for m in re.finditer(r"`((?:build/)?pericontact (?:solve|sweep|compare|stress|design(?: map)?) "
                             r"examples/[^`]+)`", text):
            if any(a <= m.start() < b for a, b in blocks):
                continue
            items.append(("%s:%d" % (name, text.count("\n", 0, m.start()) + 1), "sh",
                          m.group(1)))
    for case in sorted(glob.glob(os.path.join(source, "examples", "*.toml"))):
        for k, raw in enumerate(open(case, encoding="utf-8").read().splitlines()):
            m = re.match(r"#\s*(?:Run:)?\s*(pericontact (?:solve|sweep|compare|stress|design(?: map)?) "
                         r"examples/\S+\.toml.*?)(?:\s{2,}\(.*)?$", raw)
            if m:
                items.append(("%s:%d" % (os.path.relpath(case, source), k + 1), "sh",
                              m.group(1)))
    return items


def skipped(command):
    for pattern, why in SKIPPED:
        if pattern.search(command):
            return why
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source")
    parser.add_argument("build")
    parser.add_argument("--list", action="store_true", help="list the commands, run nothing")
    args = parser.parse_args(argv)
    source, build = os.path.abspath(args.source), os.path.abspath(args.build)
    items = collect(source)
    if args.list:
        for where, kind, text in items:
            why = skipped(text) if kind == "sh" else None
            print("%-28s %s%s" % (where, "[%s] " % why if why else "", text.splitlines()[0]))
        return 0
    failures, ran, start = [], 0, time.monotonic()
    with tempfile.TemporaryDirectory(prefix="pericontact-docs-") as scratch:
        os.symlink(os.path.join(source, "examples"), os.path.join(scratch, "examples"))
        os.symlink(build, os.path.join(scratch, "build"))
        bin_dir = os.path.join(scratch, ".bin")
        os.mkdir(bin_dir)
        os.symlink(os.path.join(build, "pericontact"), os.path.join(bin_dir, "pericontact"))
        env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""),
                   PYTHONPATH=os.path.join(build, "python"), OMP_WAIT_POLICY="PASSIVE",
                   MPLBACKEND="Agg")
        for where, kind, text in items:
            if kind == "sh" and skipped(text):
                continue
            ran += 1
            began = time.monotonic()
            if kind == "sh":
                done = subprocess.run(["bash", "-c", text], cwd=scratch, env=env,
                                      capture_output=True, text=True)
                code, err = done.returncode, done.stderr
            else:
                script = "import pericontact as pc\nimport numpy as np\n" + text
                done = subprocess.run([sys.executable, "-c", script], cwd=scratch, env=env,
                                      capture_output=True, text=True)
                code, err = done.returncode, done.stderr
            seconds = time.monotonic() - began
            print("%-28s exit %d  %5.1f s  %s" % (where, code, seconds,
                                                  text.strip().splitlines()[0][:80]), flush=True)
            if code != 0:
                failures.append((where, text, code, err))
    print("\n%d commands run in %.0f s" % (ran, time.monotonic() - start))
    for where, text, code, err in failures:
        print("\nFAILED %s (exit %d): %s\n%s" % (where, code, text.strip(),
                                                 "\n".join(err.strip().splitlines()[-8:])))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
