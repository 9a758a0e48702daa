"""The scenario document's JSON Schema (2020-12, as OpenAPI 3.1 takes it), from the declarations
the reader reads by: the maneuvers' settings (``maneuvers/catalog.py``), the autopilot gains, the
current and the scenario's own settings (``maneuvers/scenario.py``).

The schema says what a client may send, with each field's unit (``x-unit`` and the description),
default and range; the core still reads every document itself (its messages name the field), and
a bound that depends on the design (a fin angle within the design's max deflection) is the widest
one any design allows, the rule in words.
"""

from __future__ import annotations

from typing import Any

from auvsim_core import library
from auvsim_core.maneuvers.base import Gains, Maneuver
from auvsim_core.maneuvers.catalog import MANEUVERS
from auvsim_core.maneuvers.scenario import CURRENT, MAX_PROFILE_POINTS, PROFILE, SETTINGS
from auvsim_core.validate import Field, declared, object_schema


def _object(specs: tuple[Field, ...], **extra: Any) -> dict[str, Any]:
    """A closed object of ``specs`` (any other key refused, as the reader does), with ``extra``'s
    further ``properties`` and ``required`` keys and its other keywords (a title, a description)."""
    out = object_schema(specs, **extra.pop("properties", {}))
    required = [*extra.pop("required", ()), *out.pop("required", ())]
    return out | ({"required": required} if required else {}) | extra


def component_name(kind: str) -> str:
    """The OpenAPI component of a maneuver type: ``depth_change`` → ``ManeuverDepthChange``.

    Parameters
    ----------
    kind : str
        The ``maneuver.type``.

    Returns
    -------
    str
        ``Maneuver`` and the type in CamelCase.
    """
    return "Maneuver" + "".join(part.capitalize() for part in kind.split("_"))


def maneuver_schema(maneuver_type: type[Maneuver], ref: str) -> dict[str, Any]:
    """The JSON Schema of one maneuver's ``maneuver`` object.

    Parameters
    ----------
    maneuver_type : type of Maneuver
        The maneuver's class.
    ref : str
        The prefix of the schemas' references (``#/components/schemas/``).

    Returns
    -------
    dict
        ``type`` (the maneuver's, required), its settings and ``gains``.
    """
    return _object(
        maneuver_type.settings(),
        title=component_name(maneuver_type.kind),
        description=f"{maneuver_type.TITLE} ({maneuver_type.REFERENCE})",
        properties={
            "type": {"type": "string", "const": maneuver_type.kind},
            "gains": {"$ref": f"{ref}Gains"},
        },
        required=["type"],
    )


def scenario_schemas(design_ref: str, ref: str = "#/components/schemas/") -> dict[str, dict[str, Any]]:
    """The schemas of the scenario document, by component name.

    Parameters
    ----------
    design_ref : str
        The reference of the design document's schema (an inline ``design``).
    ref : str
        The prefix of the references between these schemas.

    Returns
    -------
    dict of str to dict
        ``Scenario``, ``Maneuver`` (the union of every registered maneuver, discriminated by
        ``type``), one ``Maneuver<Type>`` per maneuver, ``Gains``, ``Current`` and
        ``CurrentProfilePoint``.
    """
    maneuvers = {component_name(kind): maneuver_schema(cls, ref) for kind, cls in MANEUVERS.items()}
    own = {name: spec.schema() for name, spec in SETTINGS.items()}
    scenario = {
        "type": "object",
        "title": "Scenario",
        "description": "A design, a maneuver, the start condition, the current and the solver.",
        "properties": {
            "name": {"type": "string", "maxLength": 200, "description": "default: DESIGN-TYPE"},
            "description": {"type": "string"},
            "design": {
                "oneOf": [
                    {"type": "string", "enum": library.names("designs"), "description": "a shipped design"},
                    {"$ref": design_ref},
                ],
                "description": "a design document, or a shipped design's name",
            },
            "design_patch": {"type": "object", "description": "a JSON merge patch (RFC 7396) of the design"},
            "maneuver": {"$ref": f"{ref}Maneuver"},
            "current": {"$ref": f"{ref}Current"},
            **own,
        },
        "required": ["maneuver"],  # and a design, inline or (a job's) by design_id
        "additionalProperties": False,
    }
    profile = {
        "type": "array",
        "items": {"$ref": f"{ref}CurrentProfilePoint"},
        "minItems": 1,
        "maxItems": MAX_PROFILE_POINTS,
    }
    return {
        "Scenario": scenario,
        "Maneuver": {
            "oneOf": [{"$ref": f"{ref}{name}"} for name in maneuvers],
            "discriminator": {
                "propertyName": "type",
                "mapping": {kind: f"{ref}{component_name(kind)}" for kind in MANEUVERS},
            },
            "description": "what the fins do: one of the maneuvers of GET /catalog/maneuvers",
        },
        **maneuvers,
        "Gains": _object(declared(Gains), description="autopilot gains (paper §6.2; heading PD)"),
        "Current": _object(
            CURRENT,
            properties={"profile": profile},
            description="a constant current, or a depth profile (given alone, depths increasing)",
        ),
        "CurrentProfilePoint": _object(PROFILE),
    }
