"""The simulator exports' round trips and dropped shares, per target, on fig5-myring and remus100.

python bench/exports.py [TARGET ...]   (all the registry's targets when none is named)

For each target and design: the file is written at 1 m/s and flown through the target's force law
as tests/test_export_gz_sim.py, tests/test_export_uuv.py and tests/test_export_mss.py write it from
the target's source (fed only from the file; MSS's as Octave reads it; PVS's module flown by PVS's
loop as tests/test_export_pvs.py transcribes it), with the
fin angles of AUVSIM's run of the kept model; the 15 deg turn's tactical diameter and the 20/20
zigzag's first two overshoots (fins at 20 deg, switch at 20 deg: the design's servo limit raised
from 15 to 20 deg, tests/test_export_gz_sim.py's round_trip_design) of the round trip, of
AUVSIM's kept model and of AUVSIM's full model; then each dropped item's share over the paper's
15 deg turn (the header's lines). For gz-sim and uuv, a diagnostic round trip more: the target's law
with its fin lift's difference from AUVSIM's (normal to the local flow, with its speed squared:
vehicle.flow_normal_fin_lift) taken out, which is what the round trip's reference, AUVSIM's kept
model, lacks. Stonefish and HoloOcean have no round trip (the issue asks none): their shares only.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import tempfile
from collections.abc import Callable
from typing import Any

import numpy as np
import test_export_mss
import test_export_pvs
import test_export_uuv
from test_export_gz_sim import (  # the force laws live in the tests, independent of the core
    TURN,
    ZIGZAG,
    GzVehicle,
    auvsim_run,
    fly,
    less_fin_law,
    overshoots,
    round_trip_design,
    tactical_diameter,
)

from auvsim_core.dynamics.model import VehicleModel
from auvsim_core.export.simulators.catalog import TARGETS
from auvsim_core.export.simulators.vehicle import (
    dropped_shares,
    export_vehicle,
)


def uuv_flyer(text: str, kept: VehicleModel | None = None) -> Callable[..., dict[str, Any]]:
    path = Path(tempfile.mkdtemp()) / "vehicle.xacro"
    path.write_text(text)
    cls = (
        test_export_uuv.UuvVehicle
        if kept is None
        else less_fin_law(test_export_uuv.UuvVehicle, kept, sweep=False)
    )
    sim = cls(path)
    return lambda t, rudder, stern, speed: test_export_uuv.fly(sim, t, rudder, stern, speed)


def gz_flyer(text: str, kept: VehicleModel | None = None) -> Callable[..., dict[str, Any]]:
    sim = (GzVehicle if kept is None else less_fin_law(GzVehicle, kept, sweep=True))(text)
    return lambda t, rudder, stern, speed: fly(sim, t, rudder, stern, speed)


def mss_flyer(text: str) -> Callable[..., dict[str, Any]]:
    folder = Path(tempfile.mkdtemp())
    name = text.split("(", 1)[0].split("=")[-1].strip()  # function [xdot, U, M, P] = <name>(x, ui)
    (folder / f"{name}.m").write_text(text)
    read = test_export_mss.octave(folder, name, np.zeros((1, 12)), np.zeros((1, 3)))  # Octave reads it
    sim = test_export_mss.MssVehicle(read["P"])
    return lambda t, rudder, stern, speed: test_export_mss.fly(sim, t, rudder, stern)


def pvs_flyer(text: str) -> Callable[..., dict[str, Any]]:
    folder = Path(tempfile.mkdtemp())
    name = text.split("\nclass ", 1)[1].split(":", 1)[0]

    def flown(t: np.ndarray, rudder: np.ndarray, stern: np.ndarray, speed: float) -> dict[str, Any]:
        # PVS's loop at 0.01 s, the fin angles given as commands (its actuator follows them)
        sim = test_export_pvs.make(folder, text, name)
        n_rpm = sim.n_trim
        steps = round(t[-1] / test_export_pvs.DT)
        path = test_export_pvs.simulate(
            sim, steps, lambda time: np.array([np.interp(time, t, rudder), np.interp(time, t, stern), n_rpm])
        )
        return {k: t if k == "t" else np.interp(t, path["t"], v) for k, v in path.items()}

    return flown


FLYERS = {
    "gz-sim": gz_flyer,
    "gz-sim-legacy": gz_flyer,
    "uuv": uuv_flyer,
    "mss": mss_flyer,
    "pvs": pvs_flyer,
}
"""Each target's force law (the tests'), built from the file."""


FIN_LAW = {"gz-sim", "gz-sim-legacy", "uuv"}
"""The targets whose fin lift is normal to the local flow (LiftDrag, TwoLines)."""


def round_trip(target: str, name: str) -> None:
    design = round_trip_design(name)
    entry = TARGETS[target]
    vehicle = export_vehicle(design, 1.0, entry.reductions)
    text = entry.write(vehicle)
    length = design.hull.length_m
    print(f"\n{target} / {name} (L = {length} m)")
    if target in FLYERS:
        flown = {"round trip": FLYERS[target](text)}
        if target in FIN_LAW:
            flown["less fin law"] = FLYERS[target](text, vehicle.kept)  # type: ignore[call-arg]
        full = export_vehicle(design, 1.0, ())
        out = {}
        for label, v in (("full", full), ("kept", vehicle)):
            turn = auvsim_run(v, TURN, 40.0)
            zig = auvsim_run(v, ZIGZAG, 40.0)
            out[label] = (turn.metrics["tactical_diameter_m"], zig.metrics["overshoot_angles_deg"][:2])
        tc, zc = turn.run.columns, zig.run.columns
        t = zc.kernel("t")[::10]
        for label, fn in flown.items():
            path = fn(tc.kernel("t")[::10], tc.kernel("rudder")[::10], tc.kernel("stern")[::10], 1.0)
            td = tactical_diameter(path, TURN["start_s"])
            path = fn(t, zc.kernel("rudder")[::10], zc.kernel("stern")[::10], 1.0)
            os_ = overshoots(path, t, zc.kernel("rudder_cmd")[::10], ZIGZAG["switch_deg"], ZIGZAG["start_s"])[
                :2
            ]
            out[label] = (td, os_)
        for label, (td, os_) in out.items():
            shots = ", ".join(f"{x:.2f}" for x in os_)
            diameter = f"tactical diameter {td:7.3f} m ({td / length:5.2f} L)"
            print(f"  {label:<12} {diameter}  overshoots [{shots}] deg")
    for share in dropped_shares(vehicle):
        print(f"  dropped: {share.text()}")
    if target in FIN_LAW:
        added = [line for line in text.splitlines() if line.startswith("added by the target's fin law")]
        print(f"  {added[0].split(': ', 1)[1]}")


def main() -> None:
    for target in sys.argv[1:] or TARGETS:  # python bench/exports.py [TARGET ...]
        for name in ("fig5-myring", "remus100"):
            round_trip(target, name)


if __name__ == "__main__":
    main()
