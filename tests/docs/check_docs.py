#!/usr/bin/env python3
"""The docs test: runs every command example marked runnable in README.md, scenes/README.md and
docs/*.md, checks every figure that names its command against that command's output, and checks
that every relative link in them names a file or folder that exists.

Markup (HTML comments, invisible on GitHub; docs/testing-docs.md describes it):

  <!-- test: run -->            the fenced block that follows is run, line by line, with bash in a
  <!-- test: run, exit 2 -->    scratch directory; each line must exit 0 (or the code given)

  <!-- test: layers -->         the fenced block that follows lists each layer and the layers it
                                links ("cli -> ui studies ..."); it must equal the CMake files'
                                link lines (app/*/CMakeLists.txt, lut/), which must have no cycle

  <!-- test: cases -->          the Markdown table that follows names, in each row, the test cases
                                that show it: `tests/PATH.cpp: "NAME"` (one or more); each file
                                must hold TEST_CASE("NAME") (so the suite runs it), and each row
                                must name one

  <!-- test: figures           one check a line: the figure as the text gives it, the command,
  1.05e-6: CMD | table ROW COL  then where in the output (stdout and stderr together) it is:
  0.43: CMD | regex PATTERN     `table ROW COL` (a Markdown table's cell; ROW matches the first
  -->                           cell, backticks aside), `max ROWS COL...` (the largest value in
                                those columns over the rows whose first cell matches the regular
                                expression ROWS; `min` the smallest), or `regex` (the first group)

A figure is compared to the digits given (a figure that is not a number, such as a model's name,
to the exact text `table` or `regex` finds): the measured value rounded to the figure's significant
digits must equal it. The figure must also appear in the text of its section, so that a check
cannot drift away from the sentence it backs. Commands run from a scratch directory holding links
to the build tree, glsl/ and scenes/, and a copy of docs/ and screenshots/: nothing is written
into the repository.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

FENCE = re.compile(r"^```")
RUN = re.compile(r"^<!-- test: run(?:, exit (\d+))? -->\s*$")
LAYERS = re.compile(r"^<!-- test: layers -->\s*$")
CASES = re.compile(r"^<!-- test: cases -->\s*$")
CASE_REF = re.compile(r'(tests/[\w/.-]+\.cpp): "([^"]+)"')
FIGURES = re.compile(r"^<!-- test: figures\s*$")


def sections(lines):
    """The heading-delimited section (its text) that each line belongs to."""
    out, start = [], 0
    bounds = [i for i, l in enumerate(lines) if l.startswith("#")] + [len(lines)]
    for b in bounds:
        text = re.sub(r"<!--.*?-->", "", "\n".join(lines[start:b]), flags=re.S)
        out += [text] * (b - start)
        start = b
    return out


def parse(path):
    """(kind, line number, payload) for every run block and figure check in a document."""
    lines = path.read_text().splitlines()
    section = sections(lines)
    items, i = [], 0
    while i < len(lines):
        m = RUN.match(lines[i])
        if m:
            if i + 1 >= len(lines) or not FENCE.match(lines[i + 1]):
                raise SystemExit(f"{path}:{i + 1}: '<!-- test: run -->' must precede a fenced block")
            j = i + 2
            block = []
            while j < len(lines) and not FENCE.match(lines[j]):
                block.append(lines[j])
                j += 1
            for cmd in join_lines(block):
                items.append(("run", i + 1, (cmd, int(m.group(1) or 0))))
            i = j + 1
            continue
        if CASES.match(lines[i]):
            j = i + 1
            while j < len(lines) and not lines[j].startswith("|"):
                j += 1
            rows = []
            while j < len(lines) and lines[j].startswith("|"):
                rows.append((j + 1, lines[j]))
                j += 1
            items.append(("cases", i + 1, rows[2:]))  # past the header and its rule
            i = j
            continue
        if LAYERS.match(lines[i]):
            j = i + 2
            block = []
            while j < len(lines) and not FENCE.match(lines[j]):
                block.append(lines[j])
                j += 1
            items.append(("layers", i + 1, block))
            i = j + 1
            continue
        if FIGURES.match(lines[i]):
            j = i + 1
            while j < len(lines) and lines[j].strip() != "-->":
                if lines[j].strip():
                    value, rest = lines[j].split(":", 1)
                    cmd, where = rest.rsplit(" | ", 1)
                    items.append(("figure", j + 1, (value.strip(), cmd.strip(), where.strip(),
                                                   section[i])))
                j += 1
            i = j + 1
            continue
        i += 1
    return items


def join_lines(block):
    """Shell lines, a trailing backslash continuing a line."""
    out, cur = [], ""
    for line in block:
        if line.rstrip().endswith("\\"):
            cur += line.rstrip()[:-1] + " "
        else:
            cur += line
            if cur.strip():
                out.append(cur)
            cur = ""
    return out


def significant(text):
    """The number a figure states and its significant digits ('1.05e-6' -> 1.05e-6, 3)."""
    mantissa = re.split(r"[eE]", text)[0].lstrip("+-").replace(".", "").lstrip("0")
    return float(text), max(1, len(mantissa))


def same_to_digits(measured, text):
    value, digits = significant(text)
    return float(f"{measured:.{digits - 1}e}") == float(f"{value:.{digits - 1}e}")


NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def table_rows(output):
    """(header, cells) for every body row of every Markdown table in `output`, cells stripped of
    spaces and backticks."""
    header = None
    for line in output.splitlines():
        if not line.startswith("|"):
            header = None
            continue
        cells = [c.strip().strip("`").strip() for c in line.strip().strip("|").split("|")]
        if header is None:
            header = cells
        else:
            yield header, cells


def table_cell(output, row, column):
    """The cell of a Markdown table in `output` at the row whose first cell is `row`."""
    for header, cells in table_rows(output):
        if column in header and cells[0] == row:
            return cells[header.index(column)]
    raise LookupError(f"no table row '{row}' with a column '{column}'")


def table_extreme(output, rows, columns, pick=max):
    """The largest (or, with pick=min, smallest) number in `columns` over every Markdown table row
    whose first cell matches the regular expression `rows`."""
    values = [float(m.group(0))
              for header, cells in table_rows(output) if re.fullmatch(rows, cells[0])
              for col in columns if col in header
              for m in [NUMBER.match(cells[header.index(col)])] if m]
    if not values:
        raise LookupError(f"no table row matching /{rows}/ with a column in {columns}")
    return pick(values)


def extract_cell(output, where):
    """The text a `table` or `regex` figure check points at."""
    kind, _, arg = where.partition(" ")
    if kind == "table":
        row, column = shlex.split(arg)
        return table_cell(output, row, column)
    if kind == "regex":
        m = re.search(arg, output)
        if not m:
            raise LookupError(f"no match for /{arg}/")
        return m.group(1)
    raise LookupError(f"unknown extractor '{kind}' (table or regex)")


def extract(output, where):
    kind, _, arg = where.partition(" ")
    if kind in ("max", "min"):
        rows, *columns = shlex.split(arg)
        return table_extreme(output, rows, columns, max if kind == "max" else min)
    cell = extract_cell(output, where)
    m = NUMBER.search(cell)
    if not m:
        raise LookupError(f"no number in '{cell}'")
    return float(m.group(0))


def cmake_layers(root):
    """Each onlab_* library of app/*/ and lut/ and the onlab_* libraries its CMake file links."""
    layers = {}
    for f in [*root.glob("app/*/CMakeLists.txt"), root / "lut/CMakeLists.txt"]:
        text = re.sub(r"#.*", "", f.read_text())
        for name in re.findall(r"add_library\(onlab_(\w+)", text):
            links = set()
            for args in re.findall(rf"target_link_libraries\(onlab_{name}\b([^)]*)\)", text):
                links |= set(re.findall(r"\bonlab_(\w+)", args))
            layers[name] = links
    return layers


