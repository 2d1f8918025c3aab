"""Check the generalisation set's files without running Leolani.

Every `L~` line must be a valid Python regular expression. A `L~` line may be followed by comment
lines `# pass: a reply` and `# fail: a reply`: each `pass` example must match the pattern above it
(full match, case-insensitive, after the normalisation of TRANSCRIPTS.md) and each `fail` example
must not. The examples document what the pattern is meant to accept and reject.

    python3 tests/dialogue/generalisation/check_patterns.py [FILE...]

Exits 1 if any file has a problem.
"""

import pathlib
import re
import sys

HERE = pathlib.Path(__file__).parent


def normalise(text: str) -> str:
    text = text.replace("\u2018", "'").replace("\u2019", "'").replace("\u201c", '"').replace("\u201d", '"')
    text = " ".join(text.split()).casefold()
    return text[:-1] if text[-1:] in ".!?" else text


def check(path: pathlib.Path) -> list[str]:
    problems = []
    lines = path.read_text(encoding="utf-8").splitlines()
    if not lines or not lines[0].startswith("# "):
        problems.append(f"{path}:1: the first line must be a '# title' comment")
    if not any(line.strip() == "@lenient" for line in lines[:8]):
        problems.append(f"{path}: no @lenient near the top")
    pattern = None
    patterns = 0
    for number, raw in enumerate(lines, 1):
        line = raw.strip()
        if line.startswith("L~ "):
            patterns += 1
            try:
                pattern = re.compile(line[3:].strip(), re.IGNORECASE)
            except re.error as error:
                problems.append(f"{path}:{number}: bad regular expression: {error}")
                pattern = None
        elif line.startswith("# pass:") or line.startswith("# fail:"):
            if pattern is None:
                problems.append(f"{path}:{number}: example without a valid L~ line above it")
                continue
            example = normalise(line[7:].strip())
            matched = pattern.fullmatch(example) is not None
            if line.startswith("# pass:") and not matched:
                problems.append(f"{path}:{number}: pattern rejects a correct reply: {example!r}")
            if line.startswith("# fail:") and matched:
                problems.append(f"{path}:{number}: pattern accepts a wrong reply: {example!r}")
        elif line and not line.startswith("#"):
            pattern = None
    if patterns == 0:
        problems.append(f"{path}: no L~ lines")
    return problems


def main(argv: list[str]) -> int:
    files = [pathlib.Path(a) for a in argv] or sorted(HERE.glob("*.txt"))
    problems = [p for f in files for p in check(f)]
    for problem in problems:
        print(problem)
    print(f"{len(files)} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
