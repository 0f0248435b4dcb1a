"""The documentation runs as written: every code block of README.md and docs/*.md that is meant
to run, one pytest case per block, named FILE:LINE (the line of its opening fence).

The convention (README.md, "Tests"):
- A fenced block runs when its language is sh (or bash), python, cpp (or c++) or c. Fences of
  any other language (yaml, text, none) and indented blocks are shown, not run: synopses,
  transcripts of a command with its output, formulas.
- `<!-- not run: REASON -->` on the line before the fence leaves a runnable block out; the
  reason is required and is the case's skip reason (installs, benchmarks, long runs, fragments).
- `<!-- file: NAME -->` on the line before the fence: the block is the file NAME that the other
  blocks of its document use (docs/derive.md's main.c); it is written into their directory.

How a block runs:
- in a fresh temporary directory that looks like the repository root: its top-level entries
  are links to those of a copy of the source tree (made once per run), and build/ holds links
  to the built tool (build/eldyn) and Python package (build/python); `eldyn` and `python3` on
  PATH are these, PYTHONPATH is build/python. Whatever a block writes stays in the temporary
  directories: the tree stays clean.
- sh: `bash -e -o pipefail -x` (a failing command fails the block; the commands are echoed);
  python: the built-for python3 reading the block on standard input, as pasted; cpp: a complete
  program compiled with the project's compiler against the public headers and libeldyn, then
  run; c: compiled with cc, then run.
- error messages carry the Markdown file's line numbers.
- within BLOCK_TIMEOUT seconds; a block that needs longer is marked not run.

CTest runs this as Docs.blocks (tests/docs/CMakeLists.txt), which passes the built artefacts in
ELDYN_* variables; by hand, from the repository root with a build in build/:
    python3 -m pytest -q tests/docs/run_blocks.py
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

import pytest

SOURCE = os.path.abspath(os.environ.get(
    "ELDYN_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
BUILD = os.path.join(SOURCE, "build")
BLOCK_TIMEOUT = 120

RUNNERS = {"sh": "sh", "bash": "sh", "python": "python", "cpp": "cpp", "c++": "cpp", "c": "c"}
FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})\s*([^\s`]*)")
MARKER = re.compile(r"^\s*<!--\s*(not run|file)\s*:?\s*(.*?)\s*-->\s*$")


def setting(name, default):
    """An ELDYN_* variable of the environment (CTest sets them), else the in-tree default."""
    value = os.environ.get(name)
    return value if value is not None else default


def default_if_exists(path):
    return path if os.path.exists(path) else ""


CLI = setting("ELDYN_CLI", default_if_exists(os.path.join(BUILD, "eldyn")))
PYTHON_DIR = setting("ELDYN_PYTHON_DIR", os.path.join(BUILD, "python")
                     if os.path.exists(os.path.join(BUILD, "python", "eldyn")) else "")
PYTHON_DIR = os.path.normpath(PYTHON_DIR) if PYTHON_DIR else ""
HAVE_SYMBOLIC = setting("ELDYN_HAVE_SYMBOLIC", "1") == "1"
CXX = setting("ELDYN_CXX", "c++")
CXX_FLAGS = setting("ELDYN_CXX_FLAGS", "-I%s/include -isystem /usr/include/eigen3" % SOURCE).split()
LIBRARY = setting("ELDYN_LIBRARY", default_if_exists(os.path.join(BUILD, "libeldyn.so")))


class Block:
    """One fenced block: where it is, its language, its text and the marker before it."""

    def __init__(self, path, line, lang, text, marker):
        self.path, self.line, self.lang, self.text, self.marker = path, line, lang, text, marker
        self.runner = RUNNERS.get(lang.lower())

    @property
    def name(self):
        return "%s:%d" % (self.path, self.line)

    def padded(self):
        """The text preceded by empty lines, so that line k of it is line k of the file."""
        return "\n" * self.line + self.text


def parse(path):
    """The fenced blocks of a Markdown file (path relative to SOURCE), and its stray markers."""
    lines = open(os.path.join(SOURCE, path), encoding="utf-8").read().split("\n")
    blocks, stray, i = [], [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            if MARKER.match(lines[i]) and not (i + 1 < len(lines) and FENCE.match(lines[i + 1])):
                stray.append("%s:%d" % (path, i + 1))
            i += 1
            continue
        indent, fence, lang = len(m.group(1)), m.group(2), m.group(3)
        close = re.compile(r"^ {0,3}" + re.escape(fence[0]) + "{%d,}\\s*$" % len(fence))
        j = i + 1
        while j < len(lines) and not close.match(lines[j]):
            j += 1
        dedent = re.compile(r"^ {0,%d}" % indent)
        text = "\n".join(dedent.sub("", l) for l in lines[i + 1:j])
        marker = MARKER.match(lines[i - 1]) if i > 0 else None
        blocks.append(Block(path, i + 1, lang, text + "\n",
                            (marker.group(1), marker.group(2)) if marker else None))
        i = j + 1
    return blocks, stray


def documents():
    docs = sorted(f for f in os.listdir(os.path.join(SOURCE, "docs")) if f.endswith(".md"))
    return ["README.md"] + ["docs/" + f for f in docs]


PARSED = {path: parse(path) for path in documents()}
BLOCKS = [b for blocks, _ in PARSED.values() for b in blocks]
CASES = [b for b in BLOCKS if b.runner and (not b.marker or b.marker[0] == "not run")]


def needs(block):
    """What of the build a block uses: the tool, the module, the library, the symbolic engine."""
    text, wanted = block.text, set()
    if block.runner == "sh" and re.search(r"(^|[\s/;&|(])eldyn\s", text, re.M):
        wanted.add("the command-line tool")
    if block.runner == "python" or (block.runner == "sh" and re.search(r"\bpython3?\b", text)):
        wanted.add("the Python module")
    if block.runner == "cpp":
        wanted.add("the library")
    if re.search(r"\beldyn(\s+|\.)(derive|codegen|symbolic)\b|\beldyn\s+parameters\b.*--symbolic\b",
                 text):
        wanted.add("the symbolic engine")
    return wanted


def missing(block):
    built = {"the command-line tool": bool(CLI), "the Python module": bool(PYTHON_DIR),
             "the library": bool(LIBRARY), "the symbolic engine": HAVE_SYMBOLIC}
    return sorted(k for k in needs(block) if not built[k])


@pytest.fixture(scope="session")
def sources():
    """A copy of the source tree (without .git, the build trees and viewer/node_modules, which
    only the build reads), made once: what a block writes below the repository root's folders
    changes the copy, never the tree."""
    with tempfile.TemporaryDirectory(prefix="eldyn-docs-tree-") as copy:
        for entry in os.listdir(SOURCE):
            if entry == ".git" or entry.startswith("build"):
                continue
            source, target = os.path.join(SOURCE, entry), os.path.join(copy, entry)
            if os.path.isdir(source):
                shutil.copytree(source, target, symlinks=True,
                                ignore=shutil.ignore_patterns("__pycache__", "node_modules"))
            else:
                shutil.copy2(source, target)
        yield copy


def workdir(tmp, sources, document):
    """A directory like the repository root: links to the copy of the sources, build/ with the
    tool and the module, .bin/ with eldyn and python3, the document's file blocks written out."""
    for entry in os.listdir(sources):
        os.symlink(os.path.join(sources, entry), os.path.join(tmp, entry))
    os.makedirs(os.path.join(tmp, "build"))
    os.makedirs(os.path.join(tmp, ".bin"))
    os.symlink(sys.executable, os.path.join(tmp, ".bin", "python3"))
    if CLI:
        os.symlink(CLI, os.path.join(tmp, "build", "eldyn"))
        os.symlink(CLI, os.path.join(tmp, ".bin", "eldyn"))
    if PYTHON_DIR:
        os.symlink(PYTHON_DIR, os.path.join(tmp, "build", "python"))
    for b in PARSED[document][0]:
        if b.marker and b.marker[0] == "file":
            with open(os.path.join(tmp, b.marker[1]), "w", encoding="utf-8") as f:
                f.write(b.text)
    env = dict(os.environ, PATH=os.path.join(tmp, ".bin") + os.pathsep + os.environ["PATH"],
               MPLBACKEND="Agg")
    if PYTHON_DIR:
        env["PYTHONPATH"] = PYTHON_DIR
    return env


