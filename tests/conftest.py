"""Shared test configuration: a deterministic, deadline-free hypothesis profile (the machine is
shared and noisy, so no test depends on timing)."""
from hypothesis import HealthCheck, settings

settings.register_profile("knotwork", deadline=None, max_examples=60, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("knotwork")
