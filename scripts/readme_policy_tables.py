#!/usr/bin/python3
"""Regenerate the policy tables in README.md from the committed results.

Usage: scripts/readme_policy_tables.py PROGRAM   (run from anywhere)

Runs `PROGRAM policy table` over bench/results/policy-*-cpu/*/results_*.json
and puts its Tables 1, 2 and 4 (Table 3 repeats Table 1's CoTPC rows) in
README.md, from the "#### Table 1" heading up to "What they say so far:",
with their headings one level down to sit under the README's own. The
README's tables are this script's output: edit the results, not the tables.
"""
import glob
import os
import subprocess
import sys

KEEP = ("Table 1:", "Table 2:", "Table 4:")
START = "#### Table 1:"
END = "What they say so far:"


def tables(program, root):
    results = sorted(glob.glob(os.path.join(root, "bench/results/policy-*-cpu/*/results_*.json")))
    if not results:
        sys.exit("readme_policy_tables: no bench/results/policy-*-cpu/*/results_*.json under " + root)
    text = subprocess.run([program, "policy", "table", "--results", *results],
                          check=True, capture_output=True, text=True).stdout
    sections, current = [], None
    for line in text.splitlines():
        if line.startswith("### "):
            current = [] if line[4:].startswith(KEEP) else None
            if current is not None:
                sections.append(current)
                line = "#" + line
        if current is not None:
            current.append(line)
    if len(sections) != len(KEEP):
        sys.exit(f"readme_policy_tables: `policy table` printed {len(sections)} of the {len(KEEP)} tables kept")
    return "\n".join("\n".join(s).rstrip("\n") + "\n" for s in sections)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[2])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    readme = os.path.join(root, "README.md")
    text = open(readme, encoding="utf-8").read()
    start, end = text.find(START), text.find(END)
    if start < 0 or end < start:
        sys.exit(f"readme_policy_tables: {readme}: no '{START}' ... '{END}' span")
    new = text[:start] + tables(sys.argv[1], root) + "\n" + text[end:]
    tmp = readme + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(new)
    os.replace(tmp, readme)
    print("readme_policy_tables: README.md", "unchanged" if new == text else "updated")


if __name__ == "__main__":
    main()
