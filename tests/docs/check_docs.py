#!/usr/bin/env python3
"""Holds README.md and docs/ to the programs: every command-line option they mention exists in
that program's --help, and every relative link (file, folder, #anchor) resolves.

  check_docs.py --root DIR --program NAME=PATH ... [FILE.md ...]
      checks DIR/README.md and every DIR/docs/**/*.md (or the files named), and the paths
      DIR/Rapport.txt names; exit 0 when all hold, 1 with one line per problem (file:line: what).
  check_docs.py --self-test
      runs the checker over small made-up trees with made-up programs: a correct one must pass,
      and each broken one must be refused for its own reason.

Which program an option belongs to (options are only ever read inside `code`):
  - a command: a fenced line or a `code span` whose first word, after VAR=value assignments
    and `env [-u NAME]`, is a program (`tp3-dump --bench`, `build/tp3 --present shm`), or any
    word that is a path ending in /PROGRAM (`xvfb-run -a build/tp3 --soak 10`): the options
    after it, up to `&&`, `||`, `;`, ` | ` or a `#` comment, are that program's;
  - a code span or fenced line that starts with an option (`--size WxH`): the program named by
    the nearest enclosing heading that names exactly one program ("### tp3-dump (headless)");
    with no such heading it is a problem (write `program --option` instead);
  - an option that every program declares (`--help`) may be written alone anywhere;
  - a command of any other program (`cmake --build build`, `ctest -L window`) is not checked;
  - an option written outside code is a problem (it could not be told apart from prose).
A path of the source tree written in code (`engine/render/layers.cpp`, `shaders/layers*.glsl`),
or anywhere in Rapport.txt, must exist: a file that moves takes its mentions with it.
An option is in a program's --help when the help's usage line shows `[--name` or one of its
option lines starts with it (so an option merely mentioned in another option's text, such as
tp3's "as written by tp3-dump --state-out", does not count).
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

PROGRAMS = ("tp3", "tp3-dump", "tp3-bench", "tp3-make-figures", "tp3-make-textures")
OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*)")
FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
INLINE_LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE_LINK = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
HTML_COMMENT = re.compile(r"<!--.*?-->", re.S)
# A path from the root of the source tree (build outputs are not in it, so build/ is not here).
TREE_PATH = re.compile(r"(?<![\w./-])((?:engine|shaders|tools|tests|textures|docs|cmake|\.ci|\.github)/[\w./*-]*)")


def help_options(path):
    """The options a program's --help declares (usage line and option lines)."""
    try:
        run = subprocess.run([path, "--help"], capture_output=True, text=True, timeout=60,
                             env=dict(os.environ, DISPLAY=""))
    except OSError as e:
        raise SystemExit(f"check_docs: cannot run {path} --help: {e}")
    if run.returncode != 0:
        raise SystemExit(f"check_docs: {path} --help exited {run.returncode}: {run.stderr.strip()}")
    found = set(re.findall(r"\[(--[a-z][a-z0-9-]*)", run.stdout))
    for line in run.stdout.splitlines():
        m = re.match(r"^\s+(?:-\w,\s*)?(--[a-z][a-z0-9-]*)", line)
        if m:
            found.add(m.group(1))
    if "--help" not in found:
        raise SystemExit(f"check_docs: {path} --help does not look like a help text:\n{run.stdout}")
    return found


def program_of_word(word):
    base = word.rsplit("/", 1)[-1]
    return base if base in PROGRAMS else None


def programs_in_heading(text):
    """The programs a heading names, as words (tp3 in "tp3 (window)", not in "tp3-dump")."""
    words = re.findall(r"[A-Za-z0-9_./-]+", text.replace("`", " "))
    return {p for w in words for p in [program_of_word(w.strip(".,:;()"))] if p}


def split_commands(line):
    """A shell line without its comment, cut into its commands."""
    line = re.sub(r"(^|\s)#.*$", "", line)
    return [c for c in re.split(r"&&|\|\||;|\s\|\s", line) if c.strip()]


def words_of(command):
    try:
        return shlex.split(command)
    except ValueError:  # an unbalanced quote in a fragment: whitespace is good enough
        return command.split()


