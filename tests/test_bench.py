"""Benchmarks report what they measured, with the host's speed around it; no figure is asserted (a busy host is
not a failure). The sim benchmark's own test is in tests/simulation."""

from foldnet.bench import bench_ik, bench_paint, bench_writer
from stages.texturing.lexicon import PATTERNS


def test_every_benchmark_carries_the_host_probe_around_its_runs():
    result = bench_paint(repeats=1, atlas_px=64)  # the cheapest: 14 small atlases
    probes = result["host_probe_ns"]  # before and after; a sweep takes 1-100 ns an iteration on any host
    assert len(probes) == 2 and all(0.1 < ns < 100 for ns in probes)


def test_the_paint_benchmark_times_every_pattern():
    result = bench_paint(repeats=2, atlas_px=64)
    assert set(result["ms_per_atlas"]) == set(PATTERNS) and all(ms > 0 for ms in result["ms_per_atlas"].values())
    assert result["ms_per_atlas_max"] == max(result["ms_per_atlas"].values())
    assert (result["atlas_px"], result["painter"]) == (64, "procedural-1")


def test_the_ik_benchmark_reports_speed_and_reach():
    out = bench_ik(grid_step_m=0.3, repeats=1)
    assert out["benchmark"] == "ik" and out["warm_success_rate"] == 1.0 and out["grid_success_rate"] == 1.0
    assert out["warm_iterations_per_solve"] < out["cold_iterations_per_solve"]  # the warm start pays
    assert out["warm_ms_per_bimanual_solve"] > 0


def test_the_writer_benchmark_reports_times():
    result = bench_writer(steps=6, sizes=((64, 48),))
    assert result["benchmark"] == "writer" and result["encoder"] == "libx264"
    assert result["write_s_64x48"] > 0 and result["encode_fps_64x48"] > 0


def test_the_train_benchmark_reports_training_and_loader_rates_per_preset(monkeypatch):
    from stages.learning import config

    monkeypatch.setattr(config, "PRESETS", {"tiny": config.PRESETS["tiny"]})  # the others take minutes on a CPU
    from foldnet.bench import bench_train

    result = bench_train(steps=2)["presets"]["tiny"]
    assert result["samples_per_second"] > 0 and result["loader_samples_per_second"] > result["samples_per_second"]
    assert result["batch_size"] == config.PRESETS["tiny"].train.batch_size and result["parameters_m"] < 1
