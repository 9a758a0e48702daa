"""The stability analysis as a plain-text table (its JSON is ``Stability.to_dict()``)."""

from __future__ import annotations

from auvsim_core.stability.linear import MODEL_TEXT
from auvsim_core.stability.plane import INDEX_UNIT
from auvsim_core.stability.result import Stability
from auvsim_core.stability.roots import root_text

TITLES = {"horizontal": "horizontal (sway-yaw: v, r)", "vertical": "vertical (heave-pitch: w, q, theta)"}


def stability_to_text(result: Stability) -> str:
    """A plain-text table: per plane the roots, indices, neutral point and verdict
    (``auvsim stability --format txt``).

    Parameters
    ----------
    result : Stability
        Both planes of one design at one speed (``stability.stability``).

    Returns
    -------
    str
        The table, the model's assumptions as comments at the end, ending in a newline.
    """
    lines = [
        f"# stability of the straight level run: {result.design_name} ({result.method}), "
        f"U = {result.speed_m_s:g} m/s (derivatives at {result.derivatives_speed_m_s:g} m/s)",
    ]
    if result.user_given:
        lines.append(f"# user-given derivatives: {', '.join(result.user_given)}")
    for plane in (result.horizontal, result.vertical):
        lines += ["", TITLES[plane.plane]]
        rows: list[tuple[str, str, str]] = [
            (f"eigenvalue {i + 1}", root_text(z, pair=False).removesuffix(" /s"), "1/s")
            for i, z in enumerate(plane.eigenvalues)
        ]
        index_name = plane.index_name
        rows += [
            ("stable", "yes" if plane.stable else "no", ""),
            (f"index {index_name}", f"{plane.index:.6g}", INDEX_UNIT),
            (f"index {index_name}'", f"{plane.index_nondimensional:.6g}", "-"),
            *((f"hurwitz {k}", f"{v:.6g}", plane.hurwitz_units[k]) for k, v in plane.hurwitz.items()),
            ("neutral point from CB", f"{plane.neutral_point_m:+.4f}", "m"),
            ("static margin x_g - x_np", f"{plane.static_margin_m:+.4f}", "m"),
            ("static margin / L", f"{plane.static_margin_m / plane.length_m:+.4f}", "-"),
        ]
        lines += [f"  {label:<28} {value:>24}  {unit}" for label, value, unit in rows]
        lines += [f"  verdict: {plane.verdict}", f"  why: {plane.reason}"]
        if "with_roll" in plane.extra:
            roll = plane.extra["with_roll"]
            word = "stable" if roll["stable"] else "unstable"
            largest = roll["largest_real_part_per_s"]
            lines.append(f"  check with roll (v, p, r, phi): {word}, largest real part {largest:+.4g} /s")
            mode = roll["roll"]
            if mode["damping_ratio"] is not None:
                lines.append(
                    f"  roll mode: damping ratio {mode['damping_ratio']:.4g}, "
                    f"natural frequency {mode['natural_frequency_rad_s']:.4g} rad/s"
                    + (
                        f", halves in {mode['time_to_half_s']:.4g} s"
                        if mode["time_to_half_s"]
                        else ", does not decay"
                    )
                )
    lines += ["", *(f"# {line}" for line in MODEL_TEXT)]
    return "\n".join(lines) + "\n"
