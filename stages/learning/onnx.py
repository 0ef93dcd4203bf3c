"""The policy's denoiser on ONNX Runtime for CPU inference.

A chunk is ``inference_steps`` U-Net passes at batch 1; on a CPU each pass is dominated by PyTorch's per-operator
dispatch, which ONNX Runtime's fused graph largely avoids (about 3x faster per pass on this project's 2-core
machine: docs/policy-learning.md). The exported graph is the same function: outputs agree with PyTorch's to float
rounding. Training and GPU inference stay on PyTorch.
"""

from __future__ import annotations

import io
import warnings

import numpy as np
import torch

from stages.simulation.action import ACTION_DIM

from .policy import DiffusionPolicy


class OnnxDenoiser:
    """``unet(sample, timestep, cond)`` as an ONNX Runtime session (batch size free, one timestep per call)."""

    def __init__(self, policy: DiffusionPolicy, threads: int = 1):
        import onnxruntime as ort

        config = policy.config
        cond_dim = config.n_obs_steps * (config.observation_feature_dim + config.state_feature_dim)
        sample = torch.zeros(1, config.horizon, ACTION_DIM)
        example = (sample, torch.zeros(1, dtype=torch.long), torch.zeros(1, cond_dim))
        graph = io.BytesIO()
        # the TorchScript exporter: the torch.export one needs onnxscript; group_norm's "more than one value per
        # channel" check traces as a constant, true for every batch size
        with torch.no_grad(), warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            warnings.simplefilter("ignore", torch.jit.TracerWarning)
            torch.onnx.export(policy.unet.eval(), example, graph, input_names=["sample", "timestep", "cond"],
                              output_names=["noise"], dynamic_axes={"sample": {0: "batch"}, "cond": {0: "batch"}},
                              dynamo=False)  # fmt: skip
        options = ort.SessionOptions()
        options.intra_op_num_threads = options.inter_op_num_threads = threads
        self.session = ort.InferenceSession(graph.getvalue(), options, providers=["CPUExecutionProvider"])

    def __call__(self, sample: torch.Tensor, timestep: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        feed = {"sample": sample.numpy(), "timestep": timestep.reshape(1).numpy().astype(np.int64),
                "cond": cond.numpy()}  # fmt: skip
        return torch.from_numpy(self.session.run(None, feed)[0])


def on_onnx_runtime(policy: DiffusionPolicy, threads: int = 1) -> DiffusionPolicy:
    """``policy`` denoising on ONNX Runtime (a CPU policy; others are returned as they are)."""
    if next(policy.parameters()).device.type == "cpu":
        policy.denoiser = OnnxDenoiser(policy, threads)
    return policy
