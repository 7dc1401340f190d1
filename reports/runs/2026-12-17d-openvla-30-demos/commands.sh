#!/bin/bash
# openvla fine-tuned on 30 demos per spatial task (the default collects 20; the first 20 of these are the same
# placements), from the default base model, 5,400 steps (the default recipe); outside DVC.
set -e
cd /work/main && source .venv/bin/activate
E=/work/exp30
date > $E/started
python stages/collect.py spatial --params $E/params.yaml --out-root $E/demos --metrics-dir $E/metrics > $E/collect.log 2>&1
date >> $E/started
mkdir -p $E/models/base && ln -sfn /work/main/models/base/openvla $E/models/base/openvla
python stages/train.py finetune openvla spatial --params $E/params.yaml --demos $E/demos --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots/train > $E/finetune.log 2>&1
date >> $E/started
python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval > $E/evaluate.log 2>&1
date >> $E/started
