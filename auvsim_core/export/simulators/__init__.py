"""The vehicle written for the simulators people already run: one module per target.

``vehicle.py`` holds what every target shares (the kept model, the FRD → FLU map, the dropped
terms' shares, the header); ``catalog.py`` names the targets.
"""
