#!/usr/bin/env python3
"""The offshore landing as the three FMUs of target/fmu/OffshoreLanding.ssp
under fmpy (an explicit master loop that follows the SSD: components,
parameter bindings, connections), compared with `elektrail land --record`
for the same seed and sea.

    cargo run -p elektrail-fmu --bin package-fmu --release
    cargo build --release
    .venv/bin/python examples/fmpy_offshore_landing.py [--seed 11] [--step 0.02] [--csv out.csv]

The system (docs/fmi-layer.md, "OffshoreLanding.ssp"): UavApproach.fmu's
aircraft, measured track and headwind and PlatformMotion.fmu's 6-DOF
platform motion (`sea.landing_seed` = the seed: the sea of `land --seed`)
drive ElektRail.fmu's landing mode (operation 3: the landing's
synchronisation controller and capture judgement), whose `wave_off` drives
UavApproach. Jacobi coupling with zero-order hold at the communication step
(--step, default 20 ms), from t = 0 until ElektRail's `landing.result` is set.

UavApproach steps its aircraft on the landing's own grid: ElektRail's step
schedule (`landing.planned`, `landing.fine_from`, `landing.window_end`) is
connected to UavApproach's inputs of the same names.

Compared with the landing's record: `result`, `first_failed` and `wave_off`
must be equal and every margin within its derived coupling tolerance
(docs/fmi-layer.md "Coupling tolerance"; the same derivation as
fmu-export/tests/coupling_tolerance/mod.rs): the extrapolation of the held
inputs over the communication step, with the largest changes of the FMUs'
outputs over one step measured in this run, against the same landing on the
platform's exact motion (`coupling.deck_node_s` = 0, what PlatformMotion.fmu
gives), and against the record itself plus the record's own deck-node error
(its margins' distance to that landing). Exit 1 otherwise.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
# landing.first_failed codes (docs/fmi-layer.md, "ElektRail landing mode")
FIRST_FAILED = [None, "dx_m", "dy_m", "dvx_m_s", "sink_rate_m_s", "dz_m", "dyaw_rad", "dpitch_rad",
                "droll_rad", "stop_x_m", "uav_accel_m_s2", "carriage_accel_m_s2", "cord_strain",
                "never_synchronised", "stroke_unreachable", "time_limit"]
RESULT = {1: "success", 2: "failed"}
NOT_JUDGED = -1e300  # a margin the record holds as -inf (JSON null)
# UavApproach outputs the tolerance needs, and the capture criteria in the
# order of the record's tolerances
SERIES = ["uav.vx", "uav.vy", "uav.vz", "uav.roll", "uav.pitch", "uav.yaw",
          "nav.x", "nav.y", "nav.z", "nav.vx", "nav.vy", "nav.vz", "nav.yaw"]
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
# the vertical actuator's complementary filter (elektrail_offshore::interface::
# VerticalFilter::TAU_Z_S, TAU_V_S; assumed there) [s]
TAU_Z, TAU_V = 0.2, 0.3
# the window's along-track motor tracker: bandwidth [rad/s] and damping ratio
# (elektrail_offshore::sync::Tracker::default(); assumed there)
TRACKER_OMEGA, TRACKER_ZETA = 8.0, 0.9


def wrap_pi(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


class Changes:
    """Largest changes over one communication step from the first fine step
    to the window's end: UavApproach's velocity and attitude, the navigation
    innovation, the platform's accelerations (coupling_tolerance::Changes)."""

    def __init__(self, h):
        self.h, self.c, self.dacc, self.t_fine, self.prev = h, [0.0] * 13, [0.0] * 6, 0.0, None

    def note(self, t, fine_from, window_end, valid, row, acc):
        h = self.h
        if not (fine_from - h <= t <= window_end + h and valid):
            return
        if self.prev:
            p, a = self.prev
            for i in range(13):
                if 6 <= i < 9:
                    d = row[i] - p[i] - p[i + 3] * h
                elif i in (5, 12):
                    d = wrap_pi(row[i] - p[i])
                else:
                    d = row[i] - p[i]
                self.c[i] = max(self.c[i], abs(d))
            for i in range(6):
                self.dacc[i] = max(self.dacc[i], abs(acc[i] - a[i]))
        self.prev = (row, acc)
        self.t_fine = window_end - fine_from


