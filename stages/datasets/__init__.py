"""Datasets: demonstrations written as LeRobot v2.1 datasets (what openpi and LeRobot read), and their checks."""

from .lerobot import (
    CODEBASE_VERSION,
    DatasetError,
    EpisodeFormat,
    EpisodeInfo,
    LeRobotWriter,
    PreparedEpisode,
    normalize_features,
)
from .validate import load_episode, validate_dataset
from .video import VideoError, available_codecs, decode_video, encode_video, probe_video

__all__ = [
    "CODEBASE_VERSION",
    "DatasetError",
    "EpisodeFormat",
    "EpisodeInfo",
    "LeRobotWriter",
    "PreparedEpisode",
    "VideoError",
    "available_codecs",
    "decode_video",
    "encode_video",
    "load_episode",
    "normalize_features",
    "probe_video",
    "validate_dataset",
]
