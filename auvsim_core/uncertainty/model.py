"""The uncertainty model: a distribution on each physical input of the estimation, and its source.

Each input of :class:`~auvsim_core.hydro.factors.InputFactors` is a lognormal factor of median 1
and log-standard deviation σ: the factor exp(σ z), z standard normal, is positive, so every sample
keeps the signs of the terms it scales (and M_A positive semi-definite, the reciprocal pairs
together: ``hydro/factors.py``). σ of a family is derived from the validation page's scatter for
that family (docs/validation.md, docs/bem.md): the root mean square of ln(model / reference) over
the family's rows in :data:`VALIDATION_ROWS`,

    σ_family = sqrt(mean(ln(r_i)²)),

a spread that holds the model's bias and its scatter alike (the bias is not corrected: that would
calibrate the model on its validation set). A family of two inputs whose product is what the rows
measure (c_d and η of the cross flow; the fins' lift slope and their interference) splits the
variance equally, σ_input = σ_family / √2. A family without rows (the propeller's K_T) is exact
unless the request gives it a σ. :func:`leave_one_out` checks the coverage: the 5–95 % band fitted
on the other vehicles' rows, does it hold each row of the vehicle left out?
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from auvsim_core.errors import DesignError
from auvsim_core.hydro.factors import InputFactors

Z95 = 1.6448536269514722
"""The standard normal's 95th percentile: the 5–95 % band is ±Z95 σ in ln(factor)."""


@dataclass(frozen=True)
class ValidationRow:
    """One term of the validation page: the model over its reference.

    Parameters
    ----------
    family : str
        The input family whose scatter the row measures.
    vehicle : str
        The validation vehicle (a leave-one-out unit).
    term : str
        The term compared.
    ratio : float
        Model / reference, the default model ("after") [-].
    source : str
        Where the ratio is printed.
    """

    family: str
    vehicle: str
    term: str
    ratio: float
    source: str


_VALIDATION = "docs/validation.md (bench/validation.py), after / measured"
_BEM = "docs/bem.md's reference BEM (tests/data/bem_reference.json), default end-corrected strip / BEM"
_BEM_AXIAL = "docs/bem.md's reference BEM (tests/data/bem_reference.json), default ring sources / BEM"

VALIDATION_ROWS: tuple[ValidationRow, ...] = (
    # the bare hull's linear terms, captive model: Roddy (1990), DTRC/SHD-1298-08, Table 4
    ValidationRow("hull_lift", "SUBOFF AFF-1", "Yv'", 2.75, _VALIDATION),
    ValidationRow("hull_lift", "SUBOFF AFF-1", "Nv'", 0.75, _VALIDATION),
    ValidationRow("hull_lift", "SUBOFF AFF-1", "Yr'", 3.04, _VALIDATION),
    ValidationRow("hull_lift", "SUBOFF AFF-1", "Nr'", 1.65, _VALIDATION),
    # Pirajuba, identified from sea trials (Cardenas et al., the paper's Table 6): the sway
    # derivative is the hull's lift with the fins'; the rotary terms are the fins' share mostly
    ValidationRow("hull_lift", "Pirajuba", "Y_uv", 0.71, _VALIDATION),
    ValidationRow("fins", "Pirajuba", "Y_R", 1.33, _VALIDATION),
    ValidationRow("fins", "Pirajuba", "N_ur", 1.39, _VALIDATION),
    ValidationRow("cross_flow", "Pirajuba", "Y_vv", 1.29, _VALIDATION),
    # the hull's added mass against the 3-D BEM (potential flow, capytaine; a model, not a measurement)
    ValidationRow("added_mass_lateral", "fig5-myring", "Yvdot", 1.0099, _BEM),
    ValidationRow("added_mass_lateral", "fig5-myring", "Mqdot", 1.0348, _BEM),
    ValidationRow("added_mass_lateral", "suboff-auv", "Yvdot", 1.0104, _BEM),
    ValidationRow("added_mass_lateral", "suboff-auv", "Mqdot", 1.0380, _BEM),
    ValidationRow("added_mass_lateral", "remus100", "Yvdot", 1.0033, _BEM),
    ValidationRow("added_mass_lateral", "remus100", "Mqdot", 1.0177, _BEM),
    ValidationRow("added_mass_axial", "fig5-myring", "Xudot", 1.0031, _BEM_AXIAL),
    ValidationRow("added_mass_axial", "suboff-auv", "Xudot", 1.0052, _BEM_AXIAL),
    ValidationRow("added_mass_axial", "remus100", "Xudot", 1.0019, _BEM_AXIAL),
)
"""The rows each family's σ is derived from (REMUS 100's table is left out: Prestero's own
estimates, not measurements)."""


