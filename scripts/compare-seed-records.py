#!/usr/bin/env python3
"""Compare two runs of `--example seed_records` (the same case and seeds):
success counts with the two-proportion z and the paired McNemar z,
first-failure counts, margin means (with standard errors) over the seeds captured by each run, and the per-seed
differences: result flips and max |delta| of every quantity where both
captured at the same instant.

usage: scripts/compare-seed-records.py BEFORE.jsonl AFTER.jsonl
"""
import json
import math
import sys
from collections import Counter


def load(p):
    return [json.loads(l) for l in open(p) if l.strip()]


a, b = load(sys.argv[1]), load(sys.argv[2])
assert [r["seed"] for r in a] == [r["seed"] for r in b], "different seeds"
n = len(a)
sa, sb = sum(r["success"] for r in a), sum(r["success"] for r in b)
p = (sa + sb) / (2 * n)
z = (sb - sa) / n / math.sqrt(2 * p * (1 - p) / n) if 0 < p < 1 else 0.0
print(f"seeds {n}: successes {sa} -> {sb}, z {z:+.2f}")
# paired seeds: McNemar's z on the discordant pairs
lost = sum(1 for r, s in zip(a, b) if r["success"] and not s["success"])
gained = sum(1 for r, s in zip(a, b) if s["success"] and not r["success"])
zm = (gained - lost) / math.sqrt(gained + lost) if gained + lost else 0.0
print(f"paired: {lost} seeds succeed only before, {gained} only after, McNemar z {zm:+.2f}")
fa = Counter(r["first_failed"] for r in a if not r["success"])
fb = Counter(r["first_failed"] for r in b if not r["success"])
print("first failures:", {k: (fa.get(k, 0), fb.get(k, 0)) for k in sorted(set(fa) | set(fb))})
keys = sorted(a[0]["margins"])
print("margin means over captured seeds (before | after, ± s.e.):")
for k in keys:
    def ms(rs):
        v = [r["margins"][k] for r in rs if r["captured"] and r["margins"][k] > -1e299]
        if len(v) < 2:
            return float("nan"), float("nan")
        m = sum(v) / len(v)
        s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))
        return m, s
    (m1, s1), (m2, s2) = ms(a), ms(b)
    zz = (m2 - m1) / math.sqrt(s1 ** 2 + s2 ** 2) if s1 > 0 or s2 > 0 else 0.0
    print(f"  {k:24} {m1:+.4f} ± {s1:.4f} | {m2:+.4f} ± {s2:.4f}  ({zz:+.2f} s.e.)")
flips = [r["seed"] for r, s in zip(a, b) if r["success"] != s["success"] or r["first_failed"] != s["first_failed"]]
print(f"per-seed decision flips (result or first_failed): {len(flips)} {flips[:20]}")
qs = ["dx_m", "dy_m", "dvx_m_s", "sink_rate_m_s", "dz_m", "dyaw_rad", "dpitch_rad", "droll_rad", "stop_x_m"]
if "dx_m" not in a[0]:
    # take-off records (seed_records launch_*): their own quantities
    qs = [k for k in a[0] if k not in ("seed", "success", "first_failed", "captured", "capture_time_s", "margins")]
same = [(r, s) for r, s in zip(a, b) if r["capture_time_s"] == s["capture_time_s"]]
moved = n - len(same)
mx = {}
for q in qs:
    mx[q] = max((abs(r[q] - s[q]) for r, s in same), default=0.0)
for k in keys:
    mx["margin." + k] = max((0.0 if r["margins"][k] == s["margins"][k] else abs(r["margins"][k] - s["margins"][k]) for r, s in same), default=0.0)
print(f"same capture instant (or both none): {len(same)} of {n} (moved {moved}); max |delta| there:")
items = list(mx.items())
for i in range(0, len(items), 4):
    print("   ", ", ".join(f"{k} {v:.2e}" for k, v in items[i:i + 4]))
