"""The response models of geometry, derivatives, metrics and plot data accept what
the core makes for every shipped design and scenario, and are in the OpenAPI document (no ``{}``)."""

from __future__ import annotations

import json

import pytest

from auvsim_core import api, library
from service.openapi_export import document
from service.schemas.reports import Derivatives, Geometry, Metrics, PlotData


@pytest.mark.parametrize("name", library.names("designs"))
def test_geometry_and_derivatives_models_accept_each_shipped_design(name: str) -> None:
    design = api.load_design(library.load("designs", name))
    geometry = Geometry.model_validate({"design_id": "d", "version": 1, **api.geometry_report(design, 11)})
    assert len(geometry.profile.x_m) == len(geometry.profile.r_m) >= 11
    derivatives = Derivatives.model_validate_json(api.derivatives_table(api.derivatives(design), "json"))
    assert derivatives.design == name
    assert set(derivatives.derivatives) <= set(derivatives.units)


@pytest.mark.parametrize("name", library.names("scenarios"))
def test_metrics_and_plot_models_accept_each_shipped_scenario(name: str) -> None:
    doc = library.load("scenarios", name) | {"duration_s": 30.0}
    result = api.simulate(api.parse_scenario(doc))
    metrics = Metrics.model_validate_json(json.dumps(result.metrics, allow_nan=False))
    assert metrics.maneuver == doc["maneuver"]["type"]
    plot = PlotData.model_validate_json(json.dumps(result.plot_data(max_points=50), allow_nan=False))
    assert all(len(series) == plot.n_points for series in plot.series.values())


def test_result_responses_have_their_schemas() -> None:
    paths = document()["paths"]
    expected = {
        "/designs/{design_id}/geometry": "Geometry",
        "/designs/{design_id}/derivatives": "Derivatives",
        "/jobs/{job_id}/metrics": "Metrics",
        "/jobs/{job_id}/plot-data": "PlotData",
    }
    for path, model in expected.items():
        schema = paths[path]["get"]["responses"]["200"]["content"]["application/json"]["schema"]
        assert schema == {"$ref": f"#/components/schemas/{model}"}, (path, schema)
