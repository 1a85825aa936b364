#!/usr/bin/python3
"""Runs every runnable snippet of README.md and docs/*.md.

Usage: run_doc_snippets.py SARBENCH SOURCE_DIR [PAGE...]

A fenced block whose info string starts with `sh runnable` or
`json runnable` is runnable (docs/index.md, "Runnable snippets"); every
other block is an example only. Each page gets a fresh working directory
holding the repository's scenarios/ (and its areas/ and sarenv/ beside
them, so a scenario snippet finds its data files as a shipped scenario
does), with the directory of SARBENCH first on PATH. The page's runnable
blocks then run in order in that directory:

- `json runnable [file=NAME] [validate-only]`: a whole scenario, saved as
  NAME (default snippet-<n>.json), checked with `sarbench validate` and,
  unless validate-only, run with `sarbench run --seeds 1 --quiet` into a
  scratch directory;
- `sh runnable`: a bash script (set -euo pipefail), which sees what the
  page's earlier blocks wrote.

Any failing block fails the test; the output names the page, the line of
the block and the block's output.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(```+|~~~+)\s*(.*)$")


def blocks(path):
    """Yields (line, language, options, text) of every runnable block."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        fence, info = m.group(1), m.group(2).split()
        start = i + 1
        j = start
        while j < len(lines) and not lines[j].startswith(fence):
            j += 1
        if len(info) >= 2 and info[1] == "runnable":
            yield start, info[0], info[2:], "\n".join(lines[start:j]) + "\n"
        i = j + 1


def workdir(source, tmp, page):
    d = os.path.join(tmp, re.sub(r"[^A-Za-z0-9_.-]", "_", page))
    os.makedirs(d)
    scenarios = os.path.join(source, "scenarios")
    os.symlink(scenarios, os.path.join(d, "scenarios"))
    for name in os.listdir(scenarios):
        if os.path.isdir(os.path.join(scenarios, name)):
            os.symlink(os.path.join(scenarios, name), os.path.join(d, name))
    return d


def run(cmd, cwd, env, stdin=None):
    p = subprocess.run(cmd, cwd=cwd, env=env, input=stdin, text=True,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
    return p.returncode, p.stdout


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    sarbench = os.path.abspath(sys.argv[1])
    source = os.path.abspath(sys.argv[2])
    pages = sys.argv[3:] or (["README.md"] + sorted(
        os.path.join("docs", p) for p in os.listdir(os.path.join(source, "docs")) if p.endswith(".md")))
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(sarbench) + os.pathsep + env.get("PATH", "")
    env["SARBENCH_PROGRESS_INTERVAL"] = "3600"
    failures = 0
    count = 0
    tmp = tempfile.mkdtemp(prefix="sarbench-doc-snippets-")
    try:
        for page in pages:
            path = os.path.join(source, page)
            d = None
            for n, (line, lang, opts, text) in enumerate(blocks(path), 1):
                if d is None:
                    d = workdir(source, tmp, page)
                count += 1
                where = f"{page}:{line}"
                t0 = time.monotonic()
                if lang == "json":
                    name = next((o[5:] for o in opts if o.startswith("file=")), f"snippet-{n}.json")
                    with open(os.path.join(d, name), "w", encoding="utf-8") as f:
                        f.write(text)
                    rc, out = run([sarbench, "validate", name], d, env)
                    if rc == 0 and "validate-only" not in opts:
                        scratch = os.path.join(tmp, "runs", f"{os.path.basename(page)}-{n}")
                        rc, out2 = run([sarbench, "run", name, "--seeds", "1", "--quiet", "--out", scratch], d, env)
                        out += out2
                elif lang == "sh":
                    rc, out = run(["bash", "-c", "set -euo pipefail\n" + text], d, env)
                else:
                    rc, out = 1, f"unknown runnable language '{lang}' (sh or json)\n"
                took = time.monotonic() - t0
                if rc == 0:
                    print(f"ok    {where} ({lang}, {took:.1f} s)")
                else:
                    failures += 1
                    print(f"FAIL  {where} ({lang}, exit {rc}, {took:.1f} s)\n--- block:\n{text}--- output:\n{out}---")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if count == 0:
        print("FAIL: no runnable snippets found")
        return 1
    print(f"{count - failures} of {count} runnable snippets ran")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
