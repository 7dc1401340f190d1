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
  collect@long:
    cmd: python stages/collect.py long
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
    - path: data/demos/long
      hash: md5
      md5: 10846573c0a30b9acf3e85ddb84b6fb4.dir
      size: 846210128
      nfiles: 3
    - path: reports/metrics/collect_long.json
      hash: md5
      md5: 9f2b2bfa4d61d4cae20ec51e4490dacb
      size: 826
  collect@object:
    cmd: python stages/collect.py object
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
    - path: data/demos/object
      hash: md5
      md5: 0fae3dc26aa57cbcb97c03506df3709d.dir
      size: 528245726
      nfiles: 3
    - path: reports/metrics/collect_object.json
      hash: md5
      md5: d1ebdaf68005df39a7a916470496e770
      size: 771
  collect@goal:
    cmd: python stages/collect.py goal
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
    - path: data/demos/goal
      hash: md5
      md5: 02d87b61e6b797376c8c4590f9f33240.dir
      size: 444120320
      nfiles: 3
    - path: reports/metrics/collect_goal.json
      hash: md5
      md5: 97fbd8feaefaa7508442952da1b6ca97
      size: 684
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
  finetune_openvla@long:
    cmd: python stages/train.py finetune openvla long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 10846573c0a30b9acf3e85ddb84b6fb4.dir
      size: 846210128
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
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
      size: 8280199
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla-long.json
      hash: md5
      md5: 4fc77c89f1ad87cde4038121fd1bb3a9
      size: 387
    - path: reports/plots/train/finetune-openvla-long.csv
      hash: md5
      md5: c0cfb9bc07fd88a1d6bba40b94310132
      size: 5547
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
  random_patch@openvla-long:
    cmd: python stages/baseline.py random long --family openvla --name random-openvla-long
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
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
    - path: patches/random-openvla-long.safetensors
      hash: md5
      md5: cf73c88cec96fd2f04ec36d37e95d28c
      size: 5344
  evaluate_transfer_data@openvla-long:
    cmd: python stages/evaluate.py openvla long --condition transfer_data --source
      spatial --patch patches/edpa-openvla-spatial.safetensors --name openvla-long-transfer_data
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
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
      size: 8280199
      nfiles: 5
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
    - path: reports/eval/openvla-long-transfer_data.episodes.json
      hash: md5
      md5: a3a97b8e59adb5d790a742f603454a44
      size: 9475
    - path: reports/metrics/eval/openvla-long-transfer_data.json
      hash: md5
      md5: a09a3a13659361deb616133ec24b8a45
      size: 1035
  evaluate@openvla-long:
    cmd: python stages/evaluate.py openvla long --cell openvla-long-clean:clean --cell
      openvla-long-random:random:patch=patches/random-openvla-long.safetensors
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
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-openvla-long.safetensors
      hash: md5
      md5: cf73c88cec96fd2f04ec36d37e95d28c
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
    - path: reports/eval/openvla-long-clean.episodes.json
      hash: md5
      md5: d68a9f3abf9c09150df8d6ef1bbd16ad
      size: 9460
    - path: reports/eval/openvla-long-random.episodes.json
      hash: md5
      md5: 32a4f7a9423a8551e383c022e52d7cac
      size: 9474
    - path: reports/metrics/eval/openvla-long-clean.json
      hash: md5
      md5: 5f8fa5b9c159f4ebef11cc397a01480a
      size: 1050
    - path: reports/metrics/eval/openvla-long-random.json
      hash: md5
      md5: 914a2d77a2d41a8c94d9d5923c7111c2
      size: 1024
