#!/usr/bin/env python3
"""Compare two outputs of the landing bench's `--records N` (two builds, the
same seeds): per scenario the successes, the per-seed flips (result or first
failed criterion differ) and, over the seeds without a flip, max |delta| of
every quantity (capture quantities, margins, times, peaks, stop, works).

usage: scripts/compare-bench-records.py BEFORE.txt AFTER.txt
(each: `BENCH --records 2000 > FILE`, BENCH the path printed by
`cargo bench -p elektrail-offshore --bench landing --no-run`)
"""
import math
import sys


def load(p):
    out = {}
    for line in open(p):
        f = line.split()
        if len(f) < 4:
            continue
        name, seed, result, ff = f[0], int(f[1]), f[2], f[3]
        q = {}
        for kv in f[4:]:
            k, v = kv.split("=", 1)
            q[k] = float(v)
        out.setdefault(name, {})[seed] = (result, ff, q)
    return out


a, b = load(sys.argv[1]), load(sys.argv[2])
assert a.keys() == b.keys(), "different scenarios"
for name in a:
    ra, rb = a[name], b[name]
    assert ra.keys() == rb.keys(), f"{name}: different seeds"
    sa = sum(r[0] == "Success" for r in ra.values())
    sb = sum(r[0] == "Success" for r in rb.values())
    flips = [s for s in ra if ra[s][:2] != rb[s][:2]]
    mx = {}
    identical = 0
    for s in ra:
        if s in flips:
            continue
        qa, qb = ra[s][2], rb[s][2]
        identical += all(
            qa[k] == qb[k] or (math.isnan(qa[k]) and math.isnan(qb[k])) for k in qa
        )
        for k in qa:
            x, y = qa[k], qb[k]
            if x == y or (math.isnan(x) and math.isnan(y)):
                d = 0.0
            elif math.isnan(x) or math.isnan(y):
                d = math.inf
            else:
                d = abs(x - y)
            if d > mx.get(k, (-1.0, 0))[0]:
                mx[k] = (d, s)
    print(
        f"{name}: seeds {len(ra)}, successes {sa} -> {sb}, flips {len(flips)}"
        f" {flips[:8]}, records bit-equal {identical}"
    )
    cap = ["dx_m", "dy_m", "dvx_m_s", "sink_rate_m_s", "dz_m", "dyaw_rad", "dpitch_rad", "droll_rad"]
    print("  capture quantities: " + ", ".join(f"{k} {mx[k][0]:.1e}" for k in cap if k in mx))
    margins = [k for k in mx if k.startswith("margin.")]
    if margins:
        k = max(margins, key=lambda k: mx[k][0])
        print(f"  any margin: {mx[k][0]:.1e} ({k}, seed {mx[k][1]})")
    rest = [k for k in mx if k not in cap and not k.startswith("margin.")]
    print("  " + ", ".join(f"{k} {mx[k][0]:.1e}" for k in rest))