@dataclass(frozen=True)
class Input:
    """One sampled input: a factor of :class:`InputFactors`.

    Parameters
    ----------
    name : str
        The factor's name (``InputFactors`` field).
    family : str
        Its family (a row family of :data:`VALIDATION_ROWS`, and the group of the indices).
    share : float
        The fraction of the family's log-variance it carries (1, or ½ for a family of two) [-].
    what : str
        The input in words.
    """

    name: str
    family: str
    share: float
    what: str


INPUTS: tuple[Input, ...] = (
    Input("hull_lift", "hull_lift", 1.0, "the hull's linear lift (Yuv, Zuw, Nuv, Muw, rotary terms)"),
    Input("cross_flow_cd", "cross_flow", 0.5, "the hull's cross-flow drag coefficient c_d"),
    Input("cross_flow_eta", "cross_flow", 0.5, "the hull's cross-flow finite-length factor η"),
    Input("fin_lift_slope", "fins", 0.5, "the fins' lift slope C_Lα"),
    Input("fin_interference", "fins", 0.5, "the fin–body interference increment K − 1"),
    Input(
        "added_mass_lateral", "added_mass_lateral", 1.0, "the hull's sway, heave, pitch and yaw added mass"
    ),
    Input("added_mass_axial", "added_mass_axial", 1.0, "the hull's surge added mass Xudot"),
    Input("propeller_kt", "propeller_kt", 1.0, "the propeller's thrust coefficient K_T(J)"),
)
"""The inputs, in the order of the sample's columns (that of :class:`InputFactors`)."""

FAMILIES = tuple(dict.fromkeys(i.family for i in INPUTS))
"""The families, in order: the groups of the sensitivity indices."""

assert tuple(i.name for i in INPUTS) == InputFactors.names(), "INPUTS follows InputFactors"


def family_sigma(rows: Sequence[ValidationRow], family: str) -> float | None:
    """σ of ln(factor) of ``family`` from ``rows``: sqrt(mean(ln(ratio)²)); None without rows.

    Parameters
    ----------
    rows : Sequence[ValidationRow]
        Validation rows (e.g. :data:`VALIDATION_ROWS`, or all but one vehicle's).
    family : str
        The family.

    Returns
    -------
    float or None
        σ [-].

    Examples
    --------
    >>> round(family_sigma(VALIDATION_ROWS, "cross_flow"), 4)  # ln(1.29)
    0.2546
    """
    logs = [math.log(r.ratio) for r in rows if r.family == family]
    return math.sqrt(sum(x * x for x in logs) / len(logs)) if logs else None


