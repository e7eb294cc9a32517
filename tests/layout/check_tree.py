#!/usr/bin/env python3
"""Three rules of the tree. No source file is over MAX_LINES lines. No template holds C logic (if, for, while,
switch: the runtime's). Every repository path the prose names exists: README.md, BENCHMARKS.md, docs/ and the
comments of the sources are read for (a) paths under one of the repository's top-level folders and (b) bare file names of
source kinds (foo.h, bar.cpp, …), and each must name something in the tree — or, for a bare name, a file the
build generates (listed below with where it comes from). Globs (emit*.cpp), braces (link_frame.{h,c}) and
placeholders (<prefix>.h, NAME.elf) match as patterns.

    check_tree.py REPO_ROOT        exit 1 with FILE:LINE: what is wrong, for every break of a rule
    check_tree.py --self-test      the rules fail on a tree made to break each of them
"""
import fnmatch
import tempfile
import os
import re
import subprocess
import sys

MAX_LINES = 600
TEMPLATE_LOGIC = re.compile(r"\b(if|for|while|switch)\s*\(")
SOURCE_FILE = re.compile(r"\.(h|c|cpp|py|mustache|cmake|proto|sh)$|(^|/)CMakeLists\.txt$")
TOP = ("generator", "templates", "runtime", "protocol", "firmware", "visionpc", "examples", "tests", "cmake",
       "scripts", "docs", ".ci")
SOURCE_EXT = ("h", "c", "cpp", "py", "mustache", "cmake", "proto", "options", "ld")
# Files the build or a run makes (not in the tree), by the name the prose uses.
GENERATED = {
    "magmpc_link.pb.h", "magmpc_link.pb.c",  # nanopb, protocol/CMakeLists.txt
    "magmpc_link_pb2.py", "_limits.py",      # protoc and cmake/MagmpcPythonLimits.cmake
    "pb_encode.c", "pb_decode.c", "pb_common.c", "pb.h", "pb_encode.h", "pb_decode.h",  # nanopb's runtime (.deps)
}
# Names of another project's files or of the user's that the prose cites as examples.
FOREIGN = {"my_spec.yaml", "ref.csv", "run.jsonl", "run.png", "main.c", "my_robot.yaml", "my_tracker.py",
           "options.h", "stdint.h", "stddef.h", "math.h", "float.h", "string.h", "limits.h", "stdio.h",
           "stdlib.h", "osqp.h", "hpipm.h", "daqp.h", "api.h", "setup.py", "ldl.h",  # SuiteSparse's LDL
           "file.cpp", "a.mustache", "b.mustache"}  # a usage line's placeholders

PATH_RE = re.compile(r"(?<![\w./-])((?:%s)/[\w.*{},<>/-]*[\w*}>])" % "|".join(re.escape(t) for t in TOP))
# A runtime header as its users include it: magmpc/qp/problem.h is runtime/include/magmpc/qp/problem.h.
RUNTIME_RE = re.compile(r"(?<![\w./-])(magmpc/[\w/{},*]*\.h)(?![\w])")
NAME_RE = re.compile(r"(?<![\w./<>{}*-])([\w<>*{},-][\w<>*{},.-]*\.(?:%s))(?!\w|\.\w)" % "|".join(SOURCE_EXT))


def tracked(root):
    """The tree's files: tracked, and new ones git does not ignore (a local run before the commit)."""
    out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"],
                         capture_output=True, text=True, check=True).stdout
    return sorted({l for l in out.splitlines() if l and os.path.exists(os.path.join(root, l))})


def to_pattern(p):
    """A prose path as an fnmatch pattern: {a,b} → both, <x> and upper-case words → *."""
    alts = [re.sub(r"\{\{[^{}]*\}\}|\{[^{},]*\}", "*", p)]  # {{prefix}}, {mode}: placeholders
    while any("{" in a for a in alts):
        nxt = []
        for a in alts:
            m = re.search(r"\{([^{}]*)\}", a)
            if not m:
                nxt.append(a)
                continue
            for opt in m.group(1).split(","):
                nxt.append(a[:m.start()] + opt + a[m.end():])
        alts = nxt
    pats = []
    for a in alts:
        a = re.sub(r"\{\{[^{}]*\}\}|\{[^{},]*\}|<[^<>]*>", "*", a)
        a = re.sub(r"\b[A-Z][A-Z0-9_]*[A-Z0-9](?=[._/])", "*", a)  # NAME.elf, FOO_bar
        pats.append(a)
    return pats


