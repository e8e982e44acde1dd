"""The radii of convergence recorded in the model registry are those the coefficients give."""

import pytest

from derivation.arbiter.verification import _RADIUS_TERMS, radius_of_convergence, series_radius
from derivation.model import CRITERIA, REGISTRY, model_from


@pytest.mark.slow
@pytest.mark.parametrize("criterion", [c.value for c in CRITERIA])
@pytest.mark.parametrize("name", sorted(n for n, e in REGISTRY.items() if e.radius is not None))
@pytest.mark.xdist_group("force-expansion-30-20")   # expansion(30, 20, "force"): shared with tests/stages/test_force.py
def test_the_recorded_radius_is_the_coefficients(name, criterion):
    record = REGISTRY[name]
    computed = radius_of_convergence(_RADIUS_TERMS, criterion=criterion, model=record.model)[0]
    assert record.radius[criterion] == pytest.approx(computed, rel=1e-12, abs=0)
    assert series_radius(criterion, record.model) == record.radius[criterion]


def test_a_member_without_a_record_gets_its_radius_computed(monkeypatch):
    from derivation.arbiter import verification

    asked = []
    monkeypatch.setattr(verification, "radius_of_convergence", lambda *a, **k: asked.append(k) or (1.25, 1.3))
    assert series_radius("xi", model_from("a=2,b=1")) == 1.25 and asked
    assert series_radius("force", model_from("tsuji")) == 1.25  # a named law without a record
    assert series_radius("xi", model_from("viscoelastic").family) == 1.25  # the same law, no record of its own
