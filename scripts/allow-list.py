#!/usr/bin/env python3
"""Adds a cross-check run's failing cases to an allow-list, each with its measured bounds (rounded up to two
digits) and a reason. Usage: scripts/allow-list.py REPORT.json LIST.json KEY "reason" [CASE-PREFIX ...]
REPORT: a harness --json report; KEY: the solver name, with ':qemu' for a target run; CASE-PREFIX: only the
cases whose name starts with one of these. The harness fails a listed case that gets worse, and says which
entries were not needed."""
import json, math, sys


def up(x):
    if x <= 0:
        return 0.0
    e = math.floor(math.log10(x)) - 1
    return math.ceil(x / 10**e) * 10**e


report, path, key, reason = sys.argv[1:5]
prefixes = sys.argv[5:]
failures = json.load(open(report))["failures"]
try:
    lists = json.load(open(path))
except FileNotFoundError:
    lists = {}
entries = {e["case"]: e for e in lists.get(key, [])}
for f in failures:
    if prefixes and not any(f["case"].startswith(p) for p in prefixes):
        continue
    entries[f["case"]] = {"case": f["case"], "reason": reason + " (measured: " + f["reason"] + ")",
                          "max_u_error": float("%.2g" % up(f.get("u_error", 0.0))),
                          "max_gap": float("%.2g" % up(max(f.get("gap", 0.0), 0.0))),
                          "max_violation": float("%.2g" % up(f.get("violation", 0.0)))}
lists[key] = sorted(entries.values(), key=lambda e: e["case"])
with open(path, "w") as out:
    json.dump(lists, out, indent=1, ensure_ascii=False)
    out.write("\n")
print(f"{path}: {len(lists[key])} entries for {key}")
