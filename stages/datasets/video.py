"""MP4 video encoding and decoding for LeRobot datasets, through PyAV (FFmpeg's libraries, no ffmpeg binary).

Frames are RGB uint8 ``(T, H, W, 3)``; they are stored as yuv420p (so width and height must be even) with
presentation time ``i / fps`` for frame ``i`` (LeRobot looks frames up by timestamp with a 1e-4 s tolerance).
The defaults follow LeRobot's encoder settings: CRF 30 and a GOP of 2 frames, so that any frame decodes from at
most one key frame away (random access during training).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import av
import numpy as np

# Dataset codec name (what LeRobot's info.json records, FFmpeg's codec_name) -> the encoder that writes it.
ENCODERS = {"h264": "libx264", "av1": "libsvtav1"}
PIX_FMT = "yuv420p"


class VideoError(ValueError):
    """A video that cannot be written or read as the dataset needs."""


def available_codecs() -> list[str]:
    """The dataset codecs whose encoder this PyAV build has."""
    return [name for name, encoder in ENCODERS.items() if encoder in av.codecs_available]


def check_codec(codec: str) -> str:
    """The encoder for dataset codec ``codec``; a clear error when unknown or not built into PyAV."""
    if codec not in ENCODERS:
        raise VideoError(f"video codec {codec!r} is not supported; choose one of {sorted(ENCODERS)}")
    encoder = ENCODERS[codec]
    if encoder not in av.codecs_available:
        raise VideoError(f"video codec {codec!r} needs the {encoder} encoder, which this PyAV build lacks")
    return encoder


def check_frames(frames: object, where: str) -> np.ndarray:
    """``frames`` as a (T, H, W, 3) uint8 array with even H and W, or a VideoError naming ``where``."""
    if not isinstance(frames, np.ndarray) or frames.dtype != np.uint8:
        kind = frames.dtype if isinstance(frames, np.ndarray) else type(frames).__name__
        raise VideoError(f"{where}: expected a uint8 numpy array (T, H, W, 3), got {kind}")
    if frames.ndim != 4 or frames.shape[3] != 3:
        raise VideoError(f"{where}: expected shape (T, H, W, 3), got {frames.shape}")
    if frames.shape[0] == 0:
        raise VideoError(f"{where}: no frames")
    height, width = frames.shape[1:3]
    if height % 2 or width % 2:
        raise VideoError(f"{where}: {PIX_FMT} needs an even width and height, got {width}x{height}")
    return frames


def encode_video(frames: np.ndarray, path: Path, fps: int, codec: str = "h264", crf: int = 30, gop: int = 2) -> None:
    """Write ``frames`` (T, H, W, 3) uint8 RGB to the MP4 file ``path`` (overwritten), one frame per 1/fps s."""
    encoder = check_codec(codec)
    frames = check_frames(frames, str(path))
    if codec == "av1":
        os.environ.setdefault("SVT_LOG", "1")  # SVT-AV1 prints its configuration banner unless told otherwise
    with av.open(str(path), mode="w", format="mp4") as container:
        stream = container.add_stream(encoder, rate=fps, options={"crf": str(crf), "g": str(gop)})
        stream.height, stream.width = frames.shape[1:3]
        stream.pix_fmt = PIX_FMT
        stream.time_base = Fraction(1, fps)
        for i, image in enumerate(frames):
            frame = av.VideoFrame.from_ndarray(image, format="rgb24")
            frame.pts = i
            container.mux(stream.encode(frame))
        container.mux(stream.encode(None))


@dataclass(frozen=True)
class VideoProbe:
    """What a decode pass found in a video file."""

    frames: int
    width: int
    height: int
    codec: str
    pix_fmt: str
    times_s: np.ndarray  # (frames,) presentation times in seconds


def probe_video(path: Path) -> VideoProbe:
    """Decode every frame of the first video stream (counting them, reading their times); keeps no pixels."""
    return _decode(path, keep=False)[0]


def decode_video(path: Path) -> np.ndarray:
    """All frames of the first video stream as (T, H, W, 3) uint8 RGB."""
    return _decode(path, keep=True)[1]


def _decode(path: Path, keep: bool) -> tuple[VideoProbe, np.ndarray]:
    try:
        with av.open(str(path)) as container:
            if not container.streams.video:
                raise VideoError(f"{path}: no video stream")
            stream = container.streams.video[0]
            times, images = [], []
            for frame in container.decode(stream):
                times.append(float(frame.time) if frame.time is not None else np.nan)
                if keep:
                    images.append(frame.to_ndarray(format="rgb24"))
            ctx = stream.codec_context
            codec = ctx.codec.canonical_name  # "h264", "av1" whichever decoder (libdav1d) read it
            probe = VideoProbe(len(times), ctx.width, ctx.height, codec, str(ctx.pix_fmt), np.asarray(times))
    except av.error.FFmpegError as exc:
        raise VideoError(f"{path}: cannot decode: {exc}") from exc
    shape = (0, probe.height, probe.width, 3)
    return probe, (np.stack(images) if images else np.empty(shape, np.uint8))
