stages:
  collect:
    matrix:
      suite: ${suites}
    cmd: python stages/collect.py ${item.suite}
    deps:
      - stages/collect.py
      - stages/_common.py
      - edpa/envs
      - edpa/experts
      - edpa/data
      - edpa/executors.py
    params:
      - tasks
      - env
      - collect
    outs:
      - data/demos/${item.suite}
    metrics:
      - reports/metrics/collect_${item.suite}.json:
          cache: false

  train_base:
    matrix:
      family: ${train.families}
    cmd: python stages/train.py base ${item.family}
    deps:
      - stages/train.py
      - edpa/models
      - edpa/data/dataset.py
      - data/demos
    params:
      - suites
      - tasks
      - env.image_size
      - train.base
      - train.seed
      - train.threads
      - train.log_every
      - train.augment
      - train.models
    outs:
      - models/base/${item.family}
    metrics:
      - reports/metrics/train/base-${item.family}.json:
          cache: false
    plots:
      - reports/plots/train/base-${item.family}.csv:
          cache: false
          x: step
          y: loss

  finetune:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: python stages/train.py finetune ${item.family} ${item.suite}
    deps:
      - stages/train.py
      - edpa/models
      - edpa/data/dataset.py
      - data/demos/${item.suite}
      - models/base/${item.family}
    params:
      - tasks
      - env.image_size
      - train.finetune
      - train.seed
      - train.threads
      - train.log_every
      - train.augment
    outs:
      - models/victims/${item.family}-${item.suite}
    metrics:
      - reports/metrics/train/finetune-${item.family}-${item.suite}.json:
          cache: false
    plots:
      - reports/plots/train/finetune-${item.family}-${item.suite}.csv:
          cache: false
          x: step
          y: loss

  # pi0 is fine-tuned once on all suites, as the paper's pi0.
  finetune_pi0:
    cmd: python stages/train.py finetune pi0 all
    deps:
      - stages/train.py
      - edpa/models
      - edpa/data/dataset.py
      - data/demos
      - models/base/pi0
    params:
      - suites
      - tasks
      - env.image_size
      - train.finetune
      - train.seed
      - train.threads
      - train.log_every
      - train.augment
    outs:
      - models/victims/pi0-all
    metrics:
      - reports/metrics/train/finetune-pi0-all.json:
          cache: false
    plots:
      - reports/plots/train/finetune-pi0-all.csv:
          cache: false
          x: step
          y: loss

  evaluate_clean:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: python stages/evaluate.py ${item.family} ${item.suite} --condition clean
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${item.suite}
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${item.suite}-clean.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${item.suite}-clean.json:
          cache: false

  evaluate_clean_pi0:
    matrix:
      suite: ${suites}
    cmd: python stages/evaluate.py pi0 ${item.suite} --condition clean
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${item.suite}-clean.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${item.suite}-clean.json:
          cache: false
