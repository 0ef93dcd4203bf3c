"""What assets hand back to Dagster: versioned outputs and preview pictures as metadata."""
# No `from __future__ import annotations`, like every defs module.

import base64
import io
import warnings

import dagster as dg
from PIL import Image


def versioned_output(artifact_ids: list, data_version: str, metadata: dict) -> dg.Output:
    """An asset's value (its artifact ids, kept by the IO manager) with the content digest as data version,
    which automation compares to decide whether downstream assets are stale."""
    with warnings.catch_warnings():  # `data_version` on Output is marked beta; it is what we rely on
        warnings.simplefilter("ignore", dg.BetaWarning)
        return dg.Output(artifact_ids, data_version=dg.DataVersion(data_version), metadata=metadata)


def thumbnail_markdown(png: bytes, width_px: int = 720) -> str:
    image = Image.open(io.BytesIO(png)).convert("RGB")
    image.thumbnail((width_px, width_px * 4))
    buf = io.BytesIO()
    image.save(buf, format="JPEG", quality=80)
    return f"![preview grid](data:image/jpeg;base64,{base64.b64encode(buf.getvalue()).decode()})"


def save_preview(store, asset_name: str, partition: str, png: bytes) -> dict:
    """Write a preview grid under ``previews/<asset>/<partition>.png``; its path and an inline thumbnail."""
    path = f"{store.root}/previews/{asset_name}/{partition}.png"
    store.fs.makedirs(path.rsplit("/", 1)[0], exist_ok=True)
    with store.fs.open(path, "wb") as f:
        f.write(png)
    return {"preview_grid": dg.MetadataValue.path(path), "preview": dg.MetadataValue.md(thumbnail_markdown(png))}