def comment_lines(path, text):
    """(line number, text) of the comments of a source file, the whole text of a document."""
    ext = os.path.splitext(path)[1]
    lines = text.splitlines()
    if ext in (".md",):
        return list(enumerate(lines, 1))
    out = []
    if ext in (".py", ".cmake", ".sh", ".yaml", ".txt", "") or path.endswith("CMakeLists.txt") or path.startswith(".ci/"):
        in_doc = False
        for i, l in enumerate(lines, 1):
            s = l.strip()
            if ext == ".py" and s.count('"""') % 2 == 1:
                out.append((i, l))
                in_doc = not in_doc
                continue
            if in_doc:
                out.append((i, l))
            elif "#" in l:
                out.append((i, l[l.index("#"):]))
        return out
    # C, C++, mustache, proto: // and /* */
    in_block = False
    for i, l in enumerate(lines, 1):
        seg = ""
        rest = l
        while rest:
            if in_block:
                j = rest.find("*/")
                if j < 0:
                    seg += rest
                    rest = ""
                else:
                    seg += rest[:j]
                    rest = rest[j + 2:]
                    in_block = False
            else:
                a, b = rest.find("/*"), rest.find("//")
                if a < 0 and b < 0:
                    rest = ""
                elif b >= 0 and (a < 0 or b < a):
                    seg += rest[b:]
                    rest = ""
                else:
                    rest = rest[a + 2:]
                    in_block = True
        if seg:
            out.append((i, seg))
    return out


def check(root):
    files = tracked(root)
    fileset = set(files)
    dirs = {os.path.dirname(f) for f in files}
    for d in list(dirs):
        while d:
            d = os.path.dirname(d)
            dirs.add(d)
    basenames = {os.path.basename(f) for f in files}
    # A template names the file it renders (unicycle_solver.h for unicycle_solver.h.mustache).
    basenames |= {b[:-len(".mustache")] for b in basenames if b.endswith(".mustache")}
    # Every spec's generated files: NAME.h, NAME.c, NAME.json for each `name:` of a spec in the tree.
    for f in files:
        if f.endswith(".yaml"):
            with open(os.path.join(root, f), encoding="utf-8", errors="replace") as h:
                m = re.search(r"^name:\s*([A-Za-z_][\w]*)", h.read(), re.M)
            if m:
                basenames |= {m.group(1) + ".h", m.group(1) + ".c", m.group(1) + ".json"}
    everything = fileset | dirs

    def exists(p):
        p = p.rstrip("/")
        for pat in to_pattern(p):
            if any(c in pat for c in "*?["):
                if fnmatch.filter(everything, pat) or fnmatch.filter(everything, pat + "*"):
                    return True
            elif pat in everything or any(f.startswith(pat + ".") for f in fileset):
                return True  # a program named by its source's stem (tests/coils/coils_target_check)
        return False

    def name_exists(n):
        for pat in to_pattern(n):
            if any(c in pat for c in "*?["):
                if fnmatch.filter(basenames, pat) or fnmatch.filter(GENERATED, pat):
                    return True
            elif pat in basenames or pat in GENERATED or pat in FOREIGN:
                return True
        return False

    readers = [f for f in files if f in ("README.md", "BENCHMARKS.md") or (f.startswith("docs/") and f.endswith(".md"))
               or (f.endswith("README.md"))
               or re.search(r"\.(h|c|cpp|py|mustache|cmake|proto|sh)$", f) or f.endswith("CMakeLists.txt")
               or f == ".ci/run"]
    # bad specs and goldens are data; this file names made-up paths on purpose (its self-test)
    readers = [f for f in readers if not f.startswith(("tests/generator/bad/", "tests/golden/"))
               and f != "tests/layout/check_tree.py"]
    missing = []
    for f in readers:
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as h:
            text = h.read()
        for n, line in comment_lines(f, text):
            for m in PATH_RE.finditer(line):
                p = m.group(1).rstrip(".,;:)")
                if not exists(p):
                    missing.append(f"{f}:{n}: {p}")
            for m in RUNTIME_RE.finditer(line):
                if not exists("runtime/include/" + m.group(1)):
                    missing.append(f"{f}:{n}: {m.group(1)}")
            for m in NAME_RE.finditer(line):
                name = m.group(1)
                if not name_exists(name):
                    missing.append(f"{f}:{n}: {name}")
    long_files = []
    for f in files:
        if SOURCE_FILE.search(f) and not f.startswith("tests/golden/"):
            with open(os.path.join(root, f), encoding="utf-8", errors="replace") as h:
                n = sum(1 for _ in h)
            if n > MAX_LINES:
                long_files.append(f"{f}:{n}: over {MAX_LINES} lines")
    # Templates are data: every statement of C logic is the runtime's (compiled and tested as C99).
    for f in files:
        if f.startswith("templates/") and f.endswith(".mustache"):
            with open(os.path.join(root, f), encoding="utf-8") as h:
                for n, line in enumerate(h, 1):
                    if TEMPLATE_LOGIC.search(line):
                        long_files.append(f"{f}:{n}: C logic in a template (it belongs in runtime/)")
    return readers, missing, long_files


