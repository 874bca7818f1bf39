#!/usr/bin/env python3
"""The documentation's references can be followed.

    /usr/bin/python3 tests/doc_links.py

For every Markdown file of the repository (README.md and the documentation beside the code):
  - every relative link [text](path#anchor) names a file or folder that exists, and its anchor is a
    heading of that file (GitHub's anchor rule: lower case, punctuation dropped, spaces to hyphens);
  - no text points at something a user cannot see: an issue number, a machine's path.
And scenarios/README.md names every shipped scenario.
Exit 0 when all holds; 1 with a list otherwise.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SKIP = {"build", "out", ".git"}
LINK = re.compile(r"\[[^\]]+\]\(([^)\s]+)\)")
UNSEEN = [(re.compile(r"\bissues? \d+"), "an issue number"),
          (re.compile(r"/work/|/tmp/|/root/"), "a machine's path")]


def documents():
    for path in sorted(ROOT.rglob("*.md")):
        if not SKIP.intersection(path.relative_to(ROOT).parts):
            yield path


def anchor(heading):
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    found = set()
    in_fence = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_fence = not in_fence
        elif not in_fence and re.match(r"#+ ", line):
            found.add(anchor(line.lstrip("#")))
    return found


def check_links(doc, problems):
    text = doc.read_text(encoding="utf-8")
    for target in LINK.findall(text):
        if re.match(r"[a-z]+:", target):
            continue  # a web address
        file_part, _, fragment = target.partition("#")
        dest = (doc.parent / file_part).resolve() if file_part else doc
        rel = doc.relative_to(ROOT)
        if not dest.exists():
            problems.append(f"{rel}: link to {target}: no such file")
        elif fragment and dest.is_file() and fragment not in anchors(dest):
            problems.append(f"{rel}: link to {target}: no heading with that anchor")
    for pattern, what in UNSEEN:
        for number, line in enumerate(text.splitlines(), 1):
            if pattern.search(line):
                problems.append(f"{doc.relative_to(ROOT)}:{number}: names {what}: {line.strip()[:100]}")


def check_scenarios_listed(problems):
    listing = (ROOT / "scenarios" / "README.md").read_text(encoding="utf-8")
    for scenario in sorted((ROOT / "scenarios").glob("*.yaml")):
        if f"`{scenario.stem}`" not in listing:
            problems.append(f"scenarios/README.md does not describe {scenario.name}")


def main():
    problems = []
    for doc in documents():
        check_links(doc, problems)
    check_scenarios_listed(problems)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    print("documentation: every link resolves, nothing unseen is named, every scenario is described")
    return 0


if __name__ == "__main__":
    sys.exit(main())