def leave_one_out(rows: Sequence[ValidationRow] = VALIDATION_ROWS) -> dict[str, Any]:
    """The coverage of the 5–95 % band by leaving one validation vehicle out.

    For each family and each of its vehicles: σ fitted on the family's rows of the other vehicles,
    and whether each row of the vehicle left out lies in exp(±Z95 σ). A family with one vehicle
    cannot be checked this way and says so.

    Parameters
    ----------
    rows : Sequence[ValidationRow]
        The validation rows.

    Returns
    -------
    dict
        ``families``: per family ``checks`` (vehicle, sigma fitted on the others, rows held of
        rows) or ``not_checked`` (why); ``held``, ``rows`` and ``coverage`` over every check, and
        ``nominal`` 0.90.

    Examples
    --------
    >>> loo = leave_one_out()
    >>> loo["held"], loo["rows"], loo["families"]["cross_flow"]["not_checked"]
    (10, 14, 'one vehicle (Pirajuba): no other vehicle to fit on')
    """
    out: dict[str, Any] = {}
    held_all = total = 0
    for family in dict.fromkeys(r.family for r in rows):
        mine = [r for r in rows if r.family == family]
        vehicles = list(dict.fromkeys(r.vehicle for r in mine))
        if len(vehicles) < 2:
            out[family] = {"not_checked": f"one vehicle ({vehicles[0]}): no other vehicle to fit on"}
            continue
        checks = []
        for vehicle in vehicles:
            sigma = family_sigma([r for r in mine if r.vehicle != vehicle], family)
            assert sigma is not None
            left = [r for r in mine if r.vehicle == vehicle]
            held = sum(1 for r in left if abs(math.log(r.ratio)) <= Z95 * sigma)
            checks.append({"vehicle": vehicle, "sigma": sigma, "held": held, "rows": len(left)})
            held_all, total = held_all + held, total + len(left)
        out[family] = {"checks": checks}
    return {
        "families": out,
        "held": held_all,
        "rows": total,
        "coverage": held_all / max(1, total),
        "nominal": 0.90,
    }


@dataclass(frozen=True)
class DerivativeUncertainty:
    """User-given uncertainty of overridden derivatives: a multivariate normal about their values.

    Parameters
    ----------
    names : tuple of str
        The derivatives (each in the design's ``derivatives_override``).
    standard_errors : tuple of float
        Their standard deviations, in their own units [SI].
    correlation : np.ndarray
        Their correlation matrix (identity when independent) [-].
    path : str
        Where the request gave them, for the errors and the model table.
    """

    names: tuple[str, ...]
    standard_errors: tuple[float, ...]
    correlation: np.ndarray
    path: str

    def mixing(self) -> np.ndarray:
        """A matrix A with A Aᵀ = the covariance (from its eigen-decomposition: a semi-definite one too).

        Returns
        -------
        np.ndarray
            (n, n) [SI].
        """
        se = np.asarray(self.standard_errors)
        cov = self.correlation * np.outer(se, se)
        w, v = np.linalg.eigh(cov)
        return np.asarray(v * np.sqrt(np.clip(w, 0.0, None)))


@dataclass(frozen=True)
class DesignInput:
    """User-given uncertainty of a number of the design document: normal about its value.

    Parameters
    ----------
    path : str
        Its dotted path in the design document (``fins.rudder.area_m2``).
    value : float
        The design's value, in the field's unit [SI].
    sigma : float
        Relative standard deviation (0.02: ± 2 %) [-].
    """

    path: str
    value: float
    sigma: float


