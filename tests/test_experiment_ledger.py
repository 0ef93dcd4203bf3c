"""The seconds ledger of resumable experiments: what making each piece took, summed over invocations."""

import pytest

from foldnet.experiments import _SecondsLedger


def test_the_ledger_sums_a_piece_over_invocations_and_counts_an_interrupted_one(tmp_path):
    ledger = _SecondsLedger(tmp_path / "work" / "seconds.json")
    assert ledger("made", lambda: 7) == 7
    first = ledger.spent()["made"]
    with pytest.raises(KeyboardInterrupt):
        ledger("made", lambda: (_ for _ in ()).throw(KeyboardInterrupt))
    again = _SecondsLedger(tmp_path / "work" / "seconds.json")  # a later invocation reads what the first wrote
    assert again.spent()["made"] > first > 0 and "note" not in again.spent()


def test_a_ledger_started_on_pieces_already_made_says_their_seconds_are_missing(tmp_path):
    (tmp_path / "work" / "datasets").mkdir(parents=True)
    assert "seconds are missing" in _SecondsLedger(tmp_path / "work" / "seconds.json").spent()["note"]