def classify(command):
    """(program, options) for a command; (None, options) when it starts with options; or
    ('', []) for another program's command."""
    words = words_of(command)
    if not words:
        return "", []
    if words[0].startswith("--"):
        return None, [w.split("=", 1)[0] for w in words if OPTION.fullmatch(w.split("=", 1)[0])]
    i = 0
    while i < len(words) and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*=.*", words[i]):
        i += 1
    if i < len(words) and words[i] == "env":
        i += 1
        while i < len(words) and (words[i].startswith("-") or "=" in words[i]):
            i += 2 if words[i] in ("-u", "--unset") else 1
    start = None
    if i < len(words) and program_of_word(words[i]):
        start = i
    else:
        start = next((j for j, w in enumerate(words) if "/" in w and program_of_word(w)), None)
    if start is None:
        return "", []
    options = [w.split("=", 1)[0] for w in words[start + 1:] if OPTION.fullmatch(w.split("=", 1)[0])]
    return program_of_word(words[start]), options


def slug(text, seen):
    """GitHub's anchor for a heading: its text lower-cased, without punctuation, spaces as
    hyphens; a repeated one gets -1, -2, ..."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = text.replace("`", "").replace("*", "")
    s = re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")
    n = seen.get(s, 0)
    seen[s] = n + 1
    return s if n == 0 else f"{s}-{n}"


def anchors_of(path, cache):
    if path not in cache:
        seen, found, fenced = {}, set(), False
        with open(path, encoding="utf-8") as f:
            for line in f:
                if FENCE.match(line):
                    fenced = not fenced
                    continue
                m = None if fenced else HEADING.match(line)
                if m:
                    found.add(slug(m.group(2), seen))
        cache[path] = found
    return cache[path]


class Checker:
    def __init__(self, root, programs):
        self.root = os.path.abspath(root)
        self.programs = programs  # name -> set of options from --help
        self.problems = []
        self.checked = {p: 0 for p in PROGRAMS}
        self.links = 0
        self.checked_shared = 0  # options every program has, written alone
        self.paths = 0
        self.anchor_cache = {}

    def problem(self, where, text):
        self.problems.append(f"{where}: {text}")

    def check_option(self, where, program, option, via):
        if program not in self.programs:
            self.problem(where, f"`{option}` is {program}'s ({via}), but no {program} was given to "
                                f"the checker (--program {program}=PATH)")
            return
        self.checked[program] += 1
        if option not in self.programs[program]:
            self.problem(where, f"`{option}` ({via}) is not an option of {program}: "
                                f"`{program} --help` does not list it")

    def check_command(self, where, command, section_programs):
        program, options = classify(command)
        if program == "":
            return
        if program is None:
            shared = set.intersection(*self.programs.values()) if self.programs else set()
            for option in [o for o in options if o in shared]:
                self.checked_shared += 1
            options = [o for o in options if o not in shared]
            if not options:
                return
            if len(section_programs) != 1:
                named = ", ".join(sorted(section_programs)) or "none"
                for option in options:
                    self.problem(where, f"`{option}`: which program? The headings above name "
                                        f"{named}; write it as `PROGRAM {option}`")
                return
            program = next(iter(section_programs))
            via = f"under a heading about {program}"
        else:
            via = f"in a {program} command"
        for option in options:
            self.check_option(where, program, option, via)

    def check_paths(self, where, text):
        for path in TREE_PATH.findall(text):
            path = path.rstrip(".")
            self.paths += 1
            full = os.path.join(self.root, path)
            if not (glob.glob(full) if "*" in path else os.path.exists(full)):
                self.problem(where, f"`{path}` does not exist in the source tree")

    def check_link(self, where, source, target):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("//"):
            return  # a URL, mailto:...
        self.links += 1
        path, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(source), path)) if path else source
        if not os.path.exists(resolved):
            self.problem(where, f"link `{target}`: {os.path.relpath(resolved, self.root)} does not exist")
            return
        if anchor:
            if os.path.isdir(resolved) or not resolved.endswith(".md"):
                self.problem(where, f"link `{target}`: an anchor into something that is not Markdown")
            elif anchor not in anchors_of(resolved, self.anchor_cache):
                self.problem(where, f"link `{target}`: {os.path.relpath(resolved, self.root)} has no "
                                    f"heading whose anchor is #{anchor}")

    def check_file(self, path):
        rel = os.path.relpath(path, self.root)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        # Comments are blanked, keeping the lines, so that line numbers stay true.
        text = HTML_COMMENT.sub(lambda m: "\n" * m.group(0).count("\n"), text)
        headings = []  # (level, programs named)
        fenced = False
        for number, line in enumerate(text.splitlines(), 1):
            where = f"{rel}:{number}"
            section = next((p for _, p in reversed(headings) if p), set())
            if FENCE.match(line):
                fenced = not fenced
                continue
            if fenced:
                for command in split_commands(line.strip().removeprefix("$ ")):
                    self.check_command(where, command, section)
                self.check_paths(where, line)
                continue
            m = HEADING.match(line)
            if m:
                level = len(m.group(1))
                headings = [h for h in headings if h[0] < level] + [(level, programs_in_heading(m.group(2)))]
                section = next((p for _, p in reversed(headings) if p), set())
            for span in CODE_SPAN.finditer(line):
                for command in split_commands(span.group(2)):
                    self.check_command(where, command, section)
                self.check_paths(where, span.group(2))
            prose = CODE_SPAN.sub(" ", line)
            for target in INLINE_LINK.findall(prose):
                self.check_link(where, path, target)
            ref = REFERENCE_LINK.match(prose)
            if ref:
                self.check_link(where, path, ref.group(1))
            for option in OPTION.findall(INLINE_LINK.sub(" ", prose)):
                self.problem(where, f"`{option}` outside code: write it in a command or in backticks")


    def check_text_file(self, path):
        """A plain-text file (Rapport.txt): only the paths it names."""
        rel = os.path.relpath(path, self.root)
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                self.check_paths(f"{rel}:{number}", line)


def default_files(root):
    files = [os.path.join(root, "README.md")]
    for folder, _, names in os.walk(os.path.join(root, "docs")):
        files += [os.path.join(folder, n) for n in sorted(names) if n.endswith(".md")]
    report = os.path.join(root, "Rapport.txt")
    return sorted(files) + ([report] if os.path.exists(report) else [])


def run(root, program_paths, files=None, require_every_program=True, out=sys.stdout):
    programs = {name: help_options(path) for name, path in program_paths.items()}
    checker = Checker(root, programs)
    files = files or default_files(checker.root)
    for path in files:
        if path.endswith(".md"):
            checker.check_file(os.path.abspath(path))
        else:
            checker.check_text_file(os.path.abspath(path))
    if require_every_program:
        for name in program_paths:
            if checker.checked[name] == 0:
                checker.problem("docs", f"no option of {name} was found anywhere: the checker is "
                                        f"reading nothing (or the docs never show {name} in use)")
    for p in checker.problems:
        print(p, file=out)
    counts = ", ".join(f"{n} {c}" for n, c in checker.checked.items() if n in program_paths)
    print(f"check_docs: {len(files)} files, {sum(checker.checked.values())} option mentions "
          f"({counts}; and {checker.checked_shared} of options every program has), "
          f"{checker.links} relative links, {checker.paths} paths; {len(checker.problems)} problems",
          file=out)
    return checker.problems


# ---- self-test ----

FAKE_HELP = {
    "tp3": "usage: tp3 [--size WxH] [--present auto|swapchain|shm] [--help]\n\nOptions:\n"
           "  -h,--help             this text\n  --size WxH            window size\n"
           "  --present auto|shm    how frames reach the window\n"
           "  --state FILE.json     as written by tp3-dump --state-out\n",
    "tp3-dump": "usage: tp3-dump [--out FILE.png] [--state-out FILE] [--help]\n\nOptions:\n"
                "  -h,--help             this text\n  --out FILE.png        where\n"
                "  --state-out FILE      the state\n  --bench               tables\n",
}

GOOD = """# Demo

