#!/usr/bin/env python3
"""Runs the commands shown in the project's README files, so a documented command cannot break
unnoticed. Every line of a fenced block (``` ... ```) in a tracked README.md that starts with a
program of the project is one of:

  example   a command without placeholders: run verbatim (binaries from --bin, data/ linked to
            the volumes, outputs into a scratch directory); it must exit 0 and write its --out;
            `tvr view` runs headless (Xvfb) with --screenshot and --frames 1 added
  synopsis  a usage line with placeholders (SOURCE, FILE, [..], a|b): every --flag it names
            must be in that program's --help
  make      `make TARGET`: TARGET must be a rule of the Makefile (not run: the demo and the
            whole test suite are their own targets)
A block that begins "Usage: tvr" must equal `tvr --help` word for word.

  readme_commands.py --top DIR --data DIR --scratch DIR --bin NAME=PATH ...   (e.g. tvr=build/ref/tvr)
Prints one line per command and "N passed, N failed"; exits 1 if any failed.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--top", required=True)
ap.add_argument("--data", required=True)
ap.add_argument("--scratch", required=True)
ap.add_argument("--bin", action="append", default=[], help="NAME=PATH of a program")
args = ap.parse_args()
top = os.path.abspath(args.top)
bins = dict(b.split("=", 1) for b in args.bin)
# How a README names each program: build/ref/tvr, build/tb/tvr-sim, or the bare name.
aliases = {}
for name, path in bins.items():
    for spelt in (name, "build/ref/" + name, "build/tb/" + name):
        aliases[spelt] = os.path.abspath(path)

readmes = subprocess.run(["git", "-C", top, "ls-files", "*README.md", "README.md"], stdout=subprocess.PIPE,
                         text=True, check=True).stdout.split()
readmes = sorted(set(readmes))

PLACEHOLDER = re.compile(r"^[A-Z][A-Z0-9_]*([:.=\[].*)?$|[\[\]|]|\.\.\.")


def blocks(path):
    """(first line number, lines) of each fenced block."""
    out, cur, start = [], None, 0
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("```"):
                if cur is None:
                    cur, start = [], n + 1
                else:
                    out.append((start, cur))
                    cur = None
            elif cur is not None:
                cur.append(line.rstrip("\n"))
    return out


def commands(lines, start):
    """Joins backslash continuations; drops trailing '# comments'; a run of 3 or more spaces
    separates columns (two commands side by side, or a command and its description)."""
    i = 0
    while i < len(lines):
        n = start + i
        text = lines[i]
        while text.endswith("\\") and i + 1 < len(lines):
            i += 1
            text = text[:-1] + " " + lines[i].strip()
        i += 1
        text = re.sub(r"\s+#.*$", "", text).strip()
        for column in re.split(r"\s{3,}", text):
            if column:
                yield n, column


def run(argv, **kw):
    """subprocess.run, or a result with exit 127 and a message when the program is not there."""
    try:
        return subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    except OSError as e:
        return subprocess.CompletedProcess(argv, 127, "cannot run %s: %s (is it built?)" % (argv[0], e.strerror))


def help_text(prog):
    return run([aliases[prog], "--help"]).stdout


passed, failed = 0, 0
scratch = os.path.abspath(args.scratch)
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(os.path.join(scratch, "out"))
os.symlink(os.path.abspath(args.data), os.path.join(scratch, "data"))
makefile = open(os.path.join(top, "Makefile")).read()


def report(ok, where, kind, text, why=""):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
    print("%s %-9s %s: %s%s" % ("ok  " if ok else "FAIL", kind, where, text, ("\n       " + why) if why else ""))


for readme in readmes:
    for start, lines in blocks(os.path.join(top, readme)):
        if lines and lines[0].startswith("Usage: tvr "):
            want = help_text("tvr").rstrip("\n").split("\n")
            report(lines == want, "%s:%d" % (readme, start), "help", "the block equals `tvr --help`",
                   "" if lines == want else "first difference: README %r, tvr %r" % next(
                       ((a, b) for a, b in zip(lines + [""] * len(want), want + [""] * len(lines)) if a != b), ("", "")))
            continue
        for n, text in commands(lines, start):
            where = "%s:%d" % (readme, n)
            words = text.split()
            prog = words[0]
            if prog == "make":
                targets = words[1:] or ["all"]
                missing = [t for t in targets if not re.search(r"^%s\s*:" % re.escape(t), makefile, re.M)]
                report(not missing, where, "make", text, "no Makefile rule for %s" % missing if missing else "")
                continue
            if prog not in aliases:
                if re.match(r"^(build/(ref|tb)/)?tvr(-[a-z0-9-]+)?$", prog):
                    report(False, where, "program", text, "%s is not among the programs given (--bin)" % prog)
                continue  # not a command line (pseudo-code, diagrams, register lists)
            if any(PLACEHOLDER.search(w) for w in words[1:]):
                known = help_text(prog)
                flags = sorted(set(re.findall(r"--[a-z][a-z0-9-]*", text)))
                unknown = [f for f in flags if not re.search(r"(^|\s)%s(\s|=|$)" % re.escape(f), known, re.M)]
                report(not unknown, where, "synopsis", text, "not in %s --help: %s" % (prog, unknown) if unknown else "")
                continue
            argv = [aliases[prog]] + shlex.split(text)[1:]
            if argv[1:2] == ["view"]:
                # The window runs headless under Xvfb and must write a screenshot of one frame.
                argv += ["--screenshot", "out/view-%d.png" % n, "--frames", "1"]
                if not os.environ.get("DISPLAY"):
                    argv = ["xvfb-run", "-a"] + argv
            outs = [argv[i + 1] for i, a in enumerate(argv[:-1])
                    if a in ("--out", "--depth-out", "--base-plane-out", "--screenshot")]
            for o in outs:
                if os.path.exists(os.path.join(scratch, o)):
                    os.remove(os.path.join(scratch, o))
            r = run(argv, cwd=scratch)
            missing = [o for o in outs if not os.path.exists(os.path.join(scratch, o)) or
                       os.path.getsize(os.path.join(scratch, o)) == 0]
            ok = r.returncode == 0 and not missing
            why = "" if ok else "exit %d%s: %s" % (r.returncode, ", no %s" % missing if missing else "", r.stdout.strip()[-400:])
            report(ok, where, "example", text, why)

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed or passed == 0 else 0)
