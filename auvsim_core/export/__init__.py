"""Every result's file formats, one module a kind, and the vehicle for other simulators (``simulators/``)."""
