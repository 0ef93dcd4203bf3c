"""DiffusersPainter on a tiny randomly initialised Stable Diffusion pipeline saved to a temporary folder."""

import json

import numpy as np
import pytest

from stages.texturing.paint import DiffusersPainter
from stages.texturing.providers import make_painter
from stages.texturing.types import TextureDescription

torch = pytest.importorskip("torch")
diffusers = pytest.importorskip("diffusers")
transformers = pytest.importorskip("transformers")

DESCRIPTION = TextureDescription(category="tshirt", prompt="navy cotton with white stripes")


@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory):
    torch.manual_seed(0)
    unet = diffusers.UNet2DConditionModel(
        block_out_channels=(8, 16), layers_per_block=1, sample_size=8, in_channels=4, out_channels=4,
        down_block_types=("DownBlock2D", "CrossAttnDownBlock2D"), up_block_types=("CrossAttnUpBlock2D", "UpBlock2D"),
        cross_attention_dim=16, attention_head_dim=2, norm_num_groups=4,
    )  # fmt: skip
    vae = diffusers.AutoencoderKL(
        block_out_channels=(8, 8), in_channels=3, out_channels=3, latent_channels=4, norm_num_groups=4,
        down_block_types=("DownEncoderBlock2D",) * 2, up_block_types=("UpDecoderBlock2D",) * 2,
    )  # fmt: skip
    text_encoder = transformers.CLIPTextModel(
        transformers.CLIPTextConfig(hidden_size=16, intermediate_size=32, num_attention_heads=2, num_hidden_layers=1,
                                    vocab_size=64, max_position_embeddings=32, projection_dim=16)
    )  # fmt: skip
    # A character-level BPE vocabulary without merges, as vocab.json/merges.txt files.
    vocab = {"<|startoftext|>": 0, "<|endoftext|>": 1}
    for i, ch in enumerate("abcdefghijklmnopqrstuvwxyz"):
        vocab[ch], vocab[ch + "</w>"] = 2 + i, 28 + i
    vocab_dir = tmp_path_factory.mktemp("tiny-vocab")
    (vocab_dir / "vocab.json").write_text(json.dumps(vocab))
    (vocab_dir / "merges.txt").write_text("#version: 0.2\n")
    tokenizer = transformers.CLIPTokenizer.from_pretrained(vocab_dir, model_max_length=32)
    pipeline = diffusers.StableDiffusionPipeline(
        unet=unet, vae=vae, text_encoder=text_encoder, tokenizer=tokenizer,
        scheduler=diffusers.DDIMScheduler(steps_offset=1, clip_sample=False),
        safety_checker=None, feature_extractor=None, requires_safety_checker=False,
    )  # fmt: skip
    path = tmp_path_factory.mktemp("tiny-sd")
    pipeline.save_pretrained(path)
    return path


def test_paints_a_sized_image_deterministically(tiny_checkpoint):
    painter = DiffusersPainter(tiny_checkpoint, num_inference_steps=2, guidance_scale=2.0)
    assert painter.name == f"diffusers:{tiny_checkpoint.name}" and painter._pipeline is None  # loads lazily
    image = painter.paint(DESCRIPTION, seed=3, size_px=40)
    assert (image.size, image.mode) == ((40, 40), "RGB")
    again = DiffusersPainter(tiny_checkpoint, num_inference_steps=2, guidance_scale=2.0).paint(DESCRIPTION, 3, 40)
    assert np.array_equal(np.asarray(image), np.asarray(again))
    other = painter.paint(DESCRIPTION, seed=4, size_px=40)
    assert not np.array_equal(np.asarray(image), np.asarray(other))


def test_factory_and_generation_size(tiny_checkpoint):
    painter = make_painter("diffusers", checkpoint_path=str(tiny_checkpoint), num_inference_steps=1, resolution_px=32)
    assert painter.paint(DESCRIPTION, seed=0, size_px=24).size == (24, 24)


def test_missing_checkpoint_names_the_path(tmp_path):
    missing = tmp_path / "no-such-model"
    with pytest.raises(FileNotFoundError, match=f"diffusers checkpoint not found: {missing}"):
        DiffusersPainter(missing).paint(DESCRIPTION, seed=0, size_px=16)
