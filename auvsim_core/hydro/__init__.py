"""Hydrodynamic derivatives: hull strips, added mass (strip, spheroid, BEM), damping, lift and the fins."""
