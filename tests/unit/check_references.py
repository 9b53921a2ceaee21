#!/usr/bin/env python3
"""Every reference in the code and the docs resolves, so that a page can move without leaving
dead pointers behind:
  - a path `docs/NAME.md` (or `deploy/…`, `tests/…`, … in a Markdown link) names a file that exists;
  - `§N`, `§N.M` of docs/design.md (in design.md itself, or on a line that names design.md)
    is one of its numbered headings;
  - a Markdown link's `#anchor` is a heading of the page it points to (GitHub's slugs);
  - `docs/NAME.md, "Title"` names a heading of that page (its start);
  - a repository path in backquotes in Markdown, one that starts with common/, services/,
    tests/, deploy/ or idl/, names a file or folder that exists; a path holding a placeholder
    (angle brackets, braces, a star or an ellipsis) is not checked.
Usage: check_references.py TOP. Prints each dead reference as FILE:LINE: what; exit 1 if any."""
import os
import re
import sys

TOP = sys.argv[1]
TEXT = (".cpp", ".hpp", ".h", ".md", ".sh", ".py", ".mjs", ".js", ".yaml", ".yml", ".idl",
        ".txt", ".cmake", ".xml", ".html", ".css", ".json")
SKIP_DIRS = {".git", "build", "node_modules"}


def files():
    for root, dirs, names in os.walk(TOP):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        for n in names:
            if n.endswith(TEXT) or n in ("Dockerfile", "CMakeLists.txt", "run"):
                yield os.path.join(root, n)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces -."""
    h = re.sub(r"`", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def headings(path):
    out, fenced = [], False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and re.match(r"^#{1,6} ", line):
            out.append(line.lstrip("#").strip())
    return out


design = os.path.join(TOP, "docs", "design.md")
sections = set()
for h in headings(design):
    m = re.match(r"^(\d+(?:\.\d+)*)\.? ", h)
    if m:
        sections.add(m.group(1))

dead = []
anchors_of = {}


def anchors(path):
    if path not in anchors_of:
        anchors_of[path] = {slug(h) for h in headings(path)} if os.path.exists(path) else set()
    return anchors_of[path]


for path in files():
    rel = os.path.relpath(path, TOP)
    if rel == os.path.join("tests", "unit", "check_references.py"):
        continue
    try:
        lines = open(path, encoding="utf-8").read().split("\n")
    except UnicodeDecodeError:
        continue
    in_design = os.path.abspath(path) == os.path.abspath(design)
    fenced = False
    for n, line in enumerate(lines, 1):
        where = f"{rel}:{n}"
        for doc in re.findall(r"docs/[A-Za-z0-9_.-]+\.md", line):
            if not os.path.exists(os.path.join(TOP, doc)):
                dead.append(f"{where}: {doc} does not exist")
        if in_design or "design.md" in line:
            for s in re.findall(r"§(\d+(?:\.\d+)*)", line):
                if s not in sections:
                    dead.append(f"{where}: §{s} is no section of docs/design.md "
                                f"(it has {', '.join(sorted(sections, key=lambda x: [int(p) for p in x.split('.')]))})")
        for doc, title in re.findall(r"(docs/[A-Za-z0-9_.-]+\.md),? \"([^\"]+)\"", line):
            target = os.path.join(TOP, doc)
            if os.path.exists(target) and not any(a.startswith(slug(title)) for a in anchors(target)):
                dead.append(f"{where}: {doc} has no section \"{title}\"")
        if not path.endswith(".md"):
            continue
        if line.startswith("```"):
            fenced = not fenced
        if fenced:
            continue
        for quoted in re.findall(r"`((?:common|services|tests|deploy|idl)/[^`\s]*)`", line):
            if re.search(r"[<>*{}…]|\.\.\.", quoted):
                continue
            candidate = quoted.rstrip("/").split(":")[0]
            if not os.path.exists(os.path.join(TOP, candidate)):
                dead.append(f"{where}: `{quoted}` does not exist")
        for target in re.findall(r"\]\(([^)\s]+)\)", line):
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            file_part, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(resolved):
                dead.append(f"{where}: link to {target}: {os.path.relpath(resolved, TOP)} does not exist")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                dead.append(f"{where}: link to {target}: no heading with anchor #{anchor}")

for d in dead:
    print(d)
print(f"references: {len(dead)} dead" if dead else "references: every one resolves")
sys.exit(1 if dead else 0)