@dataclass(frozen=True)
class UncertaintyModel:
    """The spreads in force: σ of each input and the user's derivative uncertainties.

    Parameters
    ----------
    sigmas : dict[str, float]
        σ of ln(factor) of each input of :data:`INPUTS` (0: exact) [-].
    sources : dict[str, str]
        Where each σ comes from.
    derivatives : tuple of DerivativeUncertainty
        User-given uncertainties of overridden derivatives.
    exact_overrides : tuple of str
        Overridden derivatives without an uncertainty: exact.
    design_inputs : tuple of DesignInput
        User-given uncertainties of the design document's numbers.
    """

    sigmas: dict[str, float]
    sources: dict[str, str]
    derivatives: tuple[DerivativeUncertainty, ...] = ()
    exact_overrides: tuple[str, ...] = ()
    design_inputs: tuple[DesignInput, ...] = ()

    @property
    def dimension(self) -> int:
        """Columns of a sample: one per input, one per uncertain derivative, one per design input."""
        return len(INPUTS) + sum(len(d.names) for d in self.derivatives) + len(self.design_inputs)

    @property
    def groups(self) -> list[str]:
        """The family of each column (``derivatives_override``, ``design_inputs`` after the inputs')."""
        n = sum(len(d.names) for d in self.derivatives)
        return (
            [i.family for i in INPUTS]
            + ["derivatives_override"] * n
            + ["design_inputs"] * len(self.design_inputs)
        )

    def design_document(self, base: Mapping[str, Any], z: np.ndarray) -> dict[str, Any]:
        """The design document with its uncertain numbers drawn from the sample's row ``z``.

        Parameters
        ----------
        base : Mapping[str, Any]
            The design document.
        z : np.ndarray
            The sample's row [-].

        Returns
        -------
        dict
            A copy, each design input at value × (1 + σ z).
        """
        import copy

        out = copy.deepcopy(dict(base))
        k = self.dimension - len(self.design_inputs)
        for j, given in enumerate(self.design_inputs):
            *parents, leaf = given.path.split(".")
            node = out
            for key in parents:
                node = node[key]
            node[leaf] = given.value * (1.0 + given.sigma * float(z[k + j]))
        return out

    def factors(self, z: np.ndarray) -> InputFactors:
        """The input factors of one sample's standard normal row ``z``.

        Parameters
        ----------
        z : np.ndarray
            The sample's row (at least ``len(INPUTS)`` columns) [-].

        Returns
        -------
        InputFactors
            exp(σ z) of each input.
        """
        return InputFactors(
            **{i.name: math.exp(self.sigmas[i.name] * float(z[k])) for k, i in enumerate(INPUTS)}
        )

    def overrides(self, base: Mapping[str, float], z: np.ndarray) -> dict[str, float]:
        """The design's overrides with the uncertain ones drawn from the sample's row ``z``.

        Parameters
        ----------
        base : Mapping[str, float]
            The design's ``derivatives_override`` [SI].
        z : np.ndarray
            The sample's row [-].

        Returns
        -------
        dict of str to float
            The overrides of this sample [SI].
        """
        out = dict(base)
        k = len(INPUTS)
        for d in self.derivatives:
            n = len(d.names)
            shift = d.mixing() @ np.asarray(z[k : k + n], dtype=float)
            out |= {name: base[name] + float(s) for name, s in zip(d.names, shift, strict=True)}
            k += n
        return out

    def table(self) -> list[dict[str, Any]]:
        """The ``uncertainty_model`` of a result: each input's name, family, distribution, spread, source.

        Returns
        -------
        list of dict
            One row per input, per uncertain derivative and per exact override.
        """
        rows = [
            {
                "name": i.name,
                "family": i.family,
                "distribution": "lognormal, median 1" if self.sigmas[i.name] > 0 else "exact",
                "spread": self.sigmas[i.name],
                "spread_meaning": "standard deviation of ln(factor)",
                "what": i.what,
                "source": self.sources[i.name],
            }
            for i in INPUTS
        ]
        for d in self.derivatives:
            correlated = len(d.names) > 1 and not np.allclose(d.correlation, np.eye(len(d.names)))
            rows += [
                {
                    "name": name,
                    "family": "derivatives_override",
                    "distribution": "normal, correlated" if correlated else "normal",
                    "spread": se,
                    "spread_meaning": "standard deviation, in the derivative's unit",
                    "what": f"the overridden {name}",
                    "source": f"user-given ({d.path})",
                }
                for name, se in zip(d.names, d.standard_errors, strict=True)
            ]
        rows += [
            {
                "name": given.path,
                "family": "design_inputs",
                "distribution": "normal",
                "spread": given.sigma,
                "spread_meaning": "relative standard deviation",
                "what": f"the design's {given.path} = {given.value:g}",
                "source": f"user-given (uncertainty.inputs.{given.path})",
            }
            for given in self.design_inputs
        ]
        rows += [
            {
                "name": name,
                "family": "derivatives_override",
                "distribution": "exact",
                "spread": 0.0,
                "spread_meaning": "none: the override replaces the estimate",
                "what": f"the overridden {name}",
                "source": "derivatives_override without an uncertainty: exact",
            }
            for name in self.exact_overrides
        ]
        return rows


