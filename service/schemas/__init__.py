"""The API's bodies: what a client sends (create / update) and what it gets back (public views),
one module per resource: :mod:`.designs`, :mod:`.jobs`, :mod:`.studies`, :mod:`.reports` (what the
core computes), :mod:`.health`.

A design document is validated by the core (``auvsim_core.api.load_design``), not copied here
as a second schema: the body is a JSON object, documented by its example, and a bad field comes
back as a 422 problem naming it. ``PUT`` replaces the whole document, so it takes the same body
as ``POST``.
"""