def commands(block, tmp):
    """The commands that run a block in tmp: (argv, standard input) pairs."""
    if block.runner == "sh":
        return [(["bash", "-e", "-o", "pipefail", "-x"], block.padded())]
    if block.runner == "python":
        return [([sys.executable, "-"], block.padded())]
    source = os.path.join(tmp, "block." + block.runner)
    with open(source, "w", encoding="utf-8") as f:
        f.write('#line %d "%s"\n%s' % (block.line + 1, block.path, block.text))
    exe = os.path.join(tmp, "block")
    if block.runner == "cpp":
        lib = os.path.dirname(LIBRARY)
        build = [CXX, "-std=c++20", "-Wall", "-Wextra", "-Werror", *CXX_FLAGS, source, LIBRARY,
                 "-Wl,-rpath," + lib, "-o", exe]
    else:
        build = ["cc", "-std=c11", "-Wall", "-Wextra", "-Werror", source, "-lm", "-o", exe]
    return [(build, None), ([exe], None)]


def run(argv, stdin, cwd, env):
    """Runs a command in its own process group: (exit code, output), the code None when it took
    over BLOCK_TIMEOUT seconds (then the whole group is killed, whatever it started)."""
    proc = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, cwd=cwd, env=env, text=True,
                            start_new_session=True)
    try:
        output, _ = proc.communicate(stdin, timeout=BLOCK_TIMEOUT)
        return proc.returncode, output
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return None, ""