def report(root):
    readers, missing, long_files = check(root)
    for m in missing + long_files:
        print(m)
    print(f"check_tree: {len(readers)} files read, {len(missing)} named paths missing, "
          f"{len(long_files)} breaks of the size and template rules")
    return 1 if missing or long_files else 0


def self_test():
    """A tree that breaks each rule once, and the same tree mended: the check must see exactly the breaks."""
    with tempfile.TemporaryDirectory() as d:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(d, path)) or d, exist_ok=True)
            with open(os.path.join(d, path), "w") as h:
                h.write(text)
        subprocess.run(["git", "init", "-q", d], check=True)
        write("README.md", "See `runtime/include/gone.h` and docs/there.md, and stale.cpp and magmpc/gone.h.\n")
        write("docs/there.md", "ok\n")
        write("runtime/include/here.h", "/* names here.h and docs/there.md */\n" + "int x;\n" * (MAX_LINES + 1))
        write("templates/t.c.mustache", "int f(int a) {\n    if (a) return 1;\n    return 0;\n}\n")
        subprocess.run(["git", "-C", d, "add", "-A"], check=True)
        _, missing, long_files = check(d)
        want = {"README.md:1: runtime/include/gone.h", "README.md:1: stale.cpp", "README.md:1: magmpc/gone.h"}
        want_rules = [f"runtime/include/here.h:{MAX_LINES + 2}: over {MAX_LINES} lines",
                      "templates/t.c.mustache:2: C logic in a template (it belongs in runtime/)"]
        if set(missing) != want or long_files != want_rules:
            print("self-test: the broken tree gave", missing, long_files)
            return 1
        write("README.md", "See `runtime/include/here.h`, magmpc/here.h and docs/there.md.\n")
        write("runtime/include/here.h", "int x;\n")
        write("templates/t.c.mustache", "int f(int a) {\n    return g(a);\n}\n")
        write("runtime/include/magmpc/here.h", "int y;\n")
        subprocess.run(["git", "-C", d, "add", "-A"], check=True)
        _, missing, long_files = check(d)
        if missing or long_files:
            print("self-test: the mended tree gave", missing, long_files)
            return 1
    print("check_tree self-test: 3 named paths missing and 1 long file found in the broken tree, and a template with an if; none in the mended one")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    return report(os.path.abspath(sys.argv[1]))


if __name__ == "__main__":
    sys.exit(main())