def derived_tolerance(ch, rec):
    """{margin key: tolerance} (coupling_tolerance::derived_tolerance)."""
    h, c, inp = ch.h, ch.c, rec["inputs"]
    tol, ia, cp = inp["tolerances"], inp["interface"], inp["coupling"]
    dv, datt, jp, jv, jy = c[0:3], c[3:6], c[6:9], c[9:12], c[12]
    grid = [cp["dt_approach_s"], cp["dt_s"], cp["dt_window_s"], cp["dt_rail_s"]]
    late = 0.0 if all(abs(round(g / h) * h - g) < 1e-9 for g in grid) else 1.0
    gain = lambda w: 1.0 - math.exp(-w * h)
    e_pos = lambda i: 0.5 * dv[i] * h
    t_s = 1.0 / inp["nav"]["rate_hz"]
    acc = lambda w: 1.0 / (1.0 - math.exp(-w * t_s))  # late samples adding up
    wl, wv, wy = (ia[k]["bandwidth_rad_s"] for k in ("lateral", "vertical", "yaw"))
    lat = late * (gain(wl) * jp[1] + h * jv[1]) * acc(wl)
    dz_f = (h / TAU_Z) * jp[2] * acc(1.0 / TAU_Z)
    dv_f = (h / TAU_V) * jv[2] * acc(1.0 / TAU_V)
    vert_pos = late * (dz_f + dv_f / wv)
    vert_rate = late * 2.0 * (wv * dz_f + dv_f)
    yaw = late * gain(wy) * jy * acc(wy)
    # the along-track motor tracker (offshore sync::Tracker::default())
    w_t, z_t = TRACKER_OMEGA, TRACKER_ZETA
    sq = math.sqrt(1.0 - z_t * z_t)
    a_e = w_t * w_t * jp[0] + 2.0 * z_t * w_t * jv[0]
    track_vel = late * h * a_e / sq * acc(z_t * w_t)
    track_pos = late * (0.5 * h * h * a_e + h * a_e / (w_t * sq)) * acc(z_t * w_t)
    rail = inp["sea"]["rail"]
    lever = abs(rail["x_m"]) + rec["rail_length_m"] + abs(rail["z_m"])
    jerk = (ch.dacc[0] + ch.dacc[2] + lever * (ch.dacc[3] + ch.dacc[4])) / h
    tau_e = max(h - 0.5 * cp["dt_window_s"], 0.0)
    car_pos = 0.5 * jerk * tau_e * ch.t_fine ** 2
    car_vel = jerk * tau_e * ch.t_fine
    dv_x = dv[0] + car_vel + track_vel
    t = {
        "dx_m": (e_pos(0) + car_pos + track_pos) / tol["dx_m"],
        "dy_m": (e_pos(1) + lat) / tol["dy_m"],
        "dvx_m_s": dv_x / tol["dvx_m_s"],
        "sink_rate_m_s": (dv[2] + vert_rate) / tol["sink_rate_m_s"],
        "dz_m": (e_pos(2) + vert_pos) / tol["dz_m"],
        "dyaw_rad": (datt[2] + yaw) / tol["dyaw_rad"],
        "dpitch_rad": datt[1] / tol["dpitch_rad"],
        "droll_rad": datt[0] / tol["droll_rad"],
    }
    for key in ("stop_x_m", "uav_accel_m_s2", "carriage_accel_m_s2", "cord_strain"):
        m = rec["margins"][key]
        m = 0.0 if m is None else m
        t[key] = max(1.0 - m, 0.0) * 2.0 * dv_x / rec["v_sync_m_s"] + (car_pos + track_pos) / rec["rail_length_m"]
    return t


def margin(rec, key):
    """A record's margin as ElektRail outputs it (not judged: NOT_JUDGED)."""
    m = rec["margins"][key]
    return NOT_JUDGED if m is None or m == -math.inf else max(m, NOT_JUDGED)


def deck_node_error(rec, exact):
    """{margin key: |Δ|} between the record (deck nodes every coupling.deck_node_s)
    and the same landing on the exact deck (coupling_tolerance::deck_node_error)."""
    same = (rec["result"], rec["first_failed"], rec["wave_off"]) == (
        exact["result"], exact["first_failed"], exact["wave_off"])
    a, b = rec["capture_time_s"], exact["capture_time_s"]
    if not same or (a is None) != (b is None) or (a is not None and abs(a - b) >= 1e-9):
        sys.exit("the landing's deck nodes move its decision or capture instant")
    return {k: 0.0 if margin(rec, k) == margin(exact, k) else abs(margin(rec, k) - margin(exact, k))
            for k in rec["margins"]}


