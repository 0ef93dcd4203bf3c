"""``foldnet``: the command line. Each subcommand parses its flags and calls a stage or Dagster."""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import sys
import time
from pathlib import Path

from foldnet.flags import add_fan_out_flags, executor_of


def _data_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data", help="data root: a folder or fsspec URL (default: $FOLDNET_DATA, else ./data "
                        "in a source checkout, else ~/.foldnet)")  # fmt: skip


def _template_path(name_or_path: str) -> Path:
    from stages.garments import DEFAULT_TEMPLATES_DIR, TEMPLATES_ENV

    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml"):
        return path
    folder = Path(os.environ.get(TEMPLATES_ENV, DEFAULT_TEMPLATES_DIR))
    candidate = folder / f"{name_or_path}.yaml"
    if not candidate.exists():
        known = ", ".join(sorted(p.stem for p in folder.glob("*.yaml")))
        raise SystemExit(f"foldnet: no template {name_or_path!r} in {folder} (known: {known})")
    return candidate


def cmd_demo(args: argparse.Namespace) -> int:
    from pipeline.demo import run_demo
    from storage import resolve_data_root

    def show(key: str, p: dict) -> None:
        failed = f", {p['failed']} failed" if p["failed"] else ""
        print(f"  {key:14s} done: {p['valid']}/{p['meshes']} valid meshes, {p['garments']} garments{failed}   "
              f"preview: {p['garments_grid']}", flush=True)  # fmt: skip

    print(f"FoldNet demo, per template: meshes -> texture candidates -> garments ({args.count}) -> demonstrations "
          f"({args.demos} attempts) -> a tiny policy -> its evaluation ({args.rollouts} rollouts) -> a KG-DAgger round "
          f"-> its evaluation; garments -> keypoint images ({args.keypoint_images}) -> a tiny detector -> its "
          f"evaluation\n", flush=True)  # fmt: skip
    start = time.perf_counter()
    report = run_demo(
        resolve_data_root(args.data),
        count=args.count,
        seed=args.seed,
        edge_length_m=args.edge_length,
        on_partition=show,
        demos=args.demos,
        rollouts=args.rollouts,
        keypoint_images=args.keypoint_images,
    )
    print(f"\nSummary ({(time.perf_counter() - start) / 60:.1f} min):\n")
    print(demo_summary_table(report.partitions))
    places = {"artifacts": f"{report.data_root}/artifacts"}
    places |= {f"manifest {name}": path for name, path in report.manifests.items()}
    places |= {"datasets": f"{report.data_root}/datasets", "settings": report.settings,
               "dagster home": report.dagster_home}  # fmt: skip
    print()
    for label, path in places.items():
        print(f"  {label + ':':30s} {path}")
    print(f"\nBrowse it: foldnet ui --data {report.data_root}")
    bad = sum(p["meshes"] - p["valid"] + p["failed"] for p in report.partitions.values())
    return 1 if bad else 0


