"""``foldnet keypoints dataset|train|evaluate|view``: the keypoint detection experiment without Dagster."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from foldnet.flags import add_fan_out_flags, executor_of


def cmd_dataset(args: argparse.Namespace) -> int:
    from stages.folding.demos import garment_folders
    from stages.garments.template import load_template
    from stages.keypoints.artifacts import judged_garments
    from stages.keypoints.coco import template_skeleton
    from stages.keypoints.config import CaptureConfig
    from stages.keypoints.dataset import DatasetRequest, make_keypoint_dataset
    from stages.keypoints.viewer import label_grid
    from storage import ArtifactStore, resolve_data_root

    store = ArtifactStore(resolve_data_root(args.data))
    path = args.template_path(args.template)
    rows = judged_garments(store, path, args.garments, args.seed, args.judge, args.edge_length)
    width, height = args.image_size(args.size)
    capture = CaptureConfig(width_px=width, height_px=height)
    request = DatasetRequest(garment_folders(store, rows), args.count, capture, args.seed, args.workers,
                             template_skeleton(load_template(path)), executor_of(args))  # fmt: skip
    summary = make_keypoint_dataset(Path(args.out), request, progress=True,
                                    info={"template": load_template(path).name, "judge": args.judge})  # fmt: skip
    grid = label_grid(Path(args.out), Path(args.out) / "labels.png")
    print(f"{summary.images} images of {summary.garments} {summary.category} garments in {args.out} "
          f"({summary.images_per_second:.2f} images/s; {summary.visible_fraction:.0%} of keypoints visible, "
          f"{summary.hidden_fraction:.0%} hidden); labels: {grid}")  # fmt: skip
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from stages.keypoints.config import PRESETS
    from stages.keypoints.train import train_detector

    preset = PRESETS[args.preset]
    updates = {k: v for k, v in (("steps", args.steps), ("seed", args.seed), ("device", args.device)) if v is not None}
    detector = preset.detector.model_copy(update={"encoder_weights": args.encoder_weights} if args.encoder_weights
                                          else {})  # fmt: skip
    try:
        result = train_detector([Path(d) for d in args.data], detector, preset.train.model_copy(update=updates),
                                Path(args.out), resume=args.resume, extra={"preset": args.preset})  # fmt: skip
    except (FileExistsError, FileNotFoundError, ValueError) as exc:
        raise SystemExit(f"foldnet keypoints train: {exc}") from None
    print(f"detector in {result.out}: {result.steps} steps on {result.images} images, loss {result.first_loss:.5f} "
          f"-> {result.final_loss:.5f}, {result.seconds / 60:.1f} min, {result.samples_per_second:.1f} samples/s; "
          f"loss curve: {result.out / 'loss_curve.png'}")  # fmt: skip
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    from stages.keypoints.evaluate import TABLE_MD, evaluate_detector

    try:
        evaluation = evaluate_detector(Path(args.model), Path(args.coco), Path(args.out),
                                       Path(args.images) if args.images else None, overlays=args.overlays)  # fmt: skip
    except (FileNotFoundError, ValueError) as exc:
        raise SystemExit(f"foldnet keypoints evaluate: {exc}") from None
    print((Path(args.out) / TABLE_MD).read_text(), end="")
    print(f"{evaluation.images} images, {evaluation.ms_per_image:.1f} ms per image; results in {args.out}")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from stages.keypoints.viewer import label_grid

    out = label_grid(Path(args.dataset), Path(args.out), samples=args.samples, seed=args.seed)
    print(json.dumps({"labels_png": str(out)}))
    return 0


def add_keypoints_parser(sub, template_path, image_size) -> None:
    """Add ``keypoints`` and its sub-commands to the ``foldnet`` subparsers ``sub``; ``template_path`` (a name or
    .yaml path -> the file) and ``image_size`` ("WxH" -> (w, h)) are the CLI's parsers, handed in rather than
    imported so that this module does not import ``foldnet.cli`` back."""
    from stages.garments.mesh import MeshConfig
    from stages.keypoints.config import PRESETS, CaptureConfig
    from stages.texturing import providers

    kp = sub.add_parser("keypoints", help="keypoint detection: synthetic COCO dataset, heatmap U-Net, mAP/AKD")
    ksub = kp.add_subparsers(dest="keypoints_command", required=True)

    p = ksub.add_parser("dataset", help="textured garments deformed, rendered and labelled as COCO keypoints")
    p.add_argument("--data", help="the artifact store the garments are made in or found (default: the data root)")
    p.add_argument("--template", required=True, help="template name (e.g. tshirt_short) or a .yaml path")
    p.add_argument("--count", type=int, default=100, help="images")
    p.add_argument("--garments", type=int, default=10, help="textured garments the images are spread over")
    p.add_argument("--seed", type=int, default=0, help="the garments' and the captures' seed")
    p.add_argument("--judge", default=providers.DEFAULT_JUDGE, choices=list(providers.JUDGES),
                   help="texture pick: heuristic (the filter, 'Ours') or none (random, 'w/o filter')")  # fmt: skip
    p.add_argument("--size", default=f"{CaptureConfig().width_px}x{CaptureConfig().height_px}",
                   help="image size WIDTHxHEIGHT (default %(default)s, the paper's)")  # fmt: skip
    add_fan_out_flags(p)
    p.add_argument("--edge-length", type=float, default=MeshConfig.edge_length_m, help="mesh edge length, metres")
    p.add_argument("--out", required=True, help="the dataset folder (annotations.json, images/, masks/)")
    p.set_defaults(func=cmd_dataset, template_path=template_path, image_size=image_size)

    p = ksub.add_parser("train", help="train a heatmap U-Net on COCO keypoint folders")
    p.add_argument("--data", nargs="+", required=True, metavar="DIR", help="dataset folders (one category)")
    p.add_argument("--preset", choices=list(PRESETS), default="cpu",
                   help="tiny: seconds, tests; cpu: small ResNet at 128 px, minutes; paper: MaxViT-nano 256 px")
    p.add_argument("--out", required=True, help="the detector folder (weights, config, loss curve)")
    p.add_argument("--resume", action="store_true", help="continue the run saved in --out")
    p.add_argument("--steps", type=int)
    p.add_argument("--seed", type=int)
    p.add_argument("--device", choices=["auto", "cpu", "cuda"])
    p.add_argument("--encoder-weights", help="a local timm weight file for the encoder (nothing is downloaded)")
    p.set_defaults(func=cmd_train)

    p = ksub.add_parser("evaluate", help="score a detector on any folder of images with COCO keypoint labels")
    p.add_argument("--model", required=True, help="a detector folder")
    p.add_argument("--coco", required=True, help="a COCO keypoints file")
    p.add_argument("--images", help="the images' folder (default: the COCO file's)")
    p.add_argument("--out", required=True, help="where metrics.json, table.md, images.json, overlays.png go")
    p.add_argument("--overlays", type=int, default=16, help="images drawn into overlays.png")
    p.set_defaults(func=cmd_evaluate)

    p = ksub.add_parser("view", help="draw a dataset's labels on a grid of samples (PNG)")
    p.add_argument("dataset", help="a COCO keypoints folder")
    p.add_argument("--out", required=True, help="the PNG to write")
    p.add_argument("--samples", type=int, default=12)
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(func=cmd_view)
