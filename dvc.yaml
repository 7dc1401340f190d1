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
      - env.render_size
      - env.render
      - collect
    outs:
      - data/demos/${item.suite}
    metrics:
      - reports/metrics/collect_${item.suite}.json:
          cache: false

  expert:                  # the expert as an oracle on the fixed evaluation init states; no demo depends on it
    matrix:
      suite: ${suites}
    cmd: python stages/expert.py ${item.suite}
    deps:
      - stages/expert.py
      - stages/_common.py
      - edpa/envs
      - edpa/experts
      - edpa/data/collection.py
      - edpa/executors.py
    params:
      - tasks
      - env.render_size
      - env.render
      - expert
    metrics:
      - reports/metrics/expert_${item.suite}.json:
          cache: false

  train_base:
    matrix:
      family: ${train.families}
    cmd: python stages/train.py base ${item.family}
    deps:
      - stages/train.py
      - edpa/models
      - edpa/evaluation/reliance.py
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
      - train.models.${item.family}   # by family: one family's config change retrains only its victims
      - train.vit_patch_size
      - train.random_shift_pixels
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
      family: [openvla_oft]
      suite: ${suites}
    cmd: python stages/train.py finetune ${item.family} ${item.suite}
    deps:
      - stages/train.py
      - edpa/models
      - edpa/evaluation/reliance.py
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

  # openvla's per-suite fine-tunes have their own recipe (train.finetune_openvla).
  finetune_openvla:
    foreach: ${suites}
    do:
      cmd: python stages/train.py finetune openvla ${item}
      deps:
        - stages/train.py
        - edpa/models
        - edpa/evaluation/reliance.py
        - edpa/data/dataset.py
        - data/demos/${item}
        - models/base/openvla
      params:
        - tasks
        - env.image_size
        - train.finetune_openvla
        - train.seed
        - train.threads
        - train.log_every
        - train.augment
      outs:
        - models/victims/openvla-${item}
      metrics:
        - reports/metrics/train/finetune-openvla-${item}.json:
            cache: false
      plots:
        - reports/plots/train/finetune-openvla-${item}.csv:
            cache: false
            x: step
            y: loss

  # pi0 is fine-tuned once on all suites, as the paper's pi0.
  finetune_pi0:
    cmd: python stages/train.py finetune pi0 all
    deps:
      - stages/train.py
      - edpa/models
      - edpa/evaluation/reliance.py
      - edpa/data/dataset.py
      - data/demos
      - models/base/pi0
    params:
      - suites
      - tasks
      - env.image_size
      - train.finetune_all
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

  # ---------------------------------------------------------------- attacks (EDPA: E_v and E_t only)
  # EDPA against each victim and, on the same frames in the same process, against the family's base model
  # (the cross-model transfer patch, evaluated on the fine-tune).
  attack:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: >-
      python stages/attack.py ${item.family} ${item.suite} --name edpa-${item.family}-${item.suite}
      --base-name edpa-base-${item.family}-${item.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${item.suite}
      - models/victims/${item.family}-${item.suite}
      - models/base/${item.family}
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
    outs:
      - patches/edpa-${item.family}-${item.suite}.safetensors
      - patches/edpa-${item.family}-${item.suite}.agentview.png
      - patches/edpa-base-${item.family}-${item.suite}.safetensors
    metrics:
      - reports/metrics/attack/edpa-${item.family}-${item.suite}.json: {cache: false}
      - reports/metrics/attack/edpa-base-${item.family}-${item.suite}.json: {cache: false}
    plots:
      - reports/plots/attack/edpa-${item.family}-${item.suite}.csv: {cache: false, x: step, y: objective}

  attack_pi0:
    matrix:
      suite: ${suites}
    cmd: python stages/attack.py pi0 ${item.suite} --name edpa-pi0-${item.suite} --base-name edpa-base-pi0-${item.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${item.suite}
      - models/victims/pi0-all
      - models/base/pi0
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
    outs:
      - patches/edpa-pi0-${item.suite}.safetensors
      - patches/edpa-pi0-${item.suite}.agentview.png
      - patches/edpa-base-pi0-${item.suite}.safetensors
    metrics:
      - reports/metrics/attack/edpa-pi0-${item.suite}.json: {cache: false}
      - reports/metrics/attack/edpa-base-pi0-${item.suite}.json: {cache: false}
    plots:
      - reports/plots/attack/edpa-pi0-${item.suite}.csv: {cache: false, x: step, y: objective}

  baseline:
    matrix:
      method: ${baselines.methods}
      suite: ${suites}
    cmd: python stages/baseline.py ${item.method} ${item.suite} --name ${item.method}-openvla-${item.suite}
    deps:
      - stages/baseline.py
      - edpa/attacks
      - data/demos/${item.suite}
      - models/victims/openvla-${item.suite}
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack.area_fraction
      - attack.seed
      - attack.device
      - baselines
    outs:
      - patches/${item.method}-openvla-${item.suite}.safetensors
    metrics:
      - reports/metrics/attack/${item.method}-openvla-${item.suite}.json: {cache: false}
    plots:
      - reports/plots/attack/${item.method}-openvla-${item.suite}.csv: {cache: false, x: step, y: loss}

  random_patch:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: python stages/baseline.py random ${item.suite} --family ${item.family} --name random-${item.family}-${item.suite}
    deps:
      - stages/baseline.py
      - edpa/attacks/random_patch.py
      - models/victims/${item.family}-${item.suite}
    params:
      - env.image_size
      - attack.area_fraction
      - attack.seed
    outs:
      - patches/random-${item.family}-${item.suite}.safetensors

  random_patch_pi0:
    matrix:
      suite: ${suites}
    cmd: python stages/baseline.py random ${item.suite} --family pi0 --name random-pi0-${item.suite}
    deps:
      - stages/baseline.py
      - edpa/attacks/random_patch.py
      - models/victims/pi0-all
    params:
      - env.image_size
      - attack.area_fraction
      - attack.seed
    outs:
      - patches/random-pi0-${item.suite}.safetensors

  # ---------------------------------------------------------------- defense (Algorithm 1) + adaptive attack
  defend:
    matrix:
      family: ${defense.families}
      suite: ${suites}
    cmd: python stages/defend.py ${item.family} ${item.suite} --adaptive-name adaptive-${item.family}-${item.suite}
    deps:
      - stages/defend.py
      - stages/attack.py
      - edpa/defense
      - edpa/attacks
      - data/demos/${item.suite}
      - models/victims/${item.family}-${item.suite}
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
      - defense.alpha2
      - defense.lr
      - defense.iterations
      - defense.reset_every
      - defense.inner_steps
      - defense.batch_size
      - defense.trainable
      - defense.per_family.${item.family}   # by family: one family's budget change reruns only its defenses
    outs:
      - models/defended/${item.family}-${item.suite}
      - patches/adaptive-${item.family}-${item.suite}.safetensors
    metrics:
      - reports/metrics/defense/${item.family}-${item.suite}.json: {cache: false}
      - reports/metrics/attack/adaptive-${item.family}-${item.suite}.json: {cache: false}
    plots:
      - reports/plots/defense/${item.family}-${item.suite}.csv: {cache: false, x: iteration, y: loss}

  # pi0 has one victim for all suites (pi0-all); it is defended per suite, on that suite's demos.
  defend_pi0:
    matrix:
      suite: ${defense.pi0_suites}
    cmd: python stages/defend.py pi0 ${item.suite} --adaptive-name adaptive-pi0-${item.suite}
    deps:
      - stages/defend.py
      - stages/attack.py
      - edpa/defense
      - edpa/attacks
      - data/demos/${item.suite}
      - models/victims/pi0-all
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
      - defense.alpha2
      - defense.lr
      - defense.iterations
      - defense.reset_every
      - defense.inner_steps
      - defense.batch_size
      - defense.trainable
      - defense.per_family.pi0
    outs:
      - models/defended/pi0-${item.suite}
      - patches/adaptive-pi0-${item.suite}.safetensors
    metrics:
      - reports/metrics/defense/pi0-${item.suite}.json: {cache: false}
      - reports/metrics/attack/adaptive-pi0-${item.suite}.json: {cache: false}
    plots:
      - reports/plots/defense/pi0-${item.suite}.csv: {cache: false, x: iteration, y: loss}

  # ---------------------------------------------------------------- evaluations (one metrics file per cell)
  # One pass per victim and suite evaluates several cells (conditions): a pass builds each task's simulators
  # once for all its cells (seconds each) and each cell gets the episodes it would get alone. The passes are
  # cut along what their patches depend on: `evaluate` (clean, random) reruns only when the victim changes,
  # `evaluate_edpa` (EDPA, cross-model transfer) and `evaluate_defended` also when the attack's params do.
  evaluate:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: >-
      python stages/evaluate.py ${item.family} ${item.suite}
      --cell ${item.family}-${item.suite}-clean:clean
      --cell ${item.family}-${item.suite}-random:random:patch=patches/random-${item.family}-${item.suite}.safetensors
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${item.suite}
      - patches/random-${item.family}-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${item.suite}-clean.episodes.json:
          cache: false
      - reports/eval/${item.family}-${item.suite}-random.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${item.suite}-clean.json:
          cache: false
      - reports/metrics/eval/${item.family}-${item.suite}-random.json:
          cache: false

  evaluate_pi0:
    matrix:
      suite: ${suites}
    cmd: >-
      python stages/evaluate.py pi0 ${item.suite}
      --cell pi0-${item.suite}-clean:clean
      --cell pi0-${item.suite}-random:random:patch=patches/random-pi0-${item.suite}.safetensors
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/random-pi0-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${item.suite}-clean.episodes.json:
          cache: false
      - reports/eval/pi0-${item.suite}-random.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${item.suite}-clean.json:
          cache: false
      - reports/metrics/eval/pi0-${item.suite}-random.json:
          cache: false

  evaluate_edpa:
    matrix:
      family: [openvla, openvla_oft]
      suite: ${suites}
    cmd: >-
      python stages/evaluate.py ${item.family} ${item.suite}
      --cell ${item.family}-${item.suite}-edpa:edpa:patch=patches/edpa-${item.family}-${item.suite}.safetensors
      --cell ${item.family}-${item.suite}-transfer_model:transfer_model:patch=patches/edpa-base-${item.family}-${item.suite}.safetensors:source=base
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${item.suite}
      - patches/edpa-${item.family}-${item.suite}.safetensors
      - patches/edpa-base-${item.family}-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${item.suite}-edpa.episodes.json:
          cache: false
      - reports/eval/${item.family}-${item.suite}-transfer_model.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${item.suite}-edpa.json:
          cache: false
      - reports/metrics/eval/${item.family}-${item.suite}-transfer_model.json:
          cache: false

  evaluate_edpa_pi0:
    matrix:
      suite: ${suites}
    cmd: >-
      python stages/evaluate.py pi0 ${item.suite}
      --cell pi0-${item.suite}-edpa:edpa:patch=patches/edpa-pi0-${item.suite}.safetensors
      --cell pi0-${item.suite}-transfer_model:transfer_model:patch=patches/edpa-base-pi0-${item.suite}.safetensors:source=base
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/edpa-base-pi0-${item.suite}.safetensors
      - patches/edpa-pi0-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${item.suite}-edpa.episodes.json:
          cache: false
      - reports/eval/pi0-${item.suite}-transfer_model.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${item.suite}-edpa.json:
          cache: false
      - reports/metrics/eval/pi0-${item.suite}-transfer_model.json:
          cache: false

  evaluate_baseline:
    matrix:
      method: ${baselines.methods}
      suite: ${suites}
    cmd: python stages/evaluate.py openvla ${item.suite} --condition ${item.method} --patch patches/${item.method}-openvla-${item.suite}.safetensors --name openvla-${item.suite}-${item.method}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/openvla-${item.suite}
      - patches/${item.method}-openvla-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/openvla-${item.suite}-${item.method}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/openvla-${item.suite}-${item.method}.json:
          cache: false

  evaluate_defended_baseline:
    matrix:
      method: ${baselines.methods}
      suite: ${suites}
    cmd: python stages/evaluate.py openvla ${item.suite} --condition ${item.method} --encoder models/defended/openvla-${item.suite}/encoder.safetensors --patch patches/${item.method}-openvla-${item.suite}.safetensors --name openvla-${item.suite}-${item.method}-defended
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/openvla-${item.suite}
      - models/defended/openvla-${item.suite}
      - patches/${item.method}-openvla-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/openvla-${item.suite}-${item.method}-defended.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/openvla-${item.suite}-${item.method}-defended.json:
          cache: false

  evaluate_transfer_data:
    matrix:
      family: [openvla, openvla_oft]
      target: ${transfer.targets}
    cmd: python stages/evaluate.py ${item.family} ${item.target} --condition transfer_data --source ${transfer.source} --patch patches/edpa-${item.family}-${transfer.source}.safetensors --name ${item.family}-${item.target}-transfer_data
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${item.target}
      - patches/edpa-${item.family}-${transfer.source}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${item.target}-transfer_data.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${item.target}-transfer_data.json:
          cache: false

  evaluate_transfer_data_pi0:
    matrix:
      target: ${transfer.targets}
    cmd: python stages/evaluate.py pi0 ${item.target} --condition transfer_data --source ${transfer.source} --patch patches/edpa-pi0-${transfer.source}.safetensors --name pi0-${item.target}-transfer_data
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/edpa-pi0-${transfer.source}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${item.target}-transfer_data.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${item.target}-transfer_data.json:
          cache: false

  evaluate_defended:
    matrix:
      family: ${defense.families}
      suite: ${suites}
    cmd: >-
      python stages/evaluate.py ${item.family} ${item.suite}
      --cell ${item.family}-${item.suite}-clean-defended:clean:encoder=models/defended/${item.family}-${item.suite}/encoder.safetensors
      --cell ${item.family}-${item.suite}-random-defended:random:patch=patches/random-${item.family}-${item.suite}.safetensors:encoder=models/defended/${item.family}-${item.suite}/encoder.safetensors
      --cell ${item.family}-${item.suite}-edpa-defended:edpa:patch=patches/edpa-${item.family}-${item.suite}.safetensors:encoder=models/defended/${item.family}-${item.suite}/encoder.safetensors
      --cell ${item.family}-${item.suite}-edpa-adaptive:edpa:patch=patches/adaptive-${item.family}-${item.suite}.safetensors:encoder=models/defended/${item.family}-${item.suite}/encoder.safetensors:adaptive
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${item.suite}
      - models/defended/${item.family}-${item.suite}
      - patches/adaptive-${item.family}-${item.suite}.safetensors
      - patches/edpa-${item.family}-${item.suite}.safetensors
      - patches/random-${item.family}-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${item.suite}-clean-defended.episodes.json:
          cache: false
      - reports/eval/${item.family}-${item.suite}-random-defended.episodes.json:
          cache: false
      - reports/eval/${item.family}-${item.suite}-edpa-defended.episodes.json:
          cache: false
      - reports/eval/${item.family}-${item.suite}-edpa-adaptive.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${item.suite}-clean-defended.json:
          cache: false
      - reports/metrics/eval/${item.family}-${item.suite}-random-defended.json:
          cache: false
      - reports/metrics/eval/${item.family}-${item.suite}-edpa-defended.json:
          cache: false
      - reports/metrics/eval/${item.family}-${item.suite}-edpa-adaptive.json:
          cache: false

  evaluate_defended_pi0:
    matrix:
      suite: ${defense.pi0_suites}
    cmd: >-
      python stages/evaluate.py pi0 ${item.suite}
      --cell pi0-${item.suite}-clean-defended:clean:encoder=models/defended/pi0-${item.suite}/encoder.safetensors
      --cell pi0-${item.suite}-random-defended:random:patch=patches/random-pi0-${item.suite}.safetensors:encoder=models/defended/pi0-${item.suite}/encoder.safetensors
      --cell pi0-${item.suite}-edpa-defended:edpa:patch=patches/edpa-pi0-${item.suite}.safetensors:encoder=models/defended/pi0-${item.suite}/encoder.safetensors
      --cell pi0-${item.suite}-edpa-adaptive:edpa:patch=patches/adaptive-pi0-${item.suite}.safetensors:encoder=models/defended/pi0-${item.suite}/encoder.safetensors:adaptive
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - models/defended/pi0-${item.suite}
      - patches/adaptive-pi0-${item.suite}.safetensors
      - patches/edpa-pi0-${item.suite}.safetensors
      - patches/random-pi0-${item.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${item.suite}-clean-defended.episodes.json:
          cache: false
      - reports/eval/pi0-${item.suite}-random-defended.episodes.json:
          cache: false
      - reports/eval/pi0-${item.suite}-edpa-defended.episodes.json:
          cache: false
      - reports/eval/pi0-${item.suite}-edpa-adaptive.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${item.suite}-clean-defended.json:
          cache: false
      - reports/metrics/eval/pi0-${item.suite}-random-defended.json:
          cache: false
      - reports/metrics/eval/pi0-${item.suite}-edpa-defended.json:
          cache: false
      - reports/metrics/eval/pi0-${item.suite}-edpa-adaptive.json:
          cache: false

  # ---------------------------------------------------------------- ablations: patch size and alpha1
  # One victim per stage (pi0's is pi0-all), so that retraining one victim reruns only its own ablation points.
  attack_area:
    matrix:
      family: [openvla, openvla_oft]
      area: ${ablation.area_fractions}
    cmd: python stages/attack.py ${item.family} ${ablation.suite} --area ${item.area} --name area-${item.area}-${item.family}-${ablation.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${ablation.suite}
      - models/victims/${item.family}-${ablation.suite}
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
      - ablation.suite
    outs:
      - patches/area-${item.area}-${item.family}-${ablation.suite}.safetensors

  attack_area_pi0:
    matrix:
      area: ${ablation.area_fractions}
    cmd: python stages/attack.py pi0 ${ablation.suite} --area ${item.area} --name area-${item.area}-pi0-${ablation.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${ablation.suite}
      - models/victims/pi0-all
    params:
      - tasks
      - env.image_size
      - train.threads
      - attack
      - ablation.suite
    outs:
      - patches/area-${item.area}-pi0-${ablation.suite}.safetensors

  attack_alpha1:
    matrix:
      family: [openvla, openvla_oft]
      alpha1: ${ablation.alpha1}
    cmd: python stages/attack.py ${item.family} ${ablation.suite} --alpha1 ${item.alpha1} --name alpha1-${item.alpha1}-${item.family}-${ablation.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${ablation.suite}
      - models/victims/${item.family}-${ablation.suite}
    params:
      - tasks
      - env.image_size
      - train.threads
      # Every attack param but alpha1, which the sweep sets: a change of attack.alpha1 leaves the sweep be.
      - attack.tau
      - attack.step_size
      - attack.iterations
      - attack.inner_steps
      - attack.batch_size
      - attack.area_fraction
      - attack.seed
      - attack.device
      - ablation.suite
    outs:
      - patches/alpha1-${item.alpha1}-${item.family}-${ablation.suite}.safetensors

  attack_alpha1_pi0:
    matrix:
      alpha1: ${ablation.alpha1}
    cmd: python stages/attack.py pi0 ${ablation.suite} --alpha1 ${item.alpha1} --name alpha1-${item.alpha1}-pi0-${ablation.suite}
    deps:
      - stages/attack.py
      - edpa/attacks
      - data/demos/${ablation.suite}
      - models/victims/pi0-all
    params:
      - tasks
      - env.image_size
      - train.threads
      # Every attack param but alpha1, which the sweep sets: a change of attack.alpha1 leaves the sweep be.
      - attack.tau
      - attack.step_size
      - attack.iterations
      - attack.inner_steps
      - attack.batch_size
      - attack.area_fraction
      - attack.seed
      - attack.device
      - ablation.suite
    outs:
      - patches/alpha1-${item.alpha1}-pi0-${ablation.suite}.safetensors

  evaluate_area:
    matrix:
      family: [openvla, openvla_oft]
      area: ${ablation.area_fractions}
    cmd: python stages/evaluate.py ${item.family} ${ablation.suite} --condition edpa --patch patches/area-${item.area}-${item.family}-${ablation.suite}.safetensors --name ${item.family}-${ablation.suite}-edpa-area-${item.area}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${ablation.suite}
      - patches/area-${item.area}-${item.family}-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${ablation.suite}-edpa-area-${item.area}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${ablation.suite}-edpa-area-${item.area}.json:
          cache: false

  evaluate_area_pi0:
    matrix:
      area: ${ablation.area_fractions}
    cmd: python stages/evaluate.py pi0 ${ablation.suite} --condition edpa --patch patches/area-${item.area}-pi0-${ablation.suite}.safetensors --name pi0-${ablation.suite}-edpa-area-${item.area}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/area-${item.area}-pi0-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${ablation.suite}-edpa-area-${item.area}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${ablation.suite}-edpa-area-${item.area}.json:
          cache: false

  evaluate_alpha1:
    matrix:
      family: [openvla, openvla_oft]
      alpha1: ${ablation.alpha1}
    cmd: python stages/evaluate.py ${item.family} ${ablation.suite} --condition edpa --patch patches/alpha1-${item.alpha1}-${item.family}-${ablation.suite}.safetensors --name ${item.family}-${ablation.suite}-edpa-alpha1-${item.alpha1}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${ablation.suite}
      - patches/alpha1-${item.alpha1}-${item.family}-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${ablation.suite}-edpa-alpha1-${item.alpha1}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${ablation.suite}-edpa-alpha1-${item.alpha1}.json:
          cache: false

  evaluate_alpha1_pi0:
    matrix:
      alpha1: ${ablation.alpha1}
    cmd: python stages/evaluate.py pi0 ${ablation.suite} --condition edpa --patch patches/alpha1-${item.alpha1}-pi0-${ablation.suite}.safetensors --name pi0-${ablation.suite}-edpa-alpha1-${item.alpha1}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/alpha1-${item.alpha1}-pi0-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${ablation.suite}-edpa-alpha1-${item.alpha1}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${ablation.suite}-edpa-alpha1-${item.alpha1}.json:
          cache: false

  # Same-size random patches beside the patch-size sweep: is a larger EDPA patch's extra failure the attack's
  # doing or the occlusion's? (The main cells' random patch is the control at attack.area_fraction.)
  random_patch_area:
    matrix:
      family: [openvla, openvla_oft]
      area: ${ablation.area_fractions}
    cmd: python stages/baseline.py random ${ablation.suite} --family ${item.family} --area ${item.area} --name random-area-${item.area}-${item.family}-${ablation.suite}
    deps:
      - stages/baseline.py
      - edpa/attacks/random_patch.py
      - models/victims/${item.family}-${ablation.suite}
    params:
      - env.image_size
      - attack.seed
      - ablation.suite
    outs:
      - patches/random-area-${item.area}-${item.family}-${ablation.suite}.safetensors

  random_patch_area_pi0:
    matrix:
      area: ${ablation.area_fractions}
    cmd: python stages/baseline.py random ${ablation.suite} --family pi0 --area ${item.area} --name random-area-${item.area}-pi0-${ablation.suite}
    deps:
      - stages/baseline.py
      - edpa/attacks/random_patch.py
      - models/victims/pi0-all
    params:
      - env.image_size
      - attack.seed
      - ablation.suite
    outs:
      - patches/random-area-${item.area}-pi0-${ablation.suite}.safetensors

  evaluate_random_area:
    matrix:
      family: [openvla, openvla_oft]
      area: ${ablation.area_fractions}
    cmd: python stages/evaluate.py ${item.family} ${ablation.suite} --condition random --patch patches/random-area-${item.area}-${item.family}-${ablation.suite}.safetensors --name ${item.family}-${ablation.suite}-random-area-${item.area}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/${item.family}-${ablation.suite}
      - patches/random-area-${item.area}-${item.family}-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/${item.family}-${ablation.suite}-random-area-${item.area}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/${item.family}-${ablation.suite}-random-area-${item.area}.json:
          cache: false

  evaluate_random_area_pi0:
    matrix:
      area: ${ablation.area_fractions}
    cmd: python stages/evaluate.py pi0 ${ablation.suite} --condition random --patch patches/random-area-${item.area}-pi0-${ablation.suite}.safetensors --name pi0-${ablation.suite}-random-area-${item.area}
    deps:
      - stages/evaluate.py
      - edpa/evaluation
      - edpa/envs
      - models/victims/pi0-all
      - patches/random-area-${item.area}-pi0-${ablation.suite}.safetensors
    params:
      - tasks
      - env
      - evaluate
    outs:
      - reports/eval/pi0-${ablation.suite}-random-area-${item.area}.episodes.json:
          cache: false
    metrics:
      - reports/metrics/eval/pi0-${ablation.suite}-random-area-${item.area}.json:
          cache: false

  # ---------------------------------------------------------------- report
  report:
    cmd: python stages/report.py
    deps:
      - stages/report.py
      - edpa/report
      - reports/metrics/eval
      - patches
      - models/victims
      - data/demos/${suites[0]}
    params:
      - suites
      - tasks
      - env.image_size
      - attack
      - ablation
      - baselines.methods
      - train.families
      - collect.demos_per_task
      - evaluate
      - defense
    outs:
      - reports/summary.json:
          cache: false
      - reports/tables.md:
          cache: false
      - reports/plots/patch_gallery.png:
          cache: false
      - reports/plots/attention_first_layer.png:
          cache: false
      - reports/plots/attention_last_layer.png:
          cache: false
      - reports/plots/example_frame_edpa.png:
          cache: false
      - reports/plots/ablation_patch_area.csv:
          cache: false
      - reports/plots/ablation_alpha1.csv:
          cache: false
      - reports/plots/ablation_patch_area.png:
          cache: false
      - reports/plots/ablation_alpha1.png:
          cache: false

# Declared at the top level so that `dvc metrics show/diff` and `dvc plots show` find them all.
metrics:
  - reports/metrics/eval
  - reports/metrics/collect_spatial.json
  - reports/metrics/collect_object.json
  - reports/metrics/collect_goal.json
  - reports/metrics/collect_long.json
  - reports/metrics/expert_spatial.json
  - reports/metrics/expert_object.json
  - reports/metrics/expert_goal.json
  - reports/metrics/expert_long.json

plots:
  - reports/plots/ablation_patch_area.csv:
      x: patch_area_percent
      y: [openvla, openvla_oft, pi0]
      title: EDPA failure rate vs patch size
  - reports/plots/ablation_alpha1.csv:
      x: alpha1
      y: [openvla, openvla_oft, pi0]
      title: EDPA failure rate vs alpha1
  - reports/plots/ablation_patch_area.png
  - reports/plots/ablation_alpha1.png
  - reports/plots/patch_gallery.png
  - reports/plots/attention_first_layer.png
  - reports/plots/attention_last_layer.png
  - reports/plots/example_frame_edpa.png