def check_layers(block, root):
    """The README's list of layers and their links against the CMake files; and no cycle."""
    stated = {}
    for line in block:
        name, _, deps = line.partition("->")
        if name.strip():
            stated[name.strip()] = set(deps.split())
    actual = cmake_layers(root)
    errors = [f"layer {n}: the list says {sorted(stated.get(n, []))}, CMake links {sorted(actual.get(n, []))}"
              for n in sorted(set(stated) | set(actual)) if stated.get(n) != actual.get(n)]
    done, visiting = set(), []

    def visit(n):
        if n in visiting:
            errors.append("a cycle: " + " -> ".join(visiting[visiting.index(n):] + [n]))
            return
        if n in done:
            return
        visiting.append(n)
        for d in sorted(actual.get(n, [])):
            visit(d)
        visiting.pop()
        done.add(n)

    for n in sorted(actual):
        visit(n)
    return errors


def check_cases(rows, root, rel):
    """Each row of a `test: cases` table names test cases that exist (and so run in the suite)."""
    errors = []
    for line, row in rows:
        refs = CASE_REF.findall(row)
        if not refs:
            errors.append(f"{rel}:{line}: the row names no test case (tests/PATH.cpp: \"NAME\")")
        for path, name in refs:
            f = root / path
            if not f.is_file():
                errors.append(f"{rel}:{line}: {path} does not exist")
            elif f'TEST_CASE("{name}")' not in f.read_text():
                errors.append(f"{rel}:{line}: {path} has no TEST_CASE(\"{name}\")")
    return errors


LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")


def check_links(path, rel):
    """Every relative Markdown link in a document names a file or folder that exists, relative to
    the document's own folder (as GitHub resolves it)."""
    errors = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        for target in LINK.findall(line):
            if not re.match(r"[a-z]+:", target) and not (path.parent / target).exists():
                errors.append(f"{rel}:{n}: the link ({target}) names nothing there")
    return errors


def scratch(root, build):
    d = Path(tempfile.mkdtemp(prefix="onlab-docs."))
    os.symlink(build, d / "build")
    for name in ("glsl", "scenes", "scripts", "tests"):
        os.symlink(root / name, d / name)
    for name in ("docs", "screenshots"):
        shutil.copytree(root / name, d / name)
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, required=True)
    ap.add_argument("--build", type=Path, required=True)
    ap.add_argument("--figures-citing", metavar="TEXT",
                    help="check only the figures whose command contains TEXT, and run nothing else "
                         "(scripts/coverage: its README figures against the table it just wrote)")
    ap.add_argument("files", nargs="*", type=Path)
    a = ap.parse_args()
    files = a.files or [a.root / "README.md", a.root / "scenes/README.md",
                        *sorted((a.root / "docs").glob("*.md"))]
    a.root = a.root.resolve()
    work = scratch(a.root, a.build.resolve())
    outputs, failures, runs, figures = {}, [], 0, 0

    def run(cmd):
        if cmd not in outputs:
            p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=work, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
            outputs[cmd] = (p.returncode, p.stdout)
        return outputs[cmd]

    try:
        for f in files:
            rel = os.path.relpath(f, a.root)
            if not a.figures_citing:
                failures += check_links(f, rel)
            for kind, line, payload in parse(f):
                where = f"{rel}:{line}"
                if a.figures_citing and (kind != "figure" or a.figures_citing not in payload[1]):
                    continue
                if kind == "cases":
                    failures += check_cases(payload, a.root, rel)
                    continue
                if kind == "layers":
                    failures += [f"{where}: {e}" for e in check_layers(payload, a.root)]
                    continue
                if kind == "run":
                    cmd, want = payload
                    runs += 1
                    code, out = run(cmd)
                    if code != want:
                        failures.append(f"{where}: `{cmd}` exited {code}, not {want}:\n{out[-2000:]}")
                    continue
                value, cmd, spec, section = payload
                figures += 1
                if value not in section:
                    failures.append(f"{where}: the figure {value} is not in the text of its section")
                    continue
                code, out = run(cmd)
                try:
                    if code != 0:
                        raise LookupError(f"exited {code}:\n{out[-2000:]}")
                    if not NUMBER.fullmatch(value):  # a word (a model's name): the same text
                        text = extract_cell(out, spec)
                        if text != value:
                            failures.append(f"{where}: the text says {value}; `{cmd}` gives {text}")
                        continue
                    measured = extract(out, spec)
                    if not same_to_digits(measured, value):
                        failures.append(f"{where}: the text says {value}; `{cmd}` gives {measured:.6g}")
                except LookupError as e:
                    failures.append(f"{where}: `{cmd}` | {spec}: {e}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if a.figures_citing and figures == 0:
        failures.append(f"no figure's command contains '{a.figures_citing}'")
    for msg in failures:
        print(msg, file=sys.stderr)
    print(f"docs: {runs} commands run, {figures} figures checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
