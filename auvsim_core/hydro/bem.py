"""Added mass of the bare hull from 3-D potential flow: a boundary-element solution through capytaine.

The hull is meshed as a body of revolution and the six radiation problems of a rigid body are solved
in an unbounded fluid, the deeply submerged limit (no free surface, no sea bottom), with capytaine's
Rankine source kernel (Ancellin & Dias 2019, JOSS 4(36), 1341) and its direct boundary integral
equation (Green's third identity for the potential φ on the panels):

    ½ φ + ∫ φ ∂G/∂n dS = ∫ G ∂φ/∂n dS,   ∂φ_j/∂n = n · ψ_j   (ψ_j: the motion field of dof j)

and m_ij = −ρ ∫ φ_j n · ψ_i dS, n out of the body into the fluid (Newman 1977, Marine Hydrodynamics, §4.13).
Without a free surface there are no waves: the added mass does not depend on frequency, and it is
the value that both of capytaine's free-surface limits (ω → 0 under a rigid lid, ω → ∞) tend to as
the submergence grows. capytaine accepts ``free_surface = inf`` (unbounded fluid), so that is used.

capytaine is an optional dependency (``pip install .[bem]``), imported inside the functions only.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from auvsim_core.errors import BemUnavailableError, DesignError
from auvsim_core.hull.base import FloatArray, Hull

N_AXIAL = 80  # panels along the meridian (cosine-clustered): spheroid error < 0.3 % at 80 × 64
N_THETA = 64  # panels around the hull (the rotation symmetry's order)

# The SNAME body axes e_x (forward), e_y (starboard), e_z (down) in capytaine's coordinates (hull_mesh).
SNAME_AXES = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])

# Row/column order of M_A: surge, sway, heave, roll, pitch, yaw (body axes, about the CB).
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")

# The SNAME derivative of each entry of M_A that the 6×6 layout of added_mass.added_mass_matrix holds:
# M_A[i, j] = −(derivative). The other entries vanish for a body of revolution.
SNAME_ENTRIES: dict[str, tuple[int, int]] = {
    "Xudot": (0, 0),
    "Yvdot": (1, 1),
    "Zwdot": (2, 2),
    "Kpdot": (3, 3),
    "Mqdot": (4, 4),
    "Nrdot": (5, 5),
    "Yrdot": (1, 5),
    "Nvdot": (5, 1),
    "Zqdot": (2, 4),
    "Mwdot": (4, 2),
}


@dataclass(frozen=True)
class BemResult:
    """The BEM added mass of a bare hull.

    Parameters
    ----------
    matrix : ndarray (6, 6)
        M_A [kg, kg m, kg m²] about the CB in body axes (x forward, y starboard, z down), rows and
        columns surge, sway, heave, roll, pitch, yaw; the layout of ``added_mass.added_mass_matrix``
        (M_A[1, 5] = −Yrdot, M_A[2, 4] = −Zqdot, ...). Symmetric: the symmetric part of the panel
        solution. Positive definite in the five dofs that move fluid; roll about the axis of a body
        of revolution moves none, so M_A[3, 3] = Kpdot ≈ 0 (|·| < 1e-9 of the rest).
    asymmetry : float
        max |M − Mᵀ| / max |M| of the panel solution before symmetrising [-]: a measure of its
        discretisation error.
    rho : float
        Water density [kg/m³].
    n_axial : int
        Requested panels along the meridian, nose to tail [-].
    n_meridian : int
        Panels along the meridian as meshed: the joins and the caps' rings added [-].
    n_theta : int
        Panels around the hull [-].
    n_panels : int
        Panels of the whole mesh [-].
    solve_time_s : float
        Wall time of meshing, matrices and solution [s].
    capytaine_version : str
        The solver's version.
    """

    matrix: FloatArray
    asymmetry: float
    rho: float
    n_axial: int
    n_meridian: int
    n_theta: int
    n_panels: int
    solve_time_s: float
    capytaine_version: str

    def derivatives(self) -> dict[str, float]:
        """The SNAME added-mass derivatives: Xudot = −M_A[0, 0], Yrdot = −M_A[1, 5], ...

        Returns
        -------
        dict of str to float
            The ten added-mass derivatives of :data:`SNAME_ENTRIES` [kg, kg m, kg m²].
        """
        return {name: 0.0 - float(self.matrix[i, j]) for name, (i, j) in SNAME_ENTRIES.items()}

    def to_dict(self) -> dict[str, Any]:
        """The JSON of the result.

        Returns
        -------
        dict of str to Any
            The fields above (``rho_kg_m3`` for ``rho``), the dof names and :meth:`derivatives`.
        """
        return {
            "dofs": list(DOFS),
            "matrix": [[float(v) for v in row] for row in self.matrix],
            "derivatives": self.derivatives(),
            "asymmetry": self.asymmetry,
            "rho_kg_m3": self.rho,
            "n_axial": self.n_axial,
            "n_meridian": self.n_meridian,
            "n_theta": self.n_theta,
            "n_panels": self.n_panels,
            "solve_time_s": self.solve_time_s,
            "capytaine_version": self.capytaine_version,
        }


def bem_added_mass(
    hull: Hull, cb_from_nose_m: float, rho: float, *, n_axial: int = N_AXIAL, n_theta: int = N_THETA
) -> BemResult:
    """The 6×6 added-mass matrix of the bare hull about its CB, from capytaine in an unbounded fluid.

    Parameters
    ----------
    hull : Hull
        The hull of revolution (``hull.radius(x)`` from the nose tip).
    cb_from_nose_m : float
        Centre of buoyancy from the nose tip, the origin of the body axes [m].
    rho : float
        Water density [kg/m³].
    n_axial : int
        Panels along the meridian, nose to tail, cosine-clustered toward the ends [-]; the joins of
        the profile are added, and a blunt end gets a disc cap with its own rings.
    n_theta : int
        Panels around the hull [-].

    Returns
    -------
    BemResult
        M_A and the mesh sizes, panel count and time.

    Raises
    ------
    DesignError
        A mesh size too small, a CB outside the hull or a density not > 0.
    BemUnavailableError
        capytaine is not installed.

    References
    ----------
    Ancellin, M. & Dias, F. (2019). Capytaine: a Python-based linear potential flow solver.
    Journal of Open Source Software 4(36), 1341.

    Examples
    --------
    A sphere of radius b has M_A = ½ ρ (4/3)π b³ in translation (Lamb 1932, §92):

    >>> from auvsim_core.hull.offsets import OffsetsHull
    >>> import numpy as np
    >>> t = np.linspace(0.0, np.pi, 41)
    >>> sphere = OffsetsHull(0.2, 0.2, x_m=tuple(0.1 - 0.1 * np.cos(t)), r_m=tuple(0.1 * np.sin(t)))
    >>> m = bem_added_mass(sphere, 0.1, 1000.0, n_axial=40, n_theta=32).matrix
    >>> round(float(m[1, 1] / (0.5 * 1000.0 * 4.0 / 3.0 * np.pi * 0.1**3)), 2)
    1.0
    """
    _check_positive_int("n_axial", n_axial, 4)
    _check_positive_int("n_theta", n_theta, 3)
    if not 0.0 < cb_from_nose_m < hull.length_m:
        raise DesignError("cb_from_nose_m", cb_from_nose_m, f"inside the hull, 0 < x < {hull.length_m}")
    if not rho > 0.0:
        raise DesignError("rho", rho, "> 0")
    cpt = _capytaine()
    start = time.perf_counter()
    mesh = hull_mesh(hull, cb_from_nose_m, n_axial=n_axial, n_theta=n_theta)
    centres = np.asarray(mesh.faces_centers)
    normals = np.asarray(mesh.faces_normals)  # out of the body, into the fluid
    areas = np.asarray(mesh.faces_areas)
    # The six dofs are the SNAME translations and rotations written in capytaine's coordinates
    # (SNAME_AXES), so M_A comes out in SNAME order and sign, with no rotation afterwards.
    # n · ψ_j: translations ψ = e_k, rotations ψ = e_k × (c − CB), the CB at the origin.
    motions = [np.broadcast_to(e, centres.shape) for e in SNAME_AXES] + [
        np.cross(e, centres) for e in SNAME_AXES
    ]
    normal_velocity = np.column_stack([np.sum(m * normals, axis=1) for m in motions])
    single, double = _influence_matrices(cpt, mesh)
    potential = _solve_block_circulant(single, double, normal_velocity)
    raw = -rho * normal_velocity.T @ (areas[:, None] * potential)  # m_ij = −ρ ∫ φ_j n·ψ_i dS
    # The exact M_A is symmetric (Green's reciprocity, Newman 1977 §4.13); the panel solution is so only
    # to its discretisation error, which is kept as ``asymmetry``, and the symmetric part is returned.
    matrix = 0.5 * (raw + raw.T)
    asymmetry = float(np.max(np.abs(raw - raw.T)) / np.max(np.abs(raw)))
    return BemResult(
        matrix=matrix,
        asymmetry=asymmetry,
        rho=rho,
        n_axial=n_axial,
        n_meridian=int(mesh.wedge.nb_faces),
        n_theta=n_theta,
        n_panels=int(mesh.nb_faces),
        solve_time_s=time.perf_counter() - start,
        capytaine_version=str(cpt.__version__),
    )


def hull_mesh(hull: Hull, cb_from_nose_m: float, *, n_axial: int = N_AXIAL, n_theta: int = N_THETA) -> Any:
    """capytaine's RotationSymmetricMesh of the hull: the meridian (:func:`meridian`) turned n_theta times.

    Axes. capytaine's rotation symmetry is about its z axis, so the hull's axis is put on z_c with the
    nose toward +z_c and the CB at the origin: z_c = x_CB − x_nose, the SNAME x. The SNAME body axes
    are then e_x = +z_c, e_y = +y_c, e_z = −x_c (``SNAME_AXES``; a proper rotation, e_x × e_y = e_z).

    Parameters
    ----------
    hull : Hull
        The hull of revolution.
    cb_from_nose_m : float
        Centre of buoyancy from the nose tip, put at capytaine's origin [m].
    n_axial : int
        Panels along the meridian (:func:`meridian`) [-].
    n_theta : int
        Panels around the hull [-].

    Returns
    -------
    capytaine.RotationSymmetricMesh
        The mesh, normals out of the body.
    """
    cpt = _capytaine()
    x_from_nose, r = meridian(hull, n_axial)
    z_c = cb_from_nose_m - x_from_nose
    # Tail to nose, z_c non-decreasing: capytaine sorts the profile by z (a stable sort, so the rings of a
    # cap, at one z, keep this order) and orients the normals out of the body from that order.
    points = np.column_stack([r, np.zeros_like(r), z_c])[::-1]
    return cpt.RotationSymmetricMesh.from_profile_points(points, n=n_theta)


def meridian(hull: Hull, n_axial: int) -> tuple[FloatArray, FloatArray]:
    """Points (x from the nose [m], r [m]) of the meridian, nose to tail, with a disc cap on a blunt end.

    Stations are cosine-clustered toward both ends (the curvature of a rounded end and the edge of a
    blunt one are there), plus the joins of the profile. A blunt end of radius r_e gets rings
    r = r_e sin(½π k/n_c), k = 0 … n_c − 1, clustered toward the edge, with n_c ≈ 2 n_axial r_e / L.

    Parameters
    ----------
    hull : Hull
        The hull of revolution.
    n_axial : int
        Panels along the meridian before the joins and the caps are added [-].

    Returns
    -------
    tuple of FloatArray
        (x from the nose [m], r [m]), nose to tail, caps included.
    """
    length = hull.length_m
    s = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n_axial + 1)))
    x = np.union1d(s * length, [j for j in hull.joins_m() if 0.0 < j < length])
    r = hull.radius(x)
    tol = 1e-6 * hull.diameter_m
    parts_x, parts_r = [x], [r]
    for end, r_end, sign in ((0, r[0], 1), (-1, r[-1], -1)):
        if r_end > tol:
            n_cap = max(2, math.ceil(2.0 * n_axial * r_end / length))
            rings = r_end * np.sin(0.5 * math.pi * np.arange(n_cap) / n_cap)  # axis first, edge excluded
            cap_x, cap_r = np.full(n_cap, x[end]), rings
            if sign > 0:  # nose cap: axis → edge, before the hull's first station
                parts_x.insert(0, cap_x)
                parts_r.insert(0, cap_r)
            else:  # tail cap: edge → axis, after the last station
                parts_x.append(cap_x)
                parts_r.append(cap_r[::-1])
    return np.concatenate(parts_x), np.concatenate(parts_r)


def _influence_matrices(cpt: ModuleType, mesh: Any) -> tuple[FloatArray, FloatArray]:
    """First columns of blocks (n_theta, m, m) of capytaine's single-layer S and double-layer D matrices.

    Only the Rankine term 1/(4π|x − ξ|) is used (``free_surface = inf``), so the wave-term tabulation of
    the Green function is made as small as it can be, in memory (its warning is silenced).
    """
    log = logging.getLogger("capytaine.green_functions.delhommeau")
    level = log.level
    log.setLevel(logging.ERROR)
    try:
        green = cpt.Delhommeau(
            tabulation_nr=2, tabulation_nz=2, tabulation_nb_integration_points=3, tabulation_cache_dir=None
        )
    finally:
        log.setLevel(level)
    engine = cpt.DefaultMatrixEngine(green_function=green)
    single, double = engine.build_matrices(
        mesh,
        mesh,
        free_surface=np.inf,
        water_depth=np.inf,
        wavenumber=np.inf,
        adjoint_double_layer=False,  # the direct method's D (capytaine's BEMSolver(method="direct"))
        diagonal_term_in_double_layer=True,
    )
    return np.real(np.asarray(single.blocks)), np.real(np.asarray(double.blocks))


def _solve_block_circulant(single: FloatArray, double: FloatArray, rhs: FloatArray) -> FloatArray:
    """φ with D φ = S rhs, D and S block circulant (block (i, j) = blocks[(i − j) mod n]).

    The discrete Fourier transform over the n wedges makes both block diagonal, so n systems of size m
    are solved for all right-hand sides at once (capytaine's BlockCirculantMatrix.solve does the same
    for one; its matrix–vector product costs n² block products, the transform n log n).
    """
    n, m, _ = single.shape
    b = np.fft.fft(rhs.reshape(n, m, -1), axis=0)
    s_hat, d_hat = np.fft.fft(single, axis=0), np.fft.fft(double, axis=0)
    phi_hat = np.linalg.solve(d_hat, s_hat @ b)
    return np.real(np.fft.ifft(phi_hat, axis=0)).reshape(rhs.shape)


def _capytaine() -> ModuleType:
    try:
        import capytaine
    except ImportError as error:
        raise BemUnavailableError(
            "the BEM added mass needs capytaine, the optional extra: pip install .[bem]"
        ) from error
    return capytaine


def _check_positive_int(name: str, value: int, smallest: int) -> None:
    if not isinstance(value, int) or isinstance(value, bool) or value < smallest:
        raise DesignError(name, value, f"an integer >= {smallest}")