def demo_summary_table(partitions: dict[str, dict]) -> str:
    """One row per template: what each stage made (``-``: the stage did not run, e.g. no episode was kept)."""

    def cell(p: dict, key: str, fmt=str) -> str:
        return fmt(p[key]) if key in p else "-"

    header = ("template", "meshes valid", "garments", "demos kept", "policy success", "DAgger kept", "kp images",
              "kp mAP")  # fmt: skip
    rows = [header]
    for key, p in partitions.items():
        demos = f"{p['episodes']}/{p['attempted']}" if "episodes" in p else "-"
        rows.append((key, f"{p['valid']}/{p['meshes']}", str(p["garments"]), demos,
                     cell(p, "success_rate", lambda v: f"{v:.0%}"), cell(p, "dagger_round_kept"),
                     cell(p, "keypoint_images"), cell(p, "keypoint_map", lambda v: f"{v:.1%}")))  # fmt: skip
    widths = [max(len(r[i]) for r in rows) for i in range(len(header))]
    lines = ["  " + "  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    lines.insert(1, "  " + "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def cmd_settings(args: argparse.Namespace) -> int:
    import yaml

    from pipeline.settings import load_settings, settings_path_for, update_settings
    from storage import resolve_data_root

    path = settings_path_for(resolve_data_root(args.data))
    try:
        if args.action == "set":
            pairs = [item.partition("=") for item in args.values]
            if not args.values or any(not sep or not key for key, sep, _ in pairs):
                raise SystemExit("foldnet settings set: give KEY=VALUE pairs, e.g. garments=8")
            update_settings(path, {key: yaml.safe_load(value) for key, _, value in pairs}, args.template)
        settings = load_settings(path)
    except ValueError as exc:
        raise SystemExit(f"foldnet: {exc}") from None
    print(f"# {path}{'' if path.exists() else ' (not written yet: built-in defaults)'}")
    print(yaml.safe_dump({"defaults": settings.defaults.model_dump(), "templates": settings.templates},
                         sort_keys=False), end="")  # fmt: skip
    return 0


def cmd_ui(args: argparse.Namespace) -> int:
    from pipeline.instance import prepare_dagster_home
    from storage import DATA_ENV, resolve_data_root

    probe_host = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
    with socket.socket() as probe:
        if probe.connect_ex((probe_host, args.port)) == 0:
            raise SystemExit(f"foldnet: port {args.port} is already in use (another UI?); pass --port")
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        # the Dagster webserver has no login: anyone who reaches the port can launch runs and read the data
        print(f"foldnet: WARNING: the UI listens on {args.host}, beyond this machine, with no login; "
              "put it behind an authenticating proxy or a VPN", file=sys.stderr, flush=True)  # fmt: skip
    root = resolve_data_root(args.data)
    os.environ[DATA_ENV] = root  # the code server subprocess resolves the same data root
    home = prepare_dagster_home(root)
    print(f"Dagster UI on http://{args.host}:{args.port}  (instance: {home}, data: {root})", flush=True)
    command = [
        sys.executable,
        "-m",
        "dagster",
        "dev",
        "-m",
        "pipeline.definitions",
        "-h",
        args.host,
        "-p",
        str(args.port),
    ]
    # exec, not a child: a supervisor's SIGTERM (or Ctrl-C) then reaches `dagster dev` itself, which shuts its
    # webserver, daemon and code server down; a foldnet parent would die and leave them holding the port
    # a shell that started us in the background ignores SIGINT, and `dagster dev` then ignores SIGTERM too: restore
    # the default so that a supervisor can stop it
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    os.execve(sys.executable, command, os.environ | {"DAGSTER_HOME": str(home)})


def cmd_meshes(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from stages.garments.generate import garment_seed, make_garment
    from stages.garments.mesh import MeshConfig
    from stages.garments.template import TemplateError, load_template

    try:
        template = load_template(_template_path(args.template))
    except TemplateError as exc:
        raise SystemExit(f"foldnet: {exc}") from None
    config = MeshConfig(edge_length_m=args.edge_length)
    out = Path(args.out)
    invalid = 0
    for index in tqdm(range(args.count), desc=template.name, unit="mesh"):
        folder = out / f"{template.name}_{index:04d}"
        folder.mkdir(parents=True, exist_ok=True)
        validity, _ = make_garment(template, garment_seed(args.seed, index), config, folder)
        invalid += not validity.valid
    print(f"{args.count} garments of {template.name} in {out} ({invalid} invalid)")
    return 1 if invalid else 0


def cmd_garments(args: argparse.Namespace) -> int:
    from stages.garments.generate import MeshSetRequest
    from stages.garments.template import TemplateError
    from stages.texturing.combine import TexturingConfig
    from stages.texturing.generate import textured_garments
    from stages.texturing.providers import build_providers
    from storage import ArtifactStore

    try:
        providers = build_providers(
            args.describer, args.painter, args.judge, describer_options=args.describer_options,
            painter_options=args.painter_options, judge_options=args.judge_options,
            offline_fallbacks=args.offline_fallbacks, options_label="--{role}-options",
        )  # fmt: skip
    except ValueError as error:
        raise SystemExit(f"foldnet: {error}") from None
    store = ArtifactStore(args.out)
    meshes = MeshSetRequest(_template_path(args.template), count=args.count, seed=args.seed)
    try:
        made = textured_garments(store, meshes, TexturingConfig(candidates=args.candidates), providers, progress=True)
    except TemplateError as exc:
        raise SystemExit(f"foldnet: {exc}") from None
    cands = made.candidates
    previews = Path(store.root) / "previews"
    previews.mkdir(exist_ok=True)
    for name, png in (("candidates", cands.grid_png), ("garments", made.garments.grid_png)):
        if png:
            (previews / f"{name}.png").write_bytes(png)
    print(f"{len(made.garments.rows)} textured garments of {args.template} in {store.root}/artifacts/garment "
          f"({len(cands.failures)} failed); previews in {previews}")  # fmt: skip
    for failure in cands.failures[:5]:
        print(f"  failed: {failure['error']}", file=sys.stderr)
    return 1 if cands.failures else 0


def _default_image_size() -> str:
    from stages.folding.demos import DemoConfig

    return f"{DemoConfig.width_px}x{DemoConfig.height_px}"


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise SystemExit(f"foldnet: --size {text!r}: expected WIDTHxHEIGHT, e.g. {_default_image_size()}") from None
    return width, height


def cmd_demos(args: argparse.Namespace) -> int:
    from stages.datasets import validate_dataset
    from stages.folding.demos import DemoConfig, DemoRequest, garment_folders, generate_demonstrations
    from stages.garments.generate import MeshSetRequest
    from stages.garments.mesh import MeshConfig
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore, resolve_data_root

    width, height = _size(args.size)
    store = ArtifactStore(resolve_data_root(args.data))
    mesh_config = MeshConfig(edge_length_m=args.edge_length)
    meshes = MeshSetRequest(_template_path(args.template), count=args.garments, seed=args.seed, config=mesh_config)
    garments = garment_folders(store, textured_garments(store, meshes, progress=True).garments.rows)
    config = DemoConfig(mode=args.mode, strategy=args.strategy, width_px=width, height_px=height)
    request = DemoRequest(garments, args.count, config, args.seed, args.workers, args.keep, executor_of(args))
    summary = generate_demonstrations(Path(args.out), request, store, progress=True)
    problems = validate_dataset(Path(args.out))
    print(f"{summary.kept}/{summary.attempted} episodes kept ({summary.success_rate:.0%} success, "
          f"{summary.failures_recovered} failed grasps recovered) in {args.out}; "
          f"{summary.episodes_per_second * 86400:.0f} episodes/day at this rate")  # fmt: skip
    for problem in problems[:10]:
        print(f"  dataset problem: {problem}", file=sys.stderr)
    return 1 if problems else 0


def cmd_train(args: argparse.Namespace) -> int:
    from stages.learning.config import PRESETS
    from stages.learning.train import train_policy

    preset = PRESETS[args.preset]
    train = preset.train.model_copy(update={k: v for k, v in (("steps", args.steps), ("seed", args.seed),
                                                               ("device", args.device)) if v is not None})  # fmt: skip
    policy = preset.policy.model_copy(update={"observation": args.observation}) if args.observation else preset.policy
    try:
        result = train_policy([Path(d) for d in args.data], policy, train, Path(args.out), resume=args.resume,
                              extra={"preset": args.preset})  # fmt: skip
    except (FileExistsError, FileNotFoundError, ValueError) as exc:
        raise SystemExit(f"foldnet train: {exc}") from None
    print(f"policy in {result.out}: {result.steps} steps on {result.episodes} episodes ({result.frames} frames), "
          f"final loss {result.final_loss:.4f}, {result.seconds / 60:.1f} min; training "
          f"{result.samples_per_second:.0f} samples/s, loader alone {result.loader_samples_per_second:.0f}; "
          f"loss curve: {result.out / 'loss_curve.png'}")  # fmt: skip
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    from stages.folding.demos import garment_folders
    from stages.garments.generate import MeshSetRequest
    from stages.garments.mesh import MeshConfig
    from stages.learning.evaluate import EvaluationRequest, RolloutConfig, evaluate_policy
    from stages.texturing.generate import textured_garments
    from storage import ArtifactStore, resolve_data_root

    store = ArtifactStore(resolve_data_root(args.data))
    meshes = MeshSetRequest(_template_path(args.template), count=args.garments or args.count, seed=args.seed,
                            config=MeshConfig(edge_length_m=args.edge_length))  # fmt: skip
    garments = garment_folders(store, textured_garments(store, meshes, progress=True).garments.rows)
    request = EvaluationRequest(Path(args.policy), garments, args.count, args.seed, args.workers, args.videos,
                                RolloutConfig(max_steps=args.max_steps), executor_of(args))  # fmt: skip
    try:
        summary = evaluate_policy(request, Path(args.out), progress=True)
    except ValueError as exc:
        raise SystemExit(f"foldnet evaluate: {exc}") from None
    lo, hi = summary.interval_95
    print(f"{summary.successes}/{summary.rollouts} folded ({summary.success_rate:.0%}, 95% CI {lo:.0%}-{hi:.0%}) "
          f"in {summary.seconds / 60:.1f} min ({summary.rollouts_per_hour:.0f} rollouts/h); {args.out}/summary.png")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    from dataclasses import asdict

    from stages.learning.evaluate import paired_comparison

    try:
        c = paired_comparison(Path(args.first), Path(args.second))
    except (ValueError, FileNotFoundError) as exc:
        raise SystemExit(f"foldnet compare: {exc}") from None
    if args.json:
        print(json.dumps(asdict(c)))
    else:
        first, second = Path(args.first).name, Path(args.second).name
        print(f"{c.starts} starts: both folded {c.both_folded}, only {first} {c.only_first}, only {second} "
              f"{c.only_second}; exact McNemar p = {c.p_value:.3f}")  # fmt: skip
    return 0


def _template_garments(store, template: str) -> dict[str, str]:
    """Garment id -> folder of every textured garment of ``template`` in the store."""
    from stages.folding.demos import garment_folders

    name = _template_path(template).stem
    return dict(garment_folders(store, store.manifest("garments").read({"template_name": name}).to_pylist()))


def _dagger_config(args: argparse.Namespace):
    from stages.learning.dagger import DaggerConfig
    from stages.learning.evaluate import RolloutConfig

    return DaggerConfig(rollout=RolloutConfig(max_steps=args.max_steps), expert_takes_stalls=args.expert_takes_stalls)


def cmd_dagger_round(args: argparse.Namespace) -> int:
    from stages.learning.checkpoint import training_garments
    from stages.learning.dagger import DaggerRoundRequest, run_dagger_round
    from storage import ArtifactStore, resolve_data_root

    store = ArtifactStore(resolve_data_root(args.data))
    known = _template_garments(store, args.template)
    try:
        trained = sorted(training_garments(args.policy) & set(known))
        if not trained:
            raise ValueError(f"none of {args.policy}'s training garments are {args.template} garments in {store.root}")
        request = DaggerRoundRequest(Path(args.policy), [(g, known[g]) for g in trained], args.count, args.round,
                                     args.seed, args.workers, args.keep, _dagger_config(args),
                                     executor=executor_of(args))  # fmt: skip
        summary = run_dagger_round(Path(args.out), request, store, progress=True)
    except (FileNotFoundError, ValueError) as exc:
        raise SystemExit(f"foldnet dagger-round: {exc}") from None
    print(f"round {args.round}: {summary.kept}/{summary.attempted} rollouts kept ({summary.failures_recovered} failed "
          f"grasps recovered by the expert) in {args.out}")  # fmt: skip
    return 0


def cmd_dagger(args: argparse.Namespace) -> int:
    from stages.learning.config import PRESETS
    from stages.learning.loop import DaggerLoopRequest, dagger_loop
    from storage import ArtifactStore, resolve_data_root

    store = ArtifactStore(resolve_data_root(args.data))
    preset = PRESETS[args.preset].with_train(steps=args.steps)
    try:
        request = DaggerLoopRequest([Path(d) for d in args.base], _template_garments(store, args.template),
                                    args.rounds, args.keep, preset, args.attempts_per_keep, args.fine_tune,
                                    args.seed, args.workers, _dagger_config(args), executor=executor_of(args))
        records = dagger_loop(Path(args.out), request, store)
    except (FileNotFoundError, ValueError) as exc:
        raise SystemExit(f"foldnet dagger: {exc}") from None
    for r in records:
        print(f"round {r['round']}: {r['kept_now']} episodes kept now in {r['dataset']}; policy {r['policy']}")
    return 0


def cmd_experiment(args: argparse.Namespace) -> int:
    from foldnet.experiments import demo_methods_experiment, monitor_audit_experiment, policy_experiment
    from storage import resolve_data_root

    if args.name == "monitor-audit":
        if not args.policy:
            raise SystemExit("foldnet experiment monitor-audit: --policy is required")
        try:
            result = monitor_audit_experiment(Path(resolve_data_root(args.data)), Path(args.policy), Path(args.out),
                                              args.template, args.count, args.seed, args.workers, args.max_steps,
                                              executor=executor_of(args))  # fmt: skip
        except (FileNotFoundError, ValueError) as exc:
            raise SystemExit(f"foldnet experiment monitor-audit: {exc}") from None
        m, r = result["matrix"], result["rates"]
        print(f"{result['grasps']} policy grasps in {result['count']} episodes; monitor good: {m['good']['good']} "
              f"truly good, {m['good']['bad']} truly bad; failed: {m['failed']['good']} truly good, "
              f"{m['failed']['bad']} truly bad; unjudged: {sum(m['unjudged'].values())}; false-failure rate "
              f"{r['false_failure_rate']:.0%}")  # fmt: skip
        print(f"{args.out}/results.json, monitor_audit.png")
        return 0
    if args.name == "keypoints":
        from foldnet.keypoint_experiment import TEMPLATES, keypoint_experiment

        result = keypoint_experiment(
            Path(resolve_data_root(args.data)), Path(args.out), tuple(args.templates or TEMPLATES), args.train_images,
            args.test_images, args.garments or 80, args.test_garments, args.seed, args.eval_seed, args.preset,
            args.steps, args.train_seeds, args.workers, args.edge_length, executor_of(args),
        )  # fmt: skip
        print((Path(args.out) / "results.md").read_text(), end="")
        print(f"{args.out}/results.json, results.md, comparison.png, overlays-*.jpg")
        return 0
    if args.name == "demo-methods":
        result = demo_methods_experiment(
            Path(resolve_data_root(args.data)), Path(args.out), args.template, args.trajectories, args.eval_count,
            args.seed, args.eval_seed, args.garments or 100, args.rounds, args.preset, args.steps, args.workers,
            args.videos, args.max_steps, args.edge_length, args.attempts_per_keep, executor_of(args),
        )  # fmt: skip
        for arm, r in result["arms"].items():
            lo, hi = r["interval_95"]
            print(f"{arm}: {r['episodes']} trajectories -> {r['successes']}/{r['rollouts']} folded "
                  f"({r['success_rate']:.0%}, 95% CI {lo:.0%}-{hi:.0%})")  # fmt: skip
        for name, c in result["paired"].items():
            print(f"{name.replace('_vs_', ' vs ')}: {c['only_first']} starts folded only by the first, "
                  f"{c['only_second']} only by the second (McNemar p = {c['p_value']:.2f})")  # fmt: skip
        print(f"{args.out}/results.json, results.md, success_rates.png")
        return 0
    result = policy_experiment(Path(resolve_data_root(args.data)), Path(args.out), args.template, args.demos,
                               args.garments or 100, args.preset, args.steps, args.rollouts, args.workers, args.videos,
                               args.seed, args.eval_seed, args.max_steps, args.edge_length,
                               executor_of(args))  # fmt: skip
    e = result["evaluation"]
    print(f"{result['template']}: {result['demonstrations']['episodes']} demonstrations -> {result['preset']} policy "
          f"({result['training']['steps']} steps) -> {e['successes']}/{e['rollouts']} held-out rollouts folded "
          f"({e['success_rate']:.0%}, 95% CI {e['interval_95'][0]:.0%}-{e['interval_95'][1]:.0%}); "
          f"{args.out}/result.json")  # fmt: skip
    return 0


def cmd_sim(args: argparse.Namespace) -> int:
    from stages.garments.generate import garment_seed
    from stages.garments.io import load_garment
    from stages.garments.mesh import synthesize_mesh
    from stages.garments.template import TemplateError, load_template
    from stages.simulation.env import ClothEnv, SimConfig
    from stages.simulation.recording import record, write_recording

    texture = None
    if args.garment:
        garment = load_garment(args.garment)
        if (Path(args.garment) / "texture.png").exists():  # a textured garment from `foldnet garments`
            from stages.texturing.export import load_texture

            texture = load_texture(args.garment)
    else:
        try:
            template = load_template(_template_path(args.template))
        except TemplateError as exc:
            raise SystemExit(f"foldnet: {exc}") from None
        garment = synthesize_mesh(template, garment_seed(args.seed, 0))
    env = ClothEnv(SimConfig(self_collision=not args.no_self_collision))
    recording = record(env, garment, args.motion, args.seed, steps=args.steps)
    files = write_recording(recording, garment, Path(args.out), texture=texture)
    print(f"{args.motion} of {garment.template}: {len(recording.times_s)} frames, {recording.times_s[-1]:.2f} s")
    for path in files:
        print(f"  {path}")
    return 0


def cmd_lineage(args: argparse.Namespace) -> int:
    from storage import ArtifactStore, format_lineage, lineage, resolve_data_root

    try:
        print(format_lineage(lineage(ArtifactStore(resolve_data_root(args.data)), args.id)))
    except KeyError as exc:
        raise SystemExit(f"foldnet: {exc.args[0]}") from None
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from foldnet.bench import BENCHMARKS

    result = BENCHMARKS[args.target](**({"per_template": args.count} if args.target == "meshes" else {}))
    print(json.dumps(result, indent=None if args.json else 2))
    return 0


def _dagger_flags(p: argparse.ArgumentParser) -> None:
    from stages.learning.evaluate import RolloutConfig

    add_fan_out_flags(p)
    p.add_argument("--max-steps", type=int, default=RolloutConfig().max_steps, help="rollout cut-off")
    p.add_argument("--expert-takes-stalls", action="store_true", help="a stalled policy hands over to the expert "
                   "instead of ending the episode (off: the paper gates on grasp failures only)")  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    # defaults shown in the help come from the configs that apply them (importing them takes a second or two)
    from foldnet.bench import BENCHMARKS, MESHES_PER_TEMPLATE
    from stages.garments.mesh import MeshConfig
    from stages.learning.config import PRESETS
    from stages.learning.evaluate import RolloutConfig
    from stages.simulation.env import SimConfig
    from stages.texturing import providers
    from stages.texturing.combine import TexturingConfig

    edge_help = f"mesh edge length in metres (default {MeshConfig.edge_length_m})"
    parser = argparse.ArgumentParser(prog="foldnet", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("demo", help="materialize every stage for every template (local files, sqlite, CPU)")
    _data_flag(p)
    p.add_argument("--count", type=int, default=100, help="garments per template (default 100)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--edge-length", type=float, help=edge_help)
    p.add_argument("--demos", type=int, default=2, help="demonstration episodes to attempt per template (0: none)")
    p.add_argument("--rollouts", type=int, default=2,
                   help="evaluation rollouts of a tiny policy per template, trained on its demonstrations (0: none)")
    p.add_argument("--keypoint-images", type=int, default=24,
                   help="keypoint-detection images per template, for a tiny detector and its evaluation (0: none)")
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("settings", help="print or set what each template partition gets (garments, episodes...)")
    _data_flag(p)
    p.add_argument("action", nargs="?", choices=["show", "set"], default="show")
    p.add_argument("values", nargs="*", metavar="KEY=VALUE", help="with `set`: e.g. garments=8 judge=none")
    p.add_argument("--template", help="with `set`: override for this template only")
    p.set_defaults(func=cmd_settings)

    p = sub.add_parser("ui", help="start the Dagster UI on 127.0.0.1 with the project's persistent instance")
    _data_flag(p)
    p.add_argument("--port", type=int, default=3000)
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on; anything but loopback exposes a UI without login (a warning says so)")
    p.set_defaults(func=cmd_ui)

    p = sub.add_parser("meshes", help="write N garments of a template into a folder, without Dagster")
    p.add_argument("--template", required=True, help="template name (e.g. tshirt_short) or a .yaml path")
    p.add_argument("--count", type=int, default=10)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="output folder (one sub-folder per garment)")
    p.add_argument("--edge-length", type=float, default=MeshConfig.edge_length_m, help=edge_help)
    p.set_defaults(func=cmd_meshes)

    p = sub.add_parser("garments", help="meshes -> K texture candidates -> judged, textured garments, no Dagster")
    p.add_argument("--template", required=True, help="template name (e.g. tshirt_short) or a .yaml path")
    p.add_argument("--count", type=int, default=10)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="an artifact store folder: artifacts/, manifests/, previews/")
    p.add_argument("--candidates", type=int, default=TexturingConfig.candidates,
                   help="K candidate textures per mesh (default %(default)s)")  # fmt: skip
    p.add_argument("--describer", default=providers.DEFAULT_DESCRIBER, help=" | ".join(providers.DESCRIBERS))
    p.add_argument("--painter", default=providers.DEFAULT_PAINTER, help=" | ".join(providers.PAINTERS))
    p.add_argument("--judge", default=providers.DEFAULT_JUDGE,
                   help=f"{' | '.join(providers.JUDGES)} (none: no filter, a random pick)")  # fmt: skip
    for role in ("describer", "painter", "judge"):
        p.add_argument(f"--{role}-options", default="{}", help=f"JSON options of the {role} (endpoint, paths...)")
    p.add_argument("--offline-fallbacks", action="store_true", help="failing providers hand over to the offline ones")
    p.set_defaults(func=cmd_garments)

    p = sub.add_parser("demos", help="scripted folding demonstrations as a LeRobot v2.1 dataset, no Dagster")
    _data_flag(p)
    p.add_argument("--template", required=True, help="template name (e.g. tshirt_short) or a .yaml path")
    p.add_argument("--count", type=int, default=4, help="episodes to attempt (only successes are kept)")
    p.add_argument("--keep", type=int, help="stop once the dataset holds this many episodes")
    p.add_argument("--mode", choices=["perfect", "noised"], default="perfect")
    p.add_argument("--strategy", help="folding strategy (default: the category's; tshirt_lr is T-Shirt-2)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="the dataset folder (created, or resumed)")
    p.add_argument("--garments", type=int, default=2, help="textured garments to spread episodes over")
    p.add_argument("--size", default=_default_image_size(), help="head camera image size WIDTHxHEIGHT (default "
                   "%(default)s)")  # fmt: skip
    add_fan_out_flags(p)
    p.add_argument("--edge-length", type=float, default=MeshConfig.edge_length_m,
                   help="mesh edge length of new garments, metres (default %(default)s)")  # fmt: skip
    p.set_defaults(func=cmd_demos)

    p = sub.add_parser("train", help="train a diffusion policy on demonstration datasets, no Dagster")
    p.add_argument("--data", nargs="+", required=True, metavar="DATASET", help="LeRobot dataset folders")
    p.add_argument("--preset", choices=list(PRESETS), default="cpu",
                   help="tiny: seconds, for tests; cpu: keypoints, about an hour on 2 cores; paper: image, a GPU")
    p.add_argument("--out", required=True, help="the policy folder (weights, config, loss curve)")
    p.add_argument("--resume", action="store_true", help="continue the run saved in --out")
    p.add_argument("--steps", type=int, help="optimizer steps (default: the preset's)")
    p.add_argument("--seed", type=int)
    p.add_argument("--device", choices=["auto", "cpu", "cuda"])
    p.add_argument("--observation", choices=["keypoints", "image"], help="the policy's observation (default: the "
                   "preset's); e.g. --preset cpu --observation image: the cpu network on the head camera")  # fmt: skip
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("evaluate", help="roll a policy out in the simulator on held-out garments, no Dagster")
    _data_flag(p)
    p.add_argument("--policy", required=True, help="a policy folder (from foldnet train)")
    p.add_argument("--template", required=True, help="template name (e.g. vest) or a .yaml path")
    p.add_argument("--count", type=int, default=50, help="rollouts (default %(default)s)")
    p.add_argument("--garments", type=int, help="held-out garments to spread rollouts over (default: --count)")
    p.add_argument("--seed", type=int, default=1, help="garments and starts as `foldnet demos --seed` picks them; "
                   "garments of the policy's training data are refused")  # fmt: skip
    p.add_argument("--out", required=True)
    add_fan_out_flags(p)
    p.add_argument("--videos", type=int, default=4, help="rollouts recorded as MP4 + strip PNG")
    p.add_argument("--max-steps", type=int, default=RolloutConfig().max_steps, help="cut-off (default %(default)s)")
    p.add_argument("--edge-length", type=float, default=MeshConfig.edge_length_m,
                   help="mesh edge length of the garments, metres (default %(default)s)")  # fmt: skip
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("compare", help="two evaluations on the same held-out starts, start by start (McNemar)")
    p.add_argument("first", help="an evaluation folder (foldnet evaluate --out)")
    p.add_argument("second", help="another, made with the same --seed and --count")
    p.add_argument("--json", action="store_true", help="print the comparison as one JSON object")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("dagger-round", help="one KG-DAgger round: a policy rolled out with expert recovery, no Dagster")
    _data_flag(p)
    p.add_argument("--policy", required=True, help="the policy folder M_i (from foldnet train or foldnet dagger)")
    p.add_argument("--template", required=True, help="template name or .yaml path: the policy's training garments of "
                   "this template are rolled out on")  # fmt: skip
    p.add_argument("--count", type=int, default=20, help="rollouts to attempt (only successes are kept)")
    p.add_argument("--keep", type=int, help="stop once the round's dataset holds this many episodes")
    p.add_argument("--round", type=int, default=1, help="the round's index i (recorded per episode)")
    p.add_argument("--seed", type=int, default=0, help="initial states")
    p.add_argument("--out", required=True, help="the round's dataset folder (created, or resumed)")
    _dagger_flags(p)
    p.set_defaults(func=cmd_dagger_round)

    p = sub.add_parser("dagger", help="the KG-DAgger loop: M_0 on base data, then rounds and M_i, no Dagster")
    _data_flag(p)
    p.add_argument("--template", required=True, help="template name or .yaml path")
    p.add_argument("--base", nargs="+", required=True, metavar="DATASET", help="demonstration datasets M_0 trains on")
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--keep", type=int, default=50, help="successful episodes each round keeps")
    p.add_argument("--attempts-per-keep", type=int, default=20, help="a round gives up after this many rollouts per "
                   "episode to keep")  # fmt: skip
    p.add_argument("--preset", choices=list(PRESETS), default="cpu")
    p.add_argument("--steps", type=int, help="optimizer steps per policy (default: the preset's)")
    p.add_argument("--fine-tune", action="store_true", help="M_i starts from M_i-1's weights (default: from scratch)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="the loop's folder: policies/ and datasets/ (resumed when present)")
    _dagger_flags(p)
    p.set_defaults(func=cmd_dagger)

    p = sub.add_parser("experiment", help="reproducible experiments; results (JSON + PNG) in --out")
    p.add_argument("name", choices=["policy", "demo-methods", "monitor-audit", "keypoints"], help="policy: "
                   "demonstrations -> a policy -> held-out evaluation; demo-methods: Perfect vs Noised vs KG-DAgger at "
                   "equal trajectories; monitor-audit: the keypoint monitor's verdicts on a policy's DAgger grasps "
                   "against what the simulator held; keypoints: a detector per category, judged textures ('Ours') vs "
                   "random ones ('w/o filter'), scored on held-out garments")  # fmt: skip
    _data_flag(p)
    p.add_argument("--out", required=True, help="results folder, e.g. docs/experiments/policy-vest-cpu")
    p.add_argument("--template", default="vest")
    p.add_argument("--demos", type=int, default=300, help="perfect-mode demonstrations to attempt")
    p.add_argument("--garments", type=int, help="training garments (default 100; keypoints: 80 per category)")
    p.add_argument("--preset", choices=list(PRESETS), default="cpu")
    p.add_argument("--steps", type=int, help="optimizer steps (default: the preset's)")
    p.add_argument("--rollouts", type=int, default=50, help="held-out rollouts, one garment each")
    add_fan_out_flags(p, workers=2)
    p.add_argument("--videos", type=int, default=50, help="rollouts recorded (strips of a success and a failure kept)")
    p.add_argument("--seed", type=int, default=0, help="training garments and starts")
    p.add_argument("--eval-seed", type=int, default=1, help="held-out garments and starts")
    p.add_argument("--max-steps", type=int, default=RolloutConfig().max_steps, help="rollout cut-off")
    p.add_argument("--edge-length", type=float, default=MeshConfig.edge_length_m, help=edge_help)
    p.add_argument("--trajectories", type=int, default=200, help="demo-methods: training trajectories per arm")
    p.add_argument("--eval-count", type=int, default=100, help="demo-methods: held-out rollouts per arm")
    p.add_argument("--rounds", type=int, default=1, help="demo-methods: KG-DAgger rounds after M_0")
    p.add_argument("--attempts-per-keep", type=int, default=20, help="demo-methods: a round's rollouts per kept one")
    p.add_argument("--policy", help="monitor-audit: the policy folder rolled out on its training garments")
    p.add_argument("--count", type=int, default=16, help="monitor-audit: DAgger episodes (starts episode_seed(--seed, i))")
    p.add_argument("--templates", nargs="+", help="keypoints: templates, grouped into one detector per "
                   "category (default: all five)")  # fmt: skip
    p.add_argument("--train-images", type=int, default=1920, help="keypoints: training images per category and arm")
    p.add_argument("--test-images", type=int, default=192, help="keypoints: held-out images per category and arm")
    p.add_argument("--train-seeds", type=int, nargs="+", help="keypoints: a detector per arm and seed, on the same "
                   "images (default: --seed)")  # fmt: skip
    p.add_argument("--test-garments", type=int, default=8, help="keypoints: held-out garments per category "
                   "(mesh seed --eval-seed)")  # fmt: skip
    p.set_defaults(func=cmd_experiment)

    p = sub.add_parser("sim", help="drop, drag or half-fold a garment in the cloth simulator; write the frames")
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--garment", help="a garment folder (from `foldnet meshes` or the store)")
    source.add_argument("--template", help="template name or .yaml path: simulate a freshly sampled garment")
    p.add_argument("--motion", choices=["drop", "drag", "fold"], default="drop")
    p.add_argument("--seed", type=int, default=0)
    step_s = SimConfig().control_dt_s
    p.add_argument("--steps", type=int, default=40, help=f"settling steps after a drop ({step_s} s each)")
    p.add_argument("--no-self-collision", action="store_true")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_sim)

    p = sub.add_parser("lineage", help="print an artifact's ancestors and descendants")
    _data_flag(p)
    p.add_argument("id")
    p.set_defaults(func=cmd_lineage)

    p = sub.add_parser("bench", help="benchmarks, printed as JSON")
    p.add_argument("target", choices=list(BENCHMARKS))
    p.add_argument("--json", action="store_true", help="one JSON object on one line")
    p.add_argument("--count", type=int, default=MESHES_PER_TEMPLATE, help="garments per template (meshes)")
    p.set_defaults(func=cmd_bench)

    from foldnet.keypoints_cli import add_keypoints_parser

    add_keypoints_parser(sub, _template_path, _size)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