def default_sources() -> tuple[dict[str, float], dict[str, str]]:
    """σ and source of each input from :data:`VALIDATION_ROWS` (module docstring).

    Returns
    -------
    sigmas : dict of str to float
        σ of ln(factor) [-].
    sources : dict of str to str
        How each σ was derived.
    """
    sigmas, sources = {}, {}
    for i in INPUTS:
        rows = [r for r in VALIDATION_ROWS if r.family == i.family]
        sigma = family_sigma(VALIDATION_ROWS, i.family)
        if sigma is None:
            sigmas[i.name] = 0.0
            sources[i.name] = "no validation row (docs/validation.md has none for it): exact unless given"
            continue
        sigmas[i.name] = sigma * math.sqrt(i.share)
        terms = ", ".join(f"{r.vehicle} {r.term} {r.ratio:g}" for r in rows)
        split = "" if i.share == 1.0 else f", × √{i.share:g} (the family's variance split between its inputs)"
        sources[i.name] = f"rms ln(model/reference) of {terms} ({rows[0].source}){split}"
    return sigmas, sources


def parse_model(
    doc: Any,
    override: Mapping[str, float],
    path: str = "uncertainty",
    design: Mapping[str, Any] | None = None,
) -> UncertaintyModel:
    """The uncertainty model of a request's ``uncertainty`` object over the defaults.

    ``{"families": {FAMILY or INPUT: {"sigma": s}}, "derivatives": {NAME: {"sigma": s}} or
    [{"names": [...], "standard_errors": [...], "correlation": [[...]]}]}``: a family's (or one
    input's) σ of ln(factor); an overridden derivative's relative σ (``sigma``: 0.05 for ±5 %), or
    a set of overridden derivatives with absolute standard errors and their correlation matrix;
    ``"inputs": {PATH: {"sigma": s}}``, a number of the design document (``fins.rudder.area_m2``)
    normal about its value with relative σ.

    Parameters
    ----------
    doc : Any
        The ``uncertainty`` object (None: the defaults).
    override : Mapping[str, float]
        The design's ``derivatives_override`` [SI].
    path : str
        The object's path in the request, for the errors.
    design : Mapping[str, Any] or None
        The design document, where ``inputs`` paths are looked up.

    Returns
    -------
    UncertaintyModel
        The spreads in force.

    Raises
    ------
    DesignError
        A negative σ or standard error, a correlation matrix that is not symmetric positive
        semi-definite with a unit diagonal, a derivative that the design does not override, an
        unknown family or key, each naming its field.
    """
    sigmas, sources = default_sources()
    doc = {} if doc is None else doc
    if not isinstance(doc, Mapping):
        raise DesignError(path, doc, "an object")
    for key in doc:
        if key not in ("families", "derivatives", "inputs"):
            raise DesignError(f"{path}.{key}", doc[key], "one of the keys families, derivatives, inputs")
    families = doc.get("families") or {}
    if not isinstance(families, Mapping):
        raise DesignError(f"{path}.families", families, "an object of family or input: {sigma}")
    for key, spec in families.items():
        where = f"{path}.families.{key}"
        chosen = [i for i in INPUTS if key in (i.name, i.family)]
        if not chosen:
            names = ", ".join(dict.fromkeys([*FAMILIES, *InputFactors.names()]))
            raise DesignError(where, key, f"one of {names}")
        sigma = _sigma(spec, where)
        for i in chosen:
            sigmas[i.name] = sigma * math.sqrt(i.share) if key == i.family else sigma
            sources[i.name] = f"user-given ({where})"
    derivatives = _derivatives(doc.get("derivatives"), override, f"{path}.derivatives")
    uncertain = {n for d in derivatives for n in d.names}
    exact = tuple(sorted(n for n in override if n not in uncertain))
    inputs = _design_inputs(doc.get("inputs"), design or {}, f"{path}.inputs")
    return UncertaintyModel(sigmas, sources, derivatives, exact, inputs)


