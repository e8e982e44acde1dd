"""Every erratum's computation supports its correction."""

import pytest

from derivation.arbiter.errata import ERRATA, check


@pytest.mark.parametrize("entry", ERRATA, ids=[e["id"] for e in ERRATA])
def test_erratum_is_confirmed(entry):
    assert {"id", "where", "paper", "corrected", "check"} <= set(entry)
    evidence = check(entry)
    if entry["check"] is None:  # textual errata are reported as such, never as confirmed by a computation
        assert evidence["confirmed"] is None and evidence["kind"] == "textual"
    else:
        assert evidence["confirmed"] is True
