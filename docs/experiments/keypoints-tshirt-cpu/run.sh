#!/bin/sh
# The keypoint experiment of docs/keypoint-detection.md: short-sleeved t-shirts, "Ours" (judged textures) against
# "w/o filter" (a random texture candidate), cpu-preset detectors, scored on held-out garments (another seed).
# Run from the repository root: sh docs/experiments/keypoints-tshirt-cpu/run.sh STORE WORK
set -e
STORE=${1:-/work/kpexp/store}
WORK=${2:-/work/kpexp}
OUT=docs/experiments/keypoints-tshirt-cpu
for judge in heuristic none; do
  nice -n 19 foldnet keypoints dataset --data "$STORE" --template tshirt_short --count 480 --garments 40 --seed 0 \
    --judge $judge --workers 2 --out "$WORK/train-$judge"
  nice -n 19 foldnet keypoints dataset --data "$STORE" --template tshirt_short --count 96 --garments 10 \
    --seed 1000000 --judge $judge --workers 2 --out "$WORK/test-$judge"
done
for judge in heuristic none; do  # two trainings side by side, a core each
  OMP_NUM_THREADS=1 nice -n 19 foldnet keypoints train --data "$WORK/train-$judge" --preset cpu \
    --out "$WORK/model-$judge" > "$WORK/train-$judge.log" 2>&1 &
done
wait
for judge in heuristic none; do
  nice -n 19 foldnet keypoints evaluate --model "$WORK/model-$judge" --coco "$WORK/test-$judge/annotations.json" \
    --out "$OUT/$judge"
  cp "$WORK/model-$judge/loss_curve.png" "$WORK/model-$judge/config.json" "$OUT/$judge/"
done
cp "$WORK/train-heuristic/labels.png" "$OUT/labels-heuristic.png"
cp "$WORK/train-none/labels.png" "$OUT/labels-none.png"
# then, for the repository: the pictures as JPEG at 2/3 size, and the two arms side by side
python - <<'PY'
import cv2, os
for p in ["labels-heuristic.png", "labels-none.png", "heuristic/overlays.png", "none/overlays.png"]:
    p = os.path.join("docs/experiments/keypoints-tshirt-cpu", p)
    im = cv2.imread(p)
    im = cv2.resize(im, (im.shape[1] * 2 // 3, im.shape[0] * 2 // 3), interpolation=cv2.INTER_AREA)
    cv2.imwrite(p.replace(".png", ".jpg"), im, [cv2.IMWRITE_JPEG_QUALITY, 85])
    os.remove(p)
PY
python "$OUT/summarize.py"