![a picture](pic.png) and [the other page](other.md#the-window-tp3), [a folder](sub/),
[same page](#demo), [a URL](https://example.org/--not-an-option).

```sh
build/tp3 --size 320x240 --present shm   # a comment --ignored
MESA_SHADER_CACHE_DISABLE=true build/tp3-dump --bench && cmake --build build --target tp3
env -u DISPLAY build/tp3 --size 9x9 | head
xvfb-run -a -s "-screen 0 1920x1280x24" build/tp3 --present auto
```

`cmake --build build --parallel`, `ctest --test-dir build -L docs` and `tp3-dump --out a.png`;
every program has `--help`. The code: `tools/a.cpp`, `tools/b*.h`, `build/not-checked.png`.

## tp3-dump (headless)

`--out FILE.png`, `--state-out FILE.json`.
"""
OTHER = "# Other\n\n## The window (tp3)\n\n`--size WxH`\n\n## The window (tp3)\n"

BROKEN = {
    "an option the program lacks": ("`tp3 --frobnicate`\n", "`--frobnicate` (in a tp3 command) is not an option of tp3"),
    "another program's option under a heading": ("## tp3\n\n`--out x.png`\n", "`--out` (under a heading about tp3) is not an option of tp3"),
    "an option only mentioned in another's help text": ("`tp3 --state-out f`\n", "`--state-out` (in a tp3 command) is not an option of tp3"),
    "a fenced command's option": ("```\nbuild/tp3-dump --out a.png --size 3x3\n```\n", "`--size` (in a tp3-dump command) is not an option of tp3-dump"),
    "an option no heading attributes": ("## Lighting\n\n`--size 3x3`\n", "`--size`: which program?"),
    "a heading that names two programs": ("## tp3 and tp3-dump\n\n`--size 3x3`\n", "`--size`: which program?"),
    "an option in prose": ("Run it with --size 3x3.\n", "`--size` outside code"),
    "a missing file": ("[gone](missing.md)\n", "link `missing.md`: missing.md does not exist"),
    "a missing anchor": ("[there](other.md#no-such-heading)\n", "other.md has no heading whose anchor is #no-such-heading"),
    "a missing anchor in the same file": ("# Top\n\n[here](#bottom)\n", "has no heading whose anchor is #bottom"),
    "a repeated heading's anchor": ("[twice](other.md#the-window-tp3-2)\n", "has no heading whose anchor is #the-window-tp3-2"),
    "a path that moved": ("`tools/gone.cpp`\n", "`tools/gone.cpp` does not exist in the source tree"),
    "a glob that matches nothing": ("```\nshaders/*.frag\n```\n", "`shaders/*.frag` does not exist"),
    "a program the checker was not given": ("`tp3-bench --quick`\n", "no tp3-bench was given to the checker"),
}


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        paths = {}
        for name, text in FAKE_HELP.items():
            paths[name] = os.path.join(tmp, name)
            with open(paths[name], "w") as f:
                f.write("#!/bin/sh\ncat <<'EOF'\n" + text + "EOF\n")
            os.chmod(paths[name], 0o755)
        os.makedirs(os.path.join(tmp, "sub"))
        os.makedirs(os.path.join(tmp, "tools"))
        os.makedirs(os.path.join(tmp, "shaders"))
        for name in ("tools/a.cpp", "tools/b1.h"):
            open(os.path.join(tmp, name), "w").close()
        for name, text in (("pic.png", ""), ("other.md", OTHER), ("good.md", GOOD)):
            with open(os.path.join(tmp, name), "w") as f:
                f.write(text)

        class Sink:
            text = ""

            def write(self, s):
                Sink.text += s

        Sink.text = ""
        if run(tmp, paths, [os.path.join(tmp, "good.md")], out=Sink()):
            failures.append("the correct tree was refused:\n" + Sink.text)
        elif "8 option mentions (tp3 4, tp3-dump 4; and 1 of options every program has)" not in Sink.text or "4 relative links, 2 paths" not in Sink.text:
            failures.append("the correct tree was not read in full:\n" + Sink.text)
        for case, (text, expected) in BROKEN.items():
            path = os.path.join(tmp, "broken.md")
            with open(path, "w") as f:
                f.write(text)
            Sink.text = ""
            found = run(tmp, paths, [path], require_every_program=False, out=Sink())
            if not any(expected in p for p in found):
                failures.append(f"{case}: expected a problem containing {expected!r}, got:\n{Sink.text}")
            elif len(found) != 1:
                failures.append(f"{case}: expected one problem, got:\n{Sink.text}")
    for f in failures:
        print("self-test:", f)
    print(f"check_docs self-test: {len(BROKEN) + 1 - len(failures)} of {len(BROKEN) + 1} cases as expected")
    return not failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", help="the source tree (README.md, docs/)")
    parser.add_argument("--program", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("files", nargs="*")
    args = parser.parse_args()
    if args.self_test:
        return 0 if self_test() else 1
    if not args.root:
        parser.error("--root is required")
    paths = {}
    for p in args.program:
        name, sep, path = p.partition("=")
        if not sep or name not in PROGRAMS:
            parser.error(f"--program {p}: expected NAME=PATH with NAME one of {', '.join(PROGRAMS)}")
        paths[name] = path
    return 1 if run(args.root, paths, args.files or None) else 0


if __name__ == "__main__":
    sys.exit(main())
