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
wrote in BUILD_DIR/evidence/<id> (tests/evidence/evidence.h; a figure recorded without a bound,
recordMeasurement, can only be a "measured" one) or, for a validation's tests (not
run by CI), the records its Allrun kept in validation/<case>/results/evidence/ (a record in
BUILD_DIR, newer, takes precedence); a "test" must be a test that
ctest knows. A figure taken from a result file that the repository holds (a study's study.dat, a
validation's results/, which their Allruns regenerate) names the file:

    the bore is 0.670 m <!-- from validation/wetDamBreak/results/waveFront.dat --> at 0.3 s
    | t (s) | bore (m) <!-- from validation/wetDamBreak/results/waveFront.dat --> |

after a figure, that figure; in a table's header row, every number of the table's body (outside
`code`). The number must be one of the file's numbers (lines not starting with #) to its own last
digit (a * in PATH: one of the matching files' numbers), after the tag's optional "scale=X" (kPa of a file in Pa: scale=1e-3; "scale=1,1e-3" for a
table of seconds and kPa); a trailing % may also be read as a fraction, and "M" after a number
means millions (2.49 M particle-steps/s). A table's tag may name the columns it covers
("columns=2,3,5", counted from 1, after any scale), leaving the others (names, settings)
unchecked; a header may carry several tags, each naming its columns. A block of text (a paragraph, or a table row) that says "tested", "asserted" or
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
FROM = (r"<!--\s*from\s+(?P<path>\S+)(?:\s+scale=(?P<scale>[-+.,\deE]+))?"
        r"(?:\s+columns=(?P<columns>[\d,]+))?\s*-->")
FIGURE_FROM = re.compile(NUMBER + r"(?P<millions>\s+M\b)?(?:\s+[A-Za-z^/()]+){0,4}?\s*" + FROM)
TABLE_FROM = re.compile(FROM)
# A number standing alone in a table cell's text: not part of a name (P1, dx0.02, c0x20), of a
# range's second end (0.5-0.9: the hyphen is not a sign) or of a date.
CELL_NUMBER = re.compile(r"(?<![\w.\-])(?P<sign>-)?(?P<number>\d{1,3}(?:,\d{3})+|\d+\.?\d*|\.\d+)"
                         r"(?:[eE](?P<exponent>[-+]?\d+))?(?P<percent>%)?(?P<millions>\s+M\b)?(?![\w.]|-\d)")
MARKER = re.compile(r"<!--\s*(?:bound|measured|test|from)\s+\S+[^>]*-->")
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
    """(first line number, text, whether it is a row of a table of bounds, its table's header
    row) of each paragraph; every table row is a block of its own."""
    found, current, start, header = [], [], 0, None
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("|"):
            if current:
                found.append((start, "\n".join(current), False, None))
                current = []
            if header is None:
                header = line
                found.append((number, line, False, None))
            elif not re.fullmatch(r"[-:| ]+", line.strip()):  # not the separator row
                found.append((number, line, "bound" in cells(header), header))
            continue
        header = None
        if not line.strip():
            if current:
                found.append((start, "\n".join(current), False, None))
            current = []
        else:
            if not current:
                start = number
            current.append(line)
    if current:
        found.append((start, "\n".join(current), False, None))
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


def file_numbers(source, path, cache={}):
    """The numbers of the result files that PATH (relative to SOURCE; may hold a * of glob)
    names, outside their # comment lines; None if there is no such file."""
    if path not in cache:
        numbers = None
        files = sorted(source.glob(path)) if "*" in path else [source / path]
        for f in (f for f in files if f.is_file()):
            numbers = numbers or []
            for line in f.read_text(errors="replace").splitlines():
                if line.lstrip().startswith("#"):
                    continue
                for field in re.split(r"[\s,;|]+", line):
                    try:
                        numbers.append(float(field))
                    except ValueError:
                        pass
        cache[path] = numbers
    return cache[path]


def check_from(source, where, number, percent, millions, path, scale, problems):
    """A problem line unless NUMBER (as printed) is one of the numbers of the file at PATH."""
    numbers = file_numbers(source, path)
    figure = number + (percent or "") + (" M" if millions else "")
    if numbers is None:
        problems.append(f"{where}: {figure} names '{path}', which the repository does not hold")
        return
    value = float(number.replace(",", "")) * (1e6 if millions else 1.0)
    tolerance = half_unit(number.replace(",", "")) * (1e6 if millions else 1.0)
    factors = [float(f) for f in scale.split(",")] if scale else [1.0]
    readings = [value] + ([value / 100.0] if percent else [])
    tolerances = [tolerance] + ([tolerance / 100.0] if percent else [])
    for reading, tol in zip(readings, tolerances):
        if any(abs(n * f - reading) <= tol * (1 + 1e-9) for n in numbers for f in factors):
            return
    problems.append(f"{where}: {figure} is none of the numbers of '{path}'"
                    + (f" (scale {scale})" if scale else ""))


def table_figures(row, columns=None):
    """The numbers of a table row's cells (those of COLUMNS, counted from 1, if given), outside
    `code` and the tags."""
    text = re.sub(r"`[^`]*`|<!--.*?-->", " ", row)
    chosen = text.strip().strip("|").split("|")
    if columns:
        wanted = {int(c) for c in columns.split(",")}
        chosen = [c for k, c in enumerate(chosen, 1) if k in wanted]
    return [m for cell in chosen for m in CELL_NUMBER.finditer(cell)]


def ctest_names(build):
    out = subprocess.run(["ctest", "-N"], cwd=build, capture_output=True, text=True).stdout
    return {m.group(1) for m in re.finditer(r"Test\s+#\d+:\s+(\S+)", out)}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: checkEvidence.py SOURCE_DIR BUILD_DIR")
    source, build = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    records = {}
    for kept in sorted(source.glob("validation/*/results/evidence")):
        records.update(read_records(kept))
    records.update(read_records(build / "evidence"))
    tests = ctest_names(build)
    problems, figures = [], 0
    for doc in documents(source):
        name = doc.relative_to(source)
        # A "from" tag that does not parse (options out of order, a typo) would check nothing.
        for tag in re.finditer(r"<!--\s*from\s.*?-->", doc.read_text(), re.S):
            if not re.fullmatch(FROM, tag.group(0)):
                problems.append(f"{name}: unreadable tag {tag.group(0)!r} (expected <!-- from "
                                "PATH [scale=X] [columns=N,...] -->)")
        for line, block, bounds_row, header in blocks(doc.read_text()):
            where = f"{name}:{line}"
            for m in FIGURE_FROM.finditer(block):
                figures += 1
                check_from(source, where, m.group("number"), m.group("percent"),
                           m.group("millions"), m.group("path"), m.group("scale"), problems)
            # A header may carry several tags, each for its own columns (before and after).
            tables = list(TABLE_FROM.finditer(header)) if header else []
            for table in tables:
                for m in table_figures(block, table.group("columns")):
                    figures += 1
                    number = (m.group("sign") or "") + m.group("number") + (
                        "e" + m.group("exponent") if m.group("exponent") else "")
                    check_from(source, where, number, m.group("percent"), m.group("millions"),
                               table.group("path"), table.group("scale"), problems)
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
                if m.group("kind") == "bound" and op == "measured":
                    problems.append(f"{where}: {figure} is tagged as the bound of '{m.group('id')}', "
                                    f"which the test only measures (no bound)")
                    continue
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
            elif bounds_row and not MARKER.search(block) and not tables:
                problems.append(f"{where}: a row of a table of bounds names no test "
                                f"(<!-- bound|measured|test ... -->)")
    for p in problems:
        print("checkEvidence: " + p)
    print(f"checkEvidence: {figures} tagged figures and tests, {len(records)} records, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
