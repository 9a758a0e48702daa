"""The paper's figure panels (Fig. 9–11): path, velocities, drift and fin angles, yaw rate, depth.

matplotlib is imported here only, with the Agg backend, so the core stays importable without a display.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvsim_core.simulation.trajectory import Trajectory


def plot_trajectory(traj: Trajectory, path: str | Path | None = None, title: str | None = None) -> Any:
    """A 2×3 figure of ``traj``; saved to ``path`` (format from the suffix) when given. Returns the Figure.

    Panels: (a) path seen from above (east right, north up), (b) velocities u, v, w and U,
    (c) drift β and angle of attack α with the effective rudder and stern-plane angles,
    (d) yaw and pitch rate, (e) depth against time (down positive, drawn downwards),
    (f) depth against the horizontal distance run.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    import numpy as np

    t = traj["t_s"]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5), constrained_layout=True)
    (a, b, c), (d, e, f) = axes
    a.plot(traj["y_m"], traj["x_m"], color="C0")
    a.plot(traj["y_m"][0], traj["x_m"][0], "o", color="C2", label="start")
    a.set(xlabel="east y [m]", ylabel="north x [m]", title="(a) trajectory")
    a.set_aspect("equal", adjustable="datalim")
    a.legend(loc="best")
    for name, label in [("u_m_s", "u"), ("v_m_s", "v"), ("w_m_s", "w"), ("speed_m_s", "U")]:
        b.plot(t, traj[name], label=label)
    b.set(xlabel="t [s]", ylabel="[m/s]", title="(b) velocities")
    b.legend(loc="best")
    for name, label, style in [
        ("drift_deg", "drift β", "-"),
        ("attack_deg", "attack α", "-"),
        ("rudder_eff_deg", "rudder effective", "--"),
        ("stern_eff_deg", "stern plane effective", "--"),
        ("rudder_deg", "rudder", ":"),
        ("stern_deg", "stern plane", ":"),
    ]:
        c.plot(t, traj[name], style, label=label)
    c.set(xlabel="t [s]", ylabel="[deg]", title="(c) drift and fin angles")
    c.legend(loc="best", fontsize="small")
    d.plot(t, traj["r_deg_s"], label="yaw rate r")
    d.plot(t, traj["q_deg_s"], label="pitch rate q")
    d.set(xlabel="t [s]", ylabel="[deg/s]", title="(d) yaw and pitch rate")
    d.legend(loc="best")
    e.plot(t, traj["z_m"], color="C3")
    e.invert_yaxis()
    e.set(xlabel="t [s]", ylabel="depth z [m]", title="(e) depth")
    run = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(traj["x_m"]), np.diff(traj["y_m"])))])
    f.plot(run, traj["z_m"], color="C4")
    f.invert_yaxis()
    f.set(xlabel="horizontal distance run [m]", ylabel="depth z [m]", title="(f) depth along the path")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    maneuver = traj.meta.get("maneuver", {})
    kind = maneuver.get("type", "") if isinstance(maneuver, dict) else ""
    name = str(traj.meta.get("scenario", "trajectory"))
    design = str(traj.meta.get("design", ""))
    detail = ", ".join(part for part in (kind if kind != name else "", design) if part)
    fig.suptitle(title or (f"{name} ({detail})" if detail else name))
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig
