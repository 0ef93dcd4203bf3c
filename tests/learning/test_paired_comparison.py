"""Two evaluations compared start by start (the demo-methods experiment's pair table)."""

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from stages.learning.evaluate import paired_comparison


def _evaluation(folder, folded: set[int], starts: int = 10, seed_offset: int = 0):
    folder.mkdir()
    rows = [{"rollout": i, "garment_id": f"garment-{i}", "seed": 100 + i + seed_offset, "success": i in folded}
            for i in reversed(range(starts))]  # written out of order: compared by rollout index, not by row
    pq.write_table(pa.Table.from_pylist(rows), folder / "rollouts.parquet")
    return folder


def test_only_the_starts_one_policy_folded_decide_with_the_exact_mcnemar_p(tmp_path):
    first = _evaluation(tmp_path / "a", folded={0, 1, 2, 3})
    second = _evaluation(tmp_path / "b", folded=set(range(2, 10)))
    c = paired_comparison(first, second)
    assert (c.starts, c.both_folded, c.only_first, c.only_second) == (10, 2, 2, 6)
    assert c.p_value == pytest.approx(2 * (1 + 8 + 28) / 2**8)  # two-sided binomial, 2 of 8 discordant starts
    swapped = paired_comparison(second, first)
    assert (swapped.only_first, swapped.only_second, swapped.p_value) == (6, 2, c.p_value)
    assert paired_comparison(first, first).p_value == 1.0  # no discordant start: nothing tells them apart


def test_evaluations_on_other_starts_are_refused(tmp_path):
    first = _evaluation(tmp_path / "a", folded={0})
    other = _evaluation(tmp_path / "b", folded={0}, seed_offset=1)
    with pytest.raises(ValueError, match="not the same held-out garments and starts"):
        paired_comparison(first, other)