@pytest.mark.parametrize("block", CASES, ids=[b.name for b in CASES])
def test_block(block, sources):
    if block.marker:
        pytest.skip("%s not run: %s" % (block.name, block.marker[1]))
    if missing(block):
        pytest.skip("%s needs %s, not built" % (block.name, " and ".join(missing(block))))
    if block.runner in ("cpp", "c") and not re.search(r"\bint\s+main\s*\(", block.text):
        pytest.fail("%s: a %s block that is no complete program: mark it <!-- not run: "
                    "reason --> or <!-- file: NAME -->" % (block.name, block.lang), pytrace=False)
    with tempfile.TemporaryDirectory(prefix="eldyn-docs-") as tmp:
        env = workdir(tmp, sources, block.path)
        for argv, stdin in commands(block, tmp):
            code, output = run(argv, stdin, tmp, env)
            if code is None:
                pytest.fail("%s: over %d s; make it quicker or mark it <!-- not run: reason -->"
                            % (block.name, BLOCK_TIMEOUT), pytrace=False)
            if code != 0:
                pytest.fail("%s (%s block): %s exited with %d:\n%s" % (
                    block.name, block.lang, os.path.basename(argv[0]), code,
                    "\n".join(output.splitlines()[-25:])), pytrace=False)


def test_markers_are_well_formed():
    """Every marker stands on the line before a fence, a not-run marker gives its reason and
    precedes a block that would run, a file marker names a file."""
    problems = [s + ": a marker not followed by a fence" for _, stray in PARSED.values()
                for s in stray]
    for b in BLOCKS:
        if not b.marker:
            continue
        kind, arg = b.marker
        if kind == "not run" and not b.runner:
            problems.append("%s: '%s' before a %s block, which never runs" % (b.name, kind,
                                                                             b.lang or "plain"))
        if not arg:
            problems.append("%s: '%s' without %s" % (b.name, kind,
                                                     "a reason" if kind == "not run" else "a name"))
        if kind == "file" and not re.fullmatch(r"[\w.-]+", arg):
            problems.append("%s: file '%s' is not a plain file name" % (b.name, arg))
    if problems:
        pytest.fail("\n".join(problems), pytrace=False)


def test_some_blocks_run():
    """The scan finds the documents' blocks (a broken parser would skip everything)."""
    assert len([b for b in CASES if not b.marker]) >= 5