def read_ssd(ssp, into):
    """Components {name: (fmu path, {param: (type, value)})} and connections."""
    with zipfile.ZipFile(ssp) as z:
        z.extractall(into)
    root = ET.parse(os.path.join(into, "SystemStructure.ssd")).getroot()
    comps = {}
    for c in root.iterfind(".//ssd:Component", NS):
        params = {}
        for p in c.iterfind(".//ssv:Parameter", NS):
            (v,) = list(p)
            params[p.get("name")] = (v.tag.split("}")[1], v.get("value"))
        comps[c.get("name")] = (os.path.join(into, c.get("source")), params)
    conns = [
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in root.iterfind(".//ssd:Connection", NS)
    ]
    return comps, conns


class Slave:
    """One FMU of the system: instantiated, parameters bound, initialised at 0."""

    def __init__(self, name, fmu, params, into):
        self.md = read_model_description(fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        d = os.path.join(into, name)
        with zipfile.ZipFile(fmu) as z:
            z.extractall(d)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=d,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for n, (_, val) in params.items():
            self.set(n, val)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, n, val):
        v = self.vars[n]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(val)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(val)])
        elif v.type == "String":
            self.fmu.setString([v.valueReference], [str(val)])
        else:
            self.fmu.setBoolean([v.valueReference], [val in (True, 1, "true", "1")])

    def get(self, n):
        v = self.vars[n]
        f = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger, "Boolean": self.fmu.getBoolean}[v.type]
        return f([v.valueReference])[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, help="landing seed (default: the SSD's)")
    ap.add_argument("--step", type=float, default=0.02, help="communication step [s]")
    ap.add_argument("--ssp", default=os.path.join(ROOT, "target/fmu/OffshoreLanding.ssp"))
    ap.add_argument("--elektrail", default=os.path.join(ROOT, "target/release/elektrail"))
    ap.add_argument("--csv", help="write the master's samples here")
    a = ap.parse_args()
    if not (0.0 < a.step <= 0.1):
        sys.exit(f"--step {a.step}: allowed (0, 0.1] s")

    with tempfile.TemporaryDirectory() as tmp:
        comps, conns = read_ssd(a.ssp, tmp)
        sea = comps["PlatformMotion"][1]
        seed = a.seed if a.seed is not None else int(comps["UavApproach"][1]["seed"][1])
        if not 0 <= seed < 2**64:
            sys.exit(f"--seed {seed}: allowed 0 ... {2**64 - 1}")
        if seed <= 2**31 - 1:
            comps["UavApproach"][1]["seed"] = ("Integer", str(seed))
            comps["PlatformMotion"][1]["sea.landing_seed"] = ("Integer", str(seed))
        else:
            # beyond FMI 2.0's Integer (e.g. a campaign's sample seed): the
            # String parameters, which take precedence (docs/fmi-layer.md)
            comps["UavApproach"][1]["seed_u64"] = ("String", str(seed))
            comps["PlatformMotion"][1]["sea.landing_seed_u64"] = ("String", str(seed))
        # the landing of the SSD's sea and rail point, for the seed
        cmd = [a.elektrail, "land", "--hs", sea["sea.Hs"][1], "--tp", sea["sea.Tp"][1],
               "--rail-x", sea["rail.x"][1], "--rail-y", sea["rail.y"][1], "--rail-z", sea["rail.z"][1],
               "--seed", str(seed), "--record", os.path.join(tmp, "land.json")]
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
        if rc not in (0, 1):
            sys.exit(f"elektrail land failed to run (exit {rc}): {' '.join(cmd)}")
        rec = json.load(open(os.path.join(tmp, "land.json")))
        # the same landing on the platform's exact motion (deck synthesised at
        # every evaluation), as PlatformMotion.fmu gives it
        inputs = dict(rec["inputs"])
        inputs["coupling"] = dict(inputs["coupling"], deck_node_s=0.0)
        with open(os.path.join(tmp, "exact_inputs.json"), "w") as f:
            json.dump(inputs, f)
        cmd = [a.elektrail, "land", "--inputs", os.path.join(tmp, "exact_inputs.json"),
               "--seed", str(seed), "--record", os.path.join(tmp, "exact.json")]
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
        if rc not in (0, 1):
            sys.exit(f"elektrail land failed to run (exit {rc}): {' '.join(cmd)}")
        exact = json.load(open(os.path.join(tmp, "exact.json")))
        node = deck_node_error(rec, exact)

        s = {n: Slave(n, fmu, p, tmp) for n, (fmu, p) in comps.items()}
        e = s["ElektRail"]
        h, t, k, out = a.step, 0.0, 0, []
        u, pm = s["UavApproach"], s["PlatformMotion"]
        ch = Changes(h)
        while e.get("landing.result") == 0 and t < 30.0:
            # Jacobi: outputs at t to the connected inputs, then every FMU steps t -> t + h
            vals = [(c1, i, s[c0].get(o)) for (c0, o, c1, i) in conns]
            for c1, i, x in vals:
                s[c1].set(i, x)
            ch.note(t, e.get("landing.fine_from"), e.get("landing.window_end"), u.get("nav.valid"),
                    [u.get(n) for n in SERIES], [pm.get(f"platform.{d}_acc") for d in DOFS])
            t1 = (k + 1) * h
            for sl in s.values():
                sl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t1 - t)
            t, k = t1, k + 1
            u = s["UavApproach"]
            out.append([t, u.get("uav.x"), u.get("uav.z"), u.get("nav.x"), e.get("carriage.x"),
                        e.get("phase"), e.get("landing.result")])

        result = RESULT.get(e.get("landing.result"), "running")
        first_failed = FIRST_FAILED[e.get("landing.first_failed")]
        wave_off = bool(e.get("wave_off"))
        stop = e.get("landing.stop_x")
        derived = derived_tolerance(ch, rec)
        # against the landing on the exact deck: the derived tolerance alone
        ratio_exact, key_exact = 0.0, None
        for key, tk in derived.items():
            got, want = e.get(f"landing.margin.{key}"), margin(exact, key)
            d = 0.0 if got == want else abs(got - want)
            if d / tk >= ratio_exact:
                key_exact, ratio_exact = key, d / tk
        # against the record: plus its deck-node error
        tols = {k: v + node[k] for k, v in derived.items()}
        worst_key, worst, ratio = None, 0.0, 0.0
        for key, tk in tols.items():
            got, want = e.get(f"landing.margin.{key}"), margin(rec, key)
            d = 0.0 if got == want else abs(got - want)
            worst = max(worst, d)
            if d / tk >= ratio:
                worst_key, ratio = key, d / tk
        dstop = abs(stop - rec["stop_x_m"])
        print(f"seed {seed}: {k} communication steps of {h} s, t = 0 ... {t:.2f} s")
        print(f"elektrail land: result {rec['result']}, first_failed {rec['first_failed']}, "
              f"wave_off {rec['wave_off']}, capture at {rec['capture_time_s']} s, stop at {rec['stop_x_m']:.4f} m")
        print(f"FMUs (fmpy):    result {result}, first_failed {first_failed}, wave_off {wave_off}, "
              f"capture at {e.get('landing.capture_time'):.3f} s, stop at {stop:.4f} m")
        print(f"max |Δ margin| {worst:.3e}, |Δ stop| {dstop:.3e} m; worst |Δ margin| / derived tolerance "
              f"{ratio:.3f} ({worst_key}, tolerance {tols[worst_key]:.2e}, of which the record's deck nodes "
              f"{node[worst_key]:.2e}); against the landing on the exact deck {ratio_exact:.3f} ({key_exact})")
        for sl in s.values():
            sl.fmu.terminate()
            sl.fmu.freeInstance()
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "uav.x", "uav.z", "nav.x", "carriage.x", "phase", "landing.result"])
            w.writerows(out)
    bad = []
    if result != rec["result"]:
        bad.append(f"result {result} vs {rec['result']}")
    if first_failed != rec["first_failed"]:
        bad.append(f"first_failed {first_failed} vs {rec['first_failed']}")
    if wave_off != rec["wave_off"]:
        bad.append(f"wave_off {wave_off} vs {rec['wave_off']}")
    if ratio > 1.0:
        bad.append(f"margin {worst_key} differs by {ratio:.3f} of its derived tolerance {tols[worst_key]:.2e}")
    if ratio_exact > 1.0:
        bad.append(f"margin {key_exact} differs from the exact-deck landing's by {ratio_exact:.3f} "
                   f"of its derived tolerance {derived[key_exact]:.2e}")
    if bad:
        sys.exit("the FMUs' landing differs from elektrail land's: " + "; ".join(bad))


if __name__ == "__main__":
    main()
