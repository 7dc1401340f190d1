schema: '2.0'
stages:
  collect@spatial:
    cmd: python stages/collect.py spatial
    deps:
    - path: edpa/data
      hash: md5
      md5: 5730dbe1a7c9be252f4095c187d36ac5.dir
      size: 18811
      nfiles: 4
    - path: edpa/envs
      hash: md5
      md5: f500ae07c7077e8771c508462a9a25f5.dir
      size: 29371
      nfiles: 3
    - path: edpa/executors.py
      hash: md5
      md5: 222ed185e007860e4a1069604f4eca2f
      size: 3776
    - path: edpa/experts
      hash: md5
      md5: c9c3471cb1bf0df3d20320be37690115.dir
      size: 108822
      nfiles: 10
    - path: stages/_common.py
      hash: md5
      md5: 3f881329492428d4b2058d95fb1e9b43
      size: 3111
    - path: stages/collect.py
      hash: md5
      md5: 0c4becc72aff9cfe333fd00e4dc3a453
      size: 5467
    params:
      params.yaml:
        collect:
          demos_per_task: 20
          max_attempts_per_task: 40
          noise_scale: 0.05
          joint_noise: 0.0
          seed: 0
          workers: 2
          extra_attempts: 0.15
        env.render:
          multisampling: false
          reflections: false
          shadows: true
          skybox: true
          offscene_spotlights: false
        env.render_size: 128
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: data/demos/spatial
      hash: md5
      md5: 50caad87a3e6babbe7de7036b0596f4a.dir
      size: 356344851
      nfiles: 3
    - path: reports/metrics/collect_spatial.json
      hash: md5
      md5: 16df4556abc4d814583d6e5dc0c10256
      size: 803
  train_base@openvla:
    cmd: python stages/train.py base openvla
    deps:
    - path: data/demos
      hash: md5
      md5: 399c99589796be2812b70ae232de38f2.dir
      size: 2174921025
      nfiles: 12
    - path: edpa/data/dataset.py
      hash: md5
      md5: 9f5a9b78379d114ac885860efc9dc150
      size: 4884
    - path: edpa/evaluation/reliance.py
      hash: md5
      md5: 82cacec91c91c8ce625b0500fb727e5e
      size: 3910
    - path: edpa/models
      hash: md5
      md5: 6014c4c76d0b03521450f23fc3dc6e69.dir
      size: 109473
      nfiles: 15
    - path: stages/train.py
      hash: md5
      md5: 3612752a6b560b7a9125ae29059243b5
      size: 4390
    params:
      params.yaml:
        env.image_size: 64
        suites:
        - spatial
        - object
        - goal
        - long
        tasks:
        - 0
        - 1
        - 2
        train.augment: true
        train.base:
          steps: 1500
          batch_size: 32
          lr: 0.0003
          warmup_steps: 100
        train.log_every: 50
        train.models.openvla:
          wrist_camera: true
          chunk: 8
          previous_token_noise: 1.0
          action_decoding: expected
        train.random_shift_pixels: 4
        train.seed: 0
        train.threads: 2
        train.vit_patch_size: null
    outs:
    - path: models/base/openvla
      hash: md5
      md5: bf5d9735c01c1ad810650fdd244ba6e4.dir
      size: 8280072
      nfiles: 5
    - path: reports/metrics/train/base-openvla.json
      hash: md5
      md5: d2bdc672e771650ae0de8192c4f997b9
      size: 424
    - path: reports/plots/train/base-openvla.csv
      hash: md5
      md5: 5dbd5b025dd83275c3ffff45eb4d69ed
      size: 1905
  finetune_openvla@spatial:
    cmd: python stages/train.py finetune openvla spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 50caad87a3e6babbe7de7036b0596f4a.dir
      size: 356344851
      nfiles: 3
    - path: edpa/data/dataset.py
      hash: md5
      md5: 9f5a9b78379d114ac885860efc9dc150
      size: 4884
    - path: edpa/evaluation/reliance.py
      hash: md5
      md5: 82cacec91c91c8ce625b0500fb727e5e
      size: 3910
    - path: edpa/models
      hash: md5
      md5: 6014c4c76d0b03521450f23fc3dc6e69.dir
      size: 109473
      nfiles: 15
    - path: models/base/openvla
      hash: md5
      md5: bf5d9735c01c1ad810650fdd244ba6e4.dir
      size: 8280072
      nfiles: 5
    - path: stages/train.py
      hash: md5
      md5: 3612752a6b560b7a9125ae29059243b5
      size: 4390
    params:
      params.yaml:
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.augment: true
        train.finetune_openvla:
          steps: 1800
          batch_size: 32
          lr: 0.0003
          warmup_steps: 50
          suite_steps:
            long: 4300
        train.log_every: 50
        train.seed: 0
        train.threads: 2
    outs:
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla-spatial.json
      hash: md5
      md5: e6609daaed587c2f4f4501e160a9bc16
      size: 386
    - path: reports/plots/train/finetune-openvla-spatial.csv
      hash: md5
      md5: 3d4fec580d8d6bbe12e9c07b7b493e13
      size: 2303
  random_patch@openvla-spatial:
    cmd: python stages/baseline.py random spatial --family openvla --name random-openvla-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-openvla-spatial.safetensors
      hash: md5
      md5: d6a0b4be529e388e665edb13109cab0e
      size: 5344
  evaluate@openvla-spatial:
    cmd: python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean
      --cell openvla-spatial-random:random:patch=patches/random-openvla-spatial.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: f500ae07c7077e8771c508462a9a25f5.dir
      size: 29371
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: f60b701a32f1b11d310d899a1441c5cf.dir
      size: 23406
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-openvla-spatial.safetensors
      hash: md5
      md5: d6a0b4be529e388e665edb13109cab0e
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: 191614682905eeb6f6f077584b776a85
      size: 6050
    params:
      params.yaml:
        env:
          image_size: 64
          render_size: 128
          render:
            multisampling: false
            reflections: false
            shadows: true
            skybox: true
            offscene_spotlights: false
        evaluate:
          episodes_per_task: 10
          seeds:
          - 0
          workers: 2
          executor: local
          ray_address: null
          max_steps: null
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-clean.episodes.json
      hash: md5
      md5: 26e8c3feb5bfe974184415c9a858a342
      size: 9508
    - path: reports/eval/openvla-spatial-random.episodes.json
      hash: md5
      md5: 830ca2a49524669d8db5696b6bfe6c8e
      size: 9530
    - path: reports/metrics/eval/openvla-spatial-clean.json
      hash: md5
      md5: 4a37b66e2871d5d26374b143ed9075d9
      size: 1039
    - path: reports/metrics/eval/openvla-spatial-random.json
      hash: md5
      md5: 1eb45289b37c776e31364ece11e43fc0
      size: 1027
  attack@openvla-spatial:
    cmd: python stages/attack.py openvla spatial --name edpa-openvla-spatial --base-name
      edpa-base-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 50caad87a3e6babbe7de7036b0596f4a.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/openvla
      hash: md5
      md5: bf5d9735c01c1ad810650fdd244ba6e4.dir
      size: 8280072
      nfiles: 5
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: 749ca757e0430de96dfd669c4fc4d9d9
      size: 5636
    params:
      params.yaml:
        attack:
          alpha1: 0.8
          tau: 0.07
          step_size: 0.00784313725490196
          iterations: 300
          inner_steps: 1
          batch_size: 16
          area_fraction: 0.05
          seed: 0
          device: cpu
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/edpa-base-openvla-spatial.safetensors
      hash: md5
      md5: 2df00b4ba331449030e77e9a8faa1f0c
      size: 5472
    - path: patches/edpa-openvla-spatial.agentview.png
      hash: md5
      md5: 04d05c75258dc01e21cffc882c5e862b
      size: 362
    - path: patches/edpa-openvla-spatial.safetensors
      hash: md5
      md5: 9c665affefbd7fec7ac580c616049848
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla-spatial.json
      hash: md5
      md5: ecbde3b40bb4b397eb96f9c49528dc22
      size: 677
    - path: reports/metrics/attack/edpa-openvla-spatial.json
      hash: md5
      md5: 3530e2a0c1bc72678cf68c7a5bb19408
      size: 677
    - path: reports/plots/attack/edpa-openvla-spatial.csv
      hash: md5
      md5: 8e92b3d5e78d272afdcb03e9d16abad0
      size: 69322
  evaluate_edpa@openvla-spatial:
    cmd: python stages/evaluate.py openvla spatial --cell openvla-spatial-edpa:edpa:patch=patches/edpa-openvla-spatial.safetensors
      --cell openvla-spatial-transfer_model:transfer_model:patch=patches/edpa-base-openvla-spatial.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: f500ae07c7077e8771c508462a9a25f5.dir
      size: 29371
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: f60b701a32f1b11d310d899a1441c5cf.dir
      size: 23406
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: patches/edpa-base-openvla-spatial.safetensors
      hash: md5
      md5: 2df00b4ba331449030e77e9a8faa1f0c
      size: 5472
    - path: patches/edpa-openvla-spatial.safetensors
      hash: md5
      md5: 9c665affefbd7fec7ac580c616049848
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 191614682905eeb6f6f077584b776a85
      size: 6050
    params:
      params.yaml:
        env:
          image_size: 64
          render_size: 128
          render:
            multisampling: false
            reflections: false
            shadows: true
            skybox: true
            offscene_spotlights: false
        evaluate:
          episodes_per_task: 10
          seeds:
          - 0
          workers: 2
          executor: local
          ray_address: null
          max_steps: null
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa.episodes.json
      hash: md5
      md5: b8a14db550af26a9ffddd179b82a367b
      size: 9559
    - path: reports/eval/openvla-spatial-transfer_model.episodes.json
      hash: md5
      md5: aa9d5a3091b34aeb18b2905ca903a0b5
      size: 9549
    - path: reports/metrics/eval/openvla-spatial-edpa.json
      hash: md5
      md5: 35d4e16966116c1bb066c5e01ee924fa
      size: 1024
    - path: reports/metrics/eval/openvla-spatial-transfer_model.json
      hash: md5
      md5: 7287c5ed51d872a8c92b987571f76258
      size: 1036
  defend@openvla-spatial:
    cmd: python stages/defend.py openvla spatial --adaptive-name adaptive-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 50caad87a3e6babbe7de7036b0596f4a.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 4b19250cf45ec16b71881181af0870fc.dir
      size: 21780
      nfiles: 2
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: 749ca757e0430de96dfd669c4fc4d9d9
      size: 5636
    - path: stages/defend.py
      hash: md5
      md5: 56266e6bb89018324ce40489edef20f4
      size: 4073
    params:
      params.yaml:
        attack:
          alpha1: 0.8
          tau: 0.07
          step_size: 0.00784313725490196
          iterations: 300
          inner_steps: 1
          batch_size: 16
          area_fraction: 0.05
          seed: 0
          device: cpu
        defense.alpha2: 0.5
        defense.batch_size: 16
        defense.inner_steps: 1
        defense.iterations: 300
        defense.lr: 1e-05
        defense.per_family.openvla:
          lr: 0.0001
          iterations: 3000
          inner_steps: 4
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla-spatial
      hash: md5
      md5: 0ef28d3de2246921f1d2d8ad619dc111.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla-spatial.safetensors
      hash: md5
      md5: 8b151aa38750749d894f76e9e5c5aedb
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla-spatial.json
      hash: md5
      md5: 3357a5f2c126c71dde03f6024529158c
      size: 679
    - path: reports/metrics/defense/openvla-spatial.json
      hash: md5
      md5: 088cb74d380e387756a122073dff3838
      size: 190
    - path: reports/plots/defense/openvla-spatial.csv
      hash: md5
      md5: b1a3571202147d34134c0984db6db6d7
      size: 1055485
  evaluate_defended@openvla-spatial:
    cmd: python stages/evaluate.py openvla spatial --cell openvla-spatial-clean-defended:clean:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell openvla-spatial-random-defended:random:patch=patches/random-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell openvla-spatial-edpa-defended:edpa:patch=patches/edpa-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell openvla-spatial-edpa-adaptive:edpa:patch=patches/adaptive-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: f500ae07c7077e8771c508462a9a25f5.dir
      size: 29371
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: f60b701a32f1b11d310d899a1441c5cf.dir
      size: 23406
      nfiles: 7
    - path: models/defended/openvla-spatial
      hash: md5
      md5: 0ef28d3de2246921f1d2d8ad619dc111.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: patches/adaptive-openvla-spatial.safetensors
      hash: md5
      md5: 8b151aa38750749d894f76e9e5c5aedb
      size: 5480
    - path: patches/edpa-openvla-spatial.safetensors
      hash: md5
      md5: 9c665affefbd7fec7ac580c616049848
      size: 5480
    - path: patches/random-openvla-spatial.safetensors
      hash: md5
      md5: d6a0b4be529e388e665edb13109cab0e
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: 191614682905eeb6f6f077584b776a85
      size: 6050
    params:
      params.yaml:
        env:
          image_size: 64
          render_size: 128
          render:
            multisampling: false
            reflections: false
            shadows: true
            skybox: true
            offscene_spotlights: false
        evaluate:
          episodes_per_task: 10
          seeds:
          - 0
          workers: 2
          executor: local
          ray_address: null
          max_steps: null
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-clean-defended.episodes.json
      hash: md5
      md5: b5cde8f947e6c1d7d90343afbd46ad55
      size: 9504
    - path: reports/eval/openvla-spatial-edpa-adaptive.episodes.json
      hash: md5
      md5: 3e6587178c190e32dbf7dd103eb040af
      size: 9515
    - path: reports/eval/openvla-spatial-edpa-defended.episodes.json
      hash: md5
      md5: ae169815a7cbc9679e0d77d020b62557
      size: 9517
    - path: reports/eval/openvla-spatial-random-defended.episodes.json
      hash: md5
      md5: 600e62e328bbace311a8fa2239e666f3
      size: 9520
    - path: reports/metrics/eval/openvla-spatial-clean-defended.json
      hash: md5
      md5: f4811d90d5669c37bf8cc6c28b45f224
      size: 1068
    - path: reports/metrics/eval/openvla-spatial-edpa-adaptive.json
      hash: md5
      md5: eb7494b77e25747fc0a0d76e2ca067aa
      size: 1052
    - path: reports/metrics/eval/openvla-spatial-edpa-defended.json
      hash: md5
      md5: fda35e4d3662336e88984efa1919c745
      size: 1067
    - path: reports/metrics/eval/openvla-spatial-random-defended.json
      hash: md5
      md5: 7b5a6259e6551087ae97faee382d8f9f
      size: 1071