def _design_inputs(doc: Any, design: Mapping[str, Any], path: str) -> tuple[DesignInput, ...]:
    if doc is None:
        return ()
    if not isinstance(doc, Mapping):
        raise DesignError(path, doc, "an object {PATH: {sigma}} of numbers of the design document")
    out = []
    for key, spec in doc.items():
        where = f"{path}.{key}"
        node: Any = design
        for part in str(key).split("."):
            node = node.get(part) if isinstance(node, Mapping) else None
        if isinstance(node, bool) or not isinstance(node, int | float):
            raise DesignError(
                where, key, "the dotted path of a number of the design document (fins.rudder.area_m2)"
            )
        out.append(DesignInput(str(key), float(node), _sigma(spec, where)))
    return tuple(out)


def _sigma(spec: Any, where: str) -> float:
    if not isinstance(spec, Mapping) or set(spec) != {"sigma"}:
        raise DesignError(where, spec, 'an object {"sigma": s}')
    return _non_negative(spec["sigma"], f"{where}.sigma")


def _non_negative(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise DesignError(where, value, "a finite number ≥ 0")
    if value < 0:
        raise DesignError(where, value, "≥ 0 (a standard deviation)")
    return float(value)


def _derivatives(doc: Any, override: Mapping[str, float], path: str) -> tuple[DerivativeUncertainty, ...]:
    if doc is None:
        return ()
    out: list[DerivativeUncertainty] = []
    if isinstance(doc, Mapping):  # independent relative sigmas
        for name, spec in doc.items():
            where = f"{path}.{name}"
            _overridden(name, override, where)
            sigma = _sigma(spec, where)
            out.append(DerivativeUncertainty((name,), (sigma * abs(override[name]),), np.eye(1), where))
        return tuple(out)
    if not isinstance(doc, list):
        raise DesignError(
            path, doc, "an object {NAME: {sigma}} or a list of {names, standard_errors, correlation}"
        )
    for k, spec in enumerate(doc):
        where = f"{path}[{k}]"
        if not isinstance(spec, Mapping) or not {"names", "standard_errors"} <= set(spec) <= {
            "names",
            "standard_errors",
            "correlation",
        }:
            raise DesignError(where, spec, "an object {names, standard_errors, correlation}")
        names = spec["names"]
        if not isinstance(names, list) or not names or len(set(names)) != len(names):
            raise DesignError(f"{where}.names", names, "a non-empty list of distinct derivative names")
        for name in names:
            _overridden(name, override, f"{where}.names")
        errors = spec["standard_errors"]
        if not isinstance(errors, list) or len(errors) != len(names):
            raise DesignError(f"{where}.standard_errors", errors, f"a list of {len(names)} numbers")
        se = tuple(_non_negative(e, f"{where}.standard_errors[{j}]") for j, e in enumerate(errors))
        out.append(
            DerivativeUncertainty(
                tuple(names), se, _correlation(spec.get("correlation"), len(names), where), where
            )
        )
    return tuple(out)


def _overridden(name: Any, override: Mapping[str, float], where: str) -> None:
    if name not in override:
        given = ", ".join(sorted(override)) or "none"
        raise DesignError(where, name, f"a derivative the design overrides (derivatives_override: {given})")


def _correlation(doc: Any, n: int, where: str) -> np.ndarray:
    if doc is None:
        return np.eye(n)
    field = f"{where}.correlation"
    try:
        c = np.asarray(doc, dtype=float)
    except (TypeError, ValueError):
        raise DesignError(field, doc, f"a {n}×{n} matrix of numbers") from None
    if c.shape != (n, n) or not np.all(np.isfinite(c)):
        raise DesignError(field, doc, f"a {n}×{n} matrix of finite numbers")
    if not np.allclose(c, c.T, atol=1e-12) or not np.allclose(np.diag(c), 1.0, atol=1e-12):
        raise DesignError(field, doc, "symmetric with a unit diagonal (a correlation matrix)")
    smallest = float(np.linalg.eigvalsh(c).min())
    if smallest < -1e-10:
        raise DesignError(field, doc, f"positive semi-definite (its smallest eigenvalue is {smallest:.4g})")
    return c
