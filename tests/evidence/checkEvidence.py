#!/usr/bin/python3
"""Checks that every figure the documents publish as tested is what a test asserts or measured.

    checkEvidence.py SOURCE_DIR BUILD_DIR

Documents: README.md, tutorials/*/README.md, doc/**/*.md and validation/**/*.md under
SOURCE_DIR. A published figure names its test with an HTML comment right after it (invisible in the rendered page):

    below 0.5% <!-- bound wetDamBreak.inviscidEnergyError --> of the work
    (measured 0.22% <!-- measured wetDamBreak.inviscidEnergyError -->)
    bitwise equal (tested <!-- test Determinism.SameOutputOnRepeatedRunsAndAnyThreadCount -->)

A "bound" must equal the bound the test asserted and a "measured" figure the value it measured,
each to the figure's own last digit (a trailing % divides by 100), from the records the tests
wrote in BUILD_DIR/evidence/<id> (tests/evidence/evidence.h); a "test" must be a test that
ctest knows. A block of text (a paragraph, or a table row) that says "tested", "asserted" or
that the tests check something, and every row of a table with a column named "bound", must
carry at least one such comment. Any miss is one line and
the exit code is 1. Run after the labels whose records it reads (CI: .ci/run).
"""
import pathlib
import re
import subprocess
import sys

NUMBER = r"(?P<number>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(?P<percent>%)?"
# The figure, up to four words of unit ("M g H", "rho0 g H", "dx"), then the comment.
FIGURE = re.compile(NUMBER + r"(?:\s+[A-Za-z^/()]+){0,4}?\s*<!--\s*(?P<kind>bound|measured)\s+"
                    r"(?P<id>[A-Za-z0-9_.-]+)\s*-->")
TEST = re.compile(r"<!--\s*test\s+(?P<name>\S+)\s*-->")
MARKER = re.compile(r"<!--\s*(?:bound|measured|test)\s+\S+\s*-->")
CLAIM = re.compile(r"\b(tested|asserted|the tests? (?:suite )?checks?)\b", re.IGNORECASE)


def documents(source):
    files = [source / "README.md"]
    files += sorted(source.glob("tutorials/*/README.md"))
    files += sorted(source.glob("doc/**/*.md"))
    files += sorted(source.glob("validation/**/*.md"))
    return [f for f in files if f.is_file()]


def cells(row):
    return [c.strip().lower() for c in row.strip().strip("|").split("|")]


def blocks(text):
    """(first line number, text, whether it is a row of a table of bounds) of each paragraph;
    every table row is a block of its own."""
    found, current, start, header = [], [], 0, None
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("|"):
            if current:
                found.append((start, "\n".join(current), False))
                current = []
            if header is None:
                header = cells(line)
            elif not re.fullmatch(r"[-:| ]+", line.strip()):  # not the separator row
                found.append((number, line, "bound" in header))
            continue
        header = None
        if not line.strip():
            if current:
                found.append((start, "\n".join(current), False))
            current = []
        else:
            if not current:
                start = number
            current.append(line)
    if current:
        found.append((start, "\n".join(current), False))
    return found


def half_unit(number):
    """Half a unit of the figure's last printed digit."""
    mantissa, _, exponent = number.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals + (int(exponent) if exponent else 0))


def read_records(evidence):
    records = {}
    for f in evidence.glob("*") if evidence.is_dir() else []:
        fields = f.read_text().split()
        if len(fields) == 3:
            records[f.name] = (float(fields[0]), fields[1], float(fields[2]))
    return records


def ctest_names(build):
    out = subprocess.run(["ctest", "-N"], cwd=build, capture_output=True, text=True).stdout
    return {m.group(1) for m in re.finditer(r"Test\s+#\d+:\s+(\S+)", out)}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: checkEvidence.py SOURCE_DIR BUILD_DIR")
    source, build = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    records = read_records(build / "evidence")
    tests = ctest_names(build)
    problems, figures = [], 0
    for doc in documents(source):
        name = doc.relative_to(source)
        for line, block, bounds_row in blocks(doc.read_text()):
            where = f"{name}:{line}"
            for m in FIGURE.finditer(block):
                figures += 1
                figure = m.group("number") + (m.group("percent") or "")
                scale = 0.01 if m.group("percent") else 1.0
                value, tolerance = float(m.group("number")) * scale, half_unit(m.group("number")) * scale
                record = records.get(m.group("id"))
                if record is None:
                    problems.append(f"{where}: {figure} names '{m.group('id')}', which no test recorded "
                                    f"(no {build / 'evidence' / m.group('id')})")
                    continue
                measured, op, bound = record
                asserted = bound if m.group("kind") == "bound" else measured
                if abs(value - asserted) > tolerance * (1 + 1e-9):
                    problems.append(f"{where}: {m.group('kind')} {figure} of '{m.group('id')}' is not "
                                    f"the test's {asserted:.6g} (measured {measured:.6g} {op} {bound:.6g})")
            for m in TEST.finditer(block):
                figures += 1
                if m.group("name") not in tests:
                    problems.append(f"{where}: names the test '{m.group('name')}', which ctest does not know")
            claim = CLAIM.search(block)
            if claim and not MARKER.search(block):
                problems.append(f"{where}: says '{claim.group(0)}' without naming its test "
                                f"(<!-- bound|measured|test ... -->)")
            elif bounds_row and not MARKER.search(block):
                problems.append(f"{where}: a row of a table of bounds names no test "
                                f"(<!-- bound|measured|test ... -->)")
    for p in problems:
        print("checkEvidence: " + p)
    print(f"checkEvidence: {figures} tagged figures and tests, {len(records)} records, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
