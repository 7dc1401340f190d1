#!/bin/bash
# openvla with a proprio token (proprio_dropout 0.5, as openvla_oft in the default profile), 1,800 fine-tuning steps,
# outside DVC (so dvc.lock keeps the default victim); stage scripts of the main tree, params in this folder.
set -e
cd /work/main && source .venv/bin/activate
E=/work/exp_proprio
date > $E/started
python stages/train.py base openvla --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots/train > $E/base.log 2>&1
date >> $E/started
python stages/train.py finetune openvla spatial --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots/train > $E/finetune.log 2>&1
date >> $E/started
python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval > $E/evaluate.log 2>&1
date >> $E/started
