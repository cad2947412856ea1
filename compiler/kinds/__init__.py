"""The registries of the language's kinds: one record per kind, read by every stage that needs it.

`queries` (query kinds), `coordinates` (coordinate kinds of positions and points), `orientations`
(orientation kinds and representations), `declarations` (world, frame, wind, aero, surface, query).
Wind models are the table of `compiler/kinds/wind_models.py`. Adding a kind means adding its entry here, its
runtime code, its test and its section of dsl/REFERENCE.md (tests/compiler/test_registry.py compares
the reference's tables with these).
"""
