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

Compared with the landing's record: `result`, `first_failed` and `wave_off`
must be equal, every margin within 0.3 and the stop within 0.05 m (the
landing mode's coupling tolerance, docs/fmi-layer.md "ElektRail landing
mode"). Exit 1 otherwise.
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
                "never_synchronised", "stroke_unreachable"]
RESULT = {1: "success", 2: "failed"}
MARGIN_TOL = 0.3     # on every margin (docs/fmi-layer.md)
STOP_TOL_M = 0.05    # on the stop position [m]
NOT_JUDGED = -1e300  # a margin the record holds as -inf (JSON null)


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

        s = {n: Slave(n, fmu, p, tmp) for n, (fmu, p) in comps.items()}
        e = s["ElektRail"]
        h, t, k, out = a.step, 0.0, 0, []
        while e.get("landing.result") == 0 and t < 30.0:
            # Jacobi: outputs at t to the connected inputs, then every FMU steps t -> t + h
            vals = [(c1, i, s[c0].get(o)) for (c0, o, c1, i) in conns]
            for c1, i, x in vals:
                s[c1].set(i, x)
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
        worst_key, worst = None, 0.0
        for key, want in rec["margins"].items():
            got = e.get(f"landing.margin.{key}")
            want = NOT_JUDGED if want is None or want == -math.inf else max(want, NOT_JUDGED)
            d = 0.0 if got == want else abs(got - want)
            if d >= worst:
                worst_key, worst = key, d
        dstop = abs(stop - rec["stop_x_m"])
        print(f"seed {seed}: {k} communication steps of {h} s, t = 0 ... {t:.2f} s")
        print(f"elektrail land: result {rec['result']}, first_failed {rec['first_failed']}, "
              f"wave_off {rec['wave_off']}, capture at {rec['capture_time_s']} s, stop at {rec['stop_x_m']:.4f} m")
        print(f"FMUs (fmpy):    result {result}, first_failed {first_failed}, wave_off {wave_off}, "
              f"capture at {e.get('landing.capture_time'):.3f} s, stop at {stop:.4f} m")
        print(f"max |Δ margin| {worst:.3e} ({worst_key}; tolerance {MARGIN_TOL}), "
              f"|Δ stop| {dstop:.3e} m (tolerance {STOP_TOL_M} m)")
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
    if worst > MARGIN_TOL:
        bad.append(f"margin {worst_key} differs by {worst:.3e} > {MARGIN_TOL}")
    if dstop > STOP_TOL_M:
        bad.append(f"stop differs by {dstop:.3e} m > {STOP_TOL_M} m")
    if bad:
        sys.exit("the FMUs' landing differs from elektrail land's: " + "; ".join(bad))


if __name__ == "__main__":
    main()
