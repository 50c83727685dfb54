"""Shared test configuration: a deterministic, deadline-free hypothesis profile (the machine is
shared and noisy, so no test depends on timing)."""
from hypothesis import HealthCheck, settings

settings.register_profile("knotwork", deadline=None, max_examples=60, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("knotwork")


def pytest_collection_modifyitems(config, items):  # type: ignore[no-untyped-def]
    """Every editor test is a ``gui`` test (``pytest -m "not gui"`` runs the rest without a display):
    the tests under tests/app/, and any other test that asks for qtbot."""
    import pytest

    for item in items:
        in_app = "tests/app/" in item.nodeid or item.nodeid.startswith("app/")
        if in_app or "qtbot" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.gui)
