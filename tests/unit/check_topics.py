#!/usr/bin/env python3
"""idl/topics.txt is the one table of radreg's topics; this holds the rest to it:
  - every line is TOPIC TYPE WRITERS READERS, the type a struct of idl/radreg.idl, the roles
    among site, registrar and display, one topic per type;
  - docs/service.md's topic table has a row for every topic with its type, and no other topic;
  - no C++ source of services/ spells a topic's name as a string (they take the table's);
  - deploy/security/make-pki.sh names no topic itself (it reads the table).
Usage: check_topics.py TOP. Prints each problem as FILE[:LINE]: what; exit 1 if any."""
import os
import re
import sys

TOP = sys.argv[1]
ROLES = {"site", "registrar", "display"}
problems = []

idl = open(os.path.join(TOP, "idl", "radreg.idl"), encoding="utf-8").read()
structs = set(re.findall(r"\bstruct\s+(\w+)", idl))

topics = {}
table = os.path.join("idl", "topics.txt")
for n, line in enumerate(open(os.path.join(TOP, table), encoding="utf-8"), 1):
    if line.startswith("#") or not line.strip():
        continue
    fields = line.split()
    where = f"{table}:{n}"
    if len(fields) != 4:
        problems.append(f"{where}: want TOPIC TYPE WRITERS READERS, got {line.strip()!r}")
        continue
    topic, type_, writers, readers = fields
    if not re.fullmatch(r"radreg/[a-z_]+", topic):
        problems.append(f"{where}: topic {topic!r} is not radreg/<lower_case>")
    if type_ not in structs:
        problems.append(f"{where}: type {type_} is no struct of idl/radreg.idl")
    if type_ in topics.values():
        problems.append(f"{where}: type {type_} has a topic already (one topic per type)")
    for role in writers.split(",") + readers.split(","):
        if role not in ROLES:
            problems.append(f"{where}: role {role!r} is none of {', '.join(sorted(ROLES))}")
    topics[topic] = type_

docs = os.path.join("docs", "service.md")
rows = {}
for n, line in enumerate(open(os.path.join(TOP, docs), encoding="utf-8"), 1):
    m = re.match(r"^\| `(radreg/[a-z_]+)` \| `(\w+)`", line)
    if m:
        rows[m.group(1)] = (m.group(2), n)
for topic, type_ in topics.items():
    if topic not in rows:
        problems.append(f"{docs}: no row for {topic} ({type_}) in the topic table")
    elif rows[topic][0] != type_:
        problems.append(f"{docs}:{rows[topic][1]}: {topic} is of type {rows[topic][0]} there, {type_} in {table}")
for topic, (type_, n) in rows.items():
    if topic not in topics:
        problems.append(f"{docs}:{n}: {topic} is not in {table}")

for root, dirs, names in os.walk(os.path.join(TOP, "services")):
    for name in names:
        if not name.endswith((".cpp", ".hpp")):
            continue
        path = os.path.join(root, name)
        for n, line in enumerate(open(path, encoding="utf-8"), 1):
            for topic in re.findall(r"\"(radreg/[a-z_]+)\"", line):
                if topic in topics:
                    problems.append(f"{os.path.relpath(path, TOP)}:{n}: spells \"{topic}\"; take it from {table}")

pki = os.path.join("deploy", "security", "make-pki.sh")
for n, line in enumerate(open(os.path.join(TOP, pki), encoding="utf-8"), 1):
    if line.lstrip().startswith("#"):
        continue
    for topic in re.findall(r"radreg/[a-z_]+", line):
        if topic in topics:
            problems.append(f"{pki}:{n}: names {topic}; the roles' topics come from {table}")

for p in problems:
    print(p)
print(f"topics: {len(problems)} problems" if problems else f"topics: {len(topics)} in {table}, every one in the docs; none spelled elsewhere")
sys.exit(1 if problems else 0)
