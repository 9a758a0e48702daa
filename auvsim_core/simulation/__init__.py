"""A simulation: the run of a scenario, its trajectory, and the run measured by its metrics."""
