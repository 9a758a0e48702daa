"""A hull family's parameter, declared once on the family's dataclass field.

The field's declaration is the one source of the parameter's default, unit, range and meaning: the
design document is read by it (:meth:`Hull.from_document`) and the catalog serves it
(``hull/catalog.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

METADATA_KEY = "family_parameter"


@dataclass(frozen=True)
class Parameter:
    """One family parameter: ``name`` [``unit``], ``default``, allowed ``minimum``..``maximum``.

    Parameters
    ----------
    name : str
        The field's name, as in the design document.
    unit : str
        Its unit (``m``, ``deg``, ``-``).
    default : float
        The value when the document leaves it out [unit].
    minimum : float
        Smallest allowed value [unit].
    maximum : float
        Largest allowed value [unit].
    exclusive_minimum : bool
        True when ``minimum`` itself is not allowed.
    description : str
        What it is, in a few words.
    """

    name: str
    unit: str
    default: float
    minimum: float
    maximum: float
    exclusive_minimum: bool
    description: str


def parameter(
    default: float,
    unit: str,
    description: str,
    *,
    minimum: float,
    maximum: float,
    exclusive_minimum: bool = False,
) -> Any:
    """A dataclass field that is a family parameter (its declaration as the catalog serves it).

    Parameters
    ----------
    default : float
        The value when the document leaves it out [unit].
    unit : str
        Its unit (``m``, ``deg``, ``-``).
    description : str
        What it is, in a few words.
    minimum : float
        Smallest allowed value [unit].
    maximum : float
        Largest allowed value [unit].
    exclusive_minimum : bool
        True when ``minimum`` itself is not allowed.

    Returns
    -------
    dataclasses.Field
        ``field(default=default)`` carrying the rest in its metadata.
    """
    spec = {
        "unit": unit,
        "default": default,
        "minimum": minimum,
        "maximum": maximum,
        "exclusive_minimum": exclusive_minimum,
        "description": description,
    }
    return field(default=default, metadata={METADATA_KEY: spec})


def family_parameters(hull_type: type) -> tuple[Parameter, ...]:
    """The family parameters that ``hull_type`` declares, in the order of its fields.

    Parameters
    ----------
    hull_type : type
        A hull family's dataclass.

    Returns
    -------
    tuple of Parameter
        One per field declared with :func:`parameter` (none for a family without parameters).
    """
    return tuple(
        Parameter(f.name, **f.metadata[METADATA_KEY]) for f in fields(hull_type) if METADATA_KEY in f.metadata
    )
