"""results.json and comparison.png of the experiment: "Ours" (heuristic judge) against "w/o filter" (none), per
channel AP at 4 / 8 px and AKD, from each evaluation's metrics.json. Run after run.sh, from the repository root."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = Path(__file__).parent
RUNS = {"Ours": "heuristic", "w/o filter": "none"}
metrics = {name: json.loads((HERE / folder / "metrics.json").read_text()) for name, folder in RUNS.items()}
summary = {name: {k: m[k] for k in ("category", "images", "map_4_8", "ap_px", "akd_px", "miss_rate", "pck_px",
                                     "ms_per_image")} | {"train": json.loads((HERE / RUNS[name] / "config.json")
                                                                            .read_text())["final_loss"]}
           for name, m in metrics.items()}  # fmt: skip
(HERE / "results.json").write_text(json.dumps(summary, indent=1))
channels = [row["channel"] for row in metrics["Ours"]["per_channel"]]
fig, axes = plt.subplots(1, 2, figsize=(13, 4), dpi=100)
x = np.arange(len(channels))
for i, (name, m) in enumerate(metrics.items()):
    rows = m["per_channel"]
    ap = [np.nanmean([r["ap_4px"], r["ap_8px"]]) for r in rows]
    axes[0].bar(x + 0.4 * i - 0.2, ap, 0.4, label=f"{name}: mAP_4,8 {100 * m['map_4_8']:.1f}")
    axes[1].bar(x + 0.4 * i - 0.2, [r["akd_px"] for r in rows], 0.4, label=f"{name}: AKD {m['akd_px']:.1f} px")
for ax, label in zip(axes, ("AP (mean of 4 and 8 px)", "AKD (px)")):
    ax.set_xticks(x, channels, rotation=60, ha="right", fontsize=8)
    ax.set_ylabel(label)
    ax.legend()
fig.suptitle("cpu-preset detectors on held-out t-shirts (synthetic, 720x480)")
fig.tight_layout()
fig.savefig(HERE / "comparison.png")
print(json.dumps(summary, indent=1))
