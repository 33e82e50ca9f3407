#!/usr/bin/python3
"""Checks that every `build/formation CMD` synopsis in README.md names exactly CMD's flags.

A synopsis is a line of a fenced code block that starts with `build/formation CMD`, with the
indented lines that continue it, and that puts its optional flags in brackets. Its flags (every `--word`) must be the
flags that `build/formation CMD --help` lists, --help aside: none missing, none that the command
does not take. Every subcommand that `build/formation --help` lists needs a synopsis, and a
synopsis may not name a subcommand that does not exist. A transcript (`$ build/formation run`) or
an example (`build/formation run --gains 2,2,2.5,4`) is not a synopsis (see `is_synopsis`).

    scripts/docs_synopsis.py [--build DIR]              exit 1, listing each difference
    scripts/docs_synopsis.py [--build DIR] --self-test  show that a stale synopsis fails (the twin)
"""

import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")
# `build/formation --help`: "  run    Fly a fleet ..." under "Subcommands:".
SUBCOMMAND = re.compile(r"^  ([a-z]+)\s{2,}\S")
# `build/formation CMD --help`: "  --model TEXT=...", "  -h,--help", "  --n INT REQUIRED".
HELP_FLAG = re.compile(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)(.*)$")


def help_text(binary, args):
    result = subprocess.run([binary] + args, text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, check=False)
    if result.returncode != 0:
        sys.exit(f"docs_synopsis: '{binary} {' '.join(args)}' exited {result.returncode}:\n"
                 f"{result.stdout}")
    return result.stdout


def subcommands(binary):
    lines = help_text(binary, ["--help"]).split("\n")
    start = next(i for i, line in enumerate(lines) if line.startswith("Subcommands:"))
    return [m.group(1) for line in lines[start + 1:] if (m := SUBCOMMAND.match(line))]


def help_flags(binary, command):
    """(every flag of CMD but --help, the required ones)."""
    flags, required = set(), set()
    for line in help_text(binary, [command, "--help"]).split("\n"):
        m = HELP_FLAG.match(line)
        if m and m.group(1) != "--help":
            flags.add(m.group(1))
            if "REQUIRED" in m.group(2):
                required.add(m.group(1))
    return flags, required


def synopses(text):
    """(line number, command, the synopsis' text) of every `build/formation CMD` line of a fenced
    block, continuation lines joined."""
    found = []
    lines = text.split("\n")
    fenced = False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            fenced = not fenced
            i += 1
            continue
        m = re.match(r"^build/formation ([a-z]+)\b(.*)$", line) if fenced else None
        if not m:
            i += 1
            continue
        number, command, body = i + 1, m.group(1), m.group(2)
        i += 1
        while i < len(lines) and lines[i].startswith((" ", "\t")) and lines[i].strip():
            body += " " + lines[i].strip()
            i += 1
        found.append((number, command, body))
    return found


def is_synopsis(body, required):
    """A synopsis puts every optional flag in brackets (at least one): outside them only the
    required flags (`--n N`, `--out FILE.xml`) may appear. A line such as `run --gains 2,2,2.5,4`
    is an example."""
    outside = FLAG.findall(re.sub(r"\[[^\]]*\]", " ", body))
    return "[--" in body and all(flag in required for flag in outside)


def differences(text, commands, flags_of):
    """The differences between the README text and the commands' --help, one line each."""
    problems = []
    seen = set()
    for number, command, body in synopses(text):
        if command not in commands:
            problems.append(f"README.md:{number}: build/formation {command}: no such subcommand "
                            f"(build/formation --help lists {', '.join(commands)})")
            continue
        flags, required = flags_of(command)
        if not is_synopsis(body, required):
            continue
        seen.add(command)
        named = set(FLAG.findall(body))
        for flag in sorted(flags - named):
            problems.append(f"README.md:{number}: build/formation {command}: the synopsis lacks "
                            f"{flag} (in '{command} --help')")
        for flag in sorted(named - flags):
            problems.append(f"README.md:{number}: build/formation {command}: the synopsis names "
                            f"{flag}, which '{command} --help' does not list")
    for command in commands:
        if command not in seen:
            problems.append(f"README.md: build/formation {command}: no synopsis")
    return problems


def self_test(binary, text, commands, flags_of):
    """The twin: the README as committed passes; with one flag taken out of a synopsis, with a
    flag the command does not take added to one, and with a subcommand that does not exist, it
    fails."""
    if differences(text, commands, flags_of):
        sys.exit("docs_synopsis: --self-test: the committed README fails; run the check first")
    stale = {
        "a synopsis missing a flag": text.replace(" [--telemetry-rate 100]", "", 1),
        "a synopsis with a misspelt flag": text.replace("[--telemetry-rate ", "[--telemetry-rat ", 1),
        "a synopsis with a flag the command does not take":
            text.replace("build/formation run [", "build/formation run [--fast] [", 1),
        "a subcommand that does not exist":
            text.replace("build/formation plot ", "build/formation plots ", 1),
    }
    for what, changed in stale.items():
        if changed == text:
            sys.exit(f"docs_synopsis: --self-test: could not make {what} (README changed?)")
        if not differences(changed, commands, flags_of):
            sys.exit(f"docs_synopsis: --self-test: {what} passed the check")
    print("docs_synopsis: --self-test: a missing, misspelt or unknown flag and an unknown "
          "subcommand are caught")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build folder")
    parser.add_argument("--self-test", action="store_true",
                        help="show that the check fails on a stale synopsis")
    args = parser.parse_args()
    binary = os.path.join(os.path.abspath(args.build), "formation")
    if not os.access(binary, os.X_OK):
        sys.exit(f"docs_synopsis: --build: no executable {binary} (build it first)")
    text = open(os.path.join(ROOT, "README.md")).read()
    commands = subcommands(binary)
    cache = {}

    def flags_of(command):
        if command not in cache:
            cache[command] = help_flags(binary, command)
        return cache[command]

    if args.self_test:
        self_test(binary, text, commands, flags_of)
        return
    problems = differences(text, commands, flags_of)
    for problem in problems:
        print(problem)
    if problems:
        sys.exit(f"docs_synopsis: {len(problems)} differences between README.md's synopses and "
                 "the commands' --help")
    print(f"docs_synopsis: README.md has a synopsis of each of the {len(commands)} subcommands, "
          "naming exactly the flags of its --help")


if __name__ == "__main__":
    main()
