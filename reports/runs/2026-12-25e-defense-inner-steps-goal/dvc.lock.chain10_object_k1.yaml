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
  train_base@openvla_oft:
    cmd: python stages/train.py base openvla_oft
    deps:
    - path: data/demos
      hash: md5
      md5: b916cc797f68d1ad73259d9a971e0cb0.dir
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
        train.models.openvla_oft:
          proprio_dropout: 0.5
        train.random_shift_pixels: 4
        train.seed: 0
        train.threads: 2
        train.vit_patch_size:
    outs:
    - path: models/base/openvla_oft
      hash: md5
      md5: 47ec1183459b1b697433ea4b4d40739f.dir
      size: 8187914
      nfiles: 5
    - path: reports/metrics/train/base-openvla_oft.json
      hash: md5
      md5: e0660f7dd523d6494e054261170fce7a
      size: 452
    - path: reports/plots/train/base-openvla_oft.csv
      hash: md5
      md5: 8268600cf2032c291cda3ae17f23418b
      size: 1963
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
        train.vit_patch_size:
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
  finetune@openvla_oft-object:
    cmd: python stages/train.py finetune openvla_oft object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/data/dataset.py
      hash: md5
      md5: 9f5a9b78379d114ac885860efc9dc150
      size: 4884
    - path: edpa/evaluation/reliance.py
      hash: md5
      md5: ea328a0e87b423bba77eb63c92140920
      size: 3189
    - path: edpa/models
      hash: md5
      md5: 910cc2ef513a910240e67843e3f2aaa6.dir
      size: 102085
      nfiles: 15
    - path: models/base/openvla_oft
      hash: md5
      md5: d20e64b9673a50174e5eb75299fa4ac7.dir
      size: 8187846
      nfiles: 5
    - path: stages/train.py
      hash: md5
      md5: 1473c65f91e6ee47b567d2ac5017584d
      size: 4271
    params:
      params.yaml:
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.augment: true
        train.finetune:
          steps: 1800
          batch_size: 32
          lr: 0.0003
          warmup_steps: 50
        train.log_every: 50
        train.seed: 0
        train.threads: 2
    outs:
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla_oft-object.json
      hash: md5
      md5: 39cc74fd19daa02d5688551b7f277969
      size: 390
    - path: reports/plots/train/finetune-openvla_oft-object.csv
      hash: md5
      md5: 361011518a74664cc43e1bf6acc50abb
      size: 2385
  finetune@openvla_oft-goal:
    cmd: python stages/train.py finetune openvla_oft goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/data/dataset.py
      hash: md5
      md5: 9f5a9b78379d114ac885860efc9dc150
      size: 4884
    - path: edpa/evaluation/reliance.py
      hash: md5
      md5: ea328a0e87b423bba77eb63c92140920
      size: 3189
    - path: edpa/models
      hash: md5
      md5: 910cc2ef513a910240e67843e3f2aaa6.dir
      size: 102085
      nfiles: 15
    - path: models/base/openvla_oft
      hash: md5
      md5: d20e64b9673a50174e5eb75299fa4ac7.dir
      size: 8187846
      nfiles: 5
    - path: stages/train.py
      hash: md5
      md5: 1473c65f91e6ee47b567d2ac5017584d
      size: 4271
    params:
      params.yaml:
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.augment: true
        train.finetune:
          steps: 1800
          batch_size: 32
          lr: 0.0003
          warmup_steps: 50
        train.log_every: 50
        train.seed: 0
        train.threads: 2
    outs:
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla_oft-goal.json
      hash: md5
      md5: faf8fe7d5219919dfcc237a18fd7f111
      size: 385
    - path: reports/plots/train/finetune-openvla_oft-goal.csv
      hash: md5
      md5: 6e2ac3715084f10ad30a3b6ad8841b6c
      size: 2388
  finetune@openvla_oft-long:
    cmd: python stages/train.py finetune openvla_oft long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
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
    - path: models/base/openvla_oft
      hash: md5
      md5: 47ec1183459b1b697433ea4b4d40739f.dir
      size: 8187914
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
        train.finetune:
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
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla_oft-long.json
      hash: md5
      md5: 2f8ec464fd73e15643e8cc3124adf8a4
      size: 416
    - path: reports/plots/train/finetune-openvla_oft-long.csv
      hash: md5
      md5: 38608e381c6e4498fdc79c042123d5a4
      size: 5658
  train_base@pi0:
    cmd: python stages/train.py base pi0
    deps:
    - path: data/demos
      hash: md5
      md5: b916cc797f68d1ad73259d9a971e0cb0.dir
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
        train.models.pi0: {}
        train.random_shift_pixels: 4
        train.seed: 0
        train.threads: 2
        train.vit_patch_size:
    outs:
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
    - path: reports/metrics/train/base-pi0.json
      hash: md5
      md5: e0be2ba0fa30f62145ab4f94e2f473f9
      size: 444
    - path: reports/plots/train/base-pi0.csv
      hash: md5
      md5: 7c8cc8203bbb952e4b2053d3e53362da
      size: 1940
  finetune_pi0:
    cmd: python stages/train.py finetune pi0 all
    deps:
    - path: data/demos
      hash: md5
      md5: b916cc797f68d1ad73259d9a971e0cb0.dir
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
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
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
        train.finetune_all:
          steps: 14400
          batch_size: 32
          lr: 0.0003
          warmup_steps: 50
        train.log_every: 50
        train.seed: 0
        train.threads: 2
    outs:
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: reports/metrics/train/finetune-pi0-all.json
      hash: md5
      md5: 54b5ffeed9c100199ebd86f121fde068
      size: 450
    - path: reports/plots/train/finetune-pi0-all.csv
      hash: md5
      md5: da3ddcedfaac4744085ce7e4b0f755bb
      size: 19208
  finetune@openvla_oft-spatial:
    cmd: python stages/train.py finetune openvla_oft spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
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
    - path: models/base/openvla_oft
      hash: md5
      md5: 47ec1183459b1b697433ea4b4d40739f.dir
      size: 8187914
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
        train.finetune:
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
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla_oft-spatial.json
      hash: md5
      md5: ed3fc909e0ec9b9ccc271b6c84640d64
      size: 417
    - path: reports/plots/train/finetune-openvla_oft-spatial.csv
      hash: md5
      md5: d8038509c3cb21aaa9ab8580e85f6dbb
      size: 2377
  random_patch@openvla_oft-goal:
    cmd: python stages/baseline.py random goal --family openvla_oft --name 
      random-openvla_oft-goal
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 1a816977e4dc6c471951d98ff2830c6b
      size: 3540
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-openvla_oft-goal.safetensors
      hash: md5
      md5: 0f40eed6ff025efc5345eaf023135b2d
      size: 5344
  evaluate@openvla_oft-goal:
    cmd: python stages/evaluate.py openvla_oft goal --cell 
      openvla_oft-goal-clean:clean --cell 
      openvla_oft-goal-random:random:patch=patches/random-openvla_oft-goal.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: patches/random-openvla_oft-goal.safetensors
      hash: md5
      md5: 0f40eed6ff025efc5345eaf023135b2d
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-goal-clean.episodes.json
      hash: md5
      md5: cd8e7ce4f45a89708878f548169804a7
      size: 10866
    - path: reports/eval/openvla_oft-goal-random.episodes.json
      hash: md5
      md5: 2293f42685a48766033d42794d4df5dc
      size: 10859
    - path: reports/metrics/eval/openvla_oft-goal-clean.json
      hash: md5
      md5: 3e55b39ebfb14bd2824115b846c999ff
      size: 890
    - path: reports/metrics/eval/openvla_oft-goal-random.json
      hash: md5
      md5: 5e15d2fd2b0cf083afa9e244b089eb44
      size: 894
  random_patch@openvla_oft-spatial:
    cmd: python stages/baseline.py random spatial --family openvla_oft --name 
      random-openvla_oft-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 517be5da1637c19654023c30faf763bf.dir
      size: 8187973
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 1a816977e4dc6c471951d98ff2830c6b
      size: 3540
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-openvla_oft-spatial.safetensors
      hash: md5
      md5: a6bd284d814af48e4a8819c69a8cc00b
      size: 5352
  evaluate@openvla_oft-spatial:
    cmd: python stages/evaluate.py openvla_oft spatial --cell 
      openvla_oft-spatial-clean:clean --cell 
      openvla_oft-spatial-random:random:patch=patches/random-openvla_oft-spatial.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 517be5da1637c19654023c30faf763bf.dir
      size: 8187973
      nfiles: 5
    - path: patches/random-openvla_oft-spatial.safetensors
      hash: md5
      md5: a6bd284d814af48e4a8819c69a8cc00b
      size: 5352
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-clean.episodes.json
      hash: md5
      md5: 9c2c161e8564ad462ec6cb002614ec30
      size: 12036
    - path: reports/eval/openvla_oft-spatial-random.episodes.json
      hash: md5
      md5: 15f2b86b4b28bdeff07000444823239c
      size: 12045
    - path: reports/metrics/eval/openvla_oft-spatial-clean.json
      hash: md5
      md5: 7323477ba01d74fd990d2ae7688ad34f
      size: 1023
    - path: reports/metrics/eval/openvla_oft-spatial-random.json
      hash: md5
      md5: 6951c0656cb148995d8d410b6f8321cb
      size: 1011
  random_patch@openvla_oft-long:
    cmd: python stages/baseline.py random long --family openvla_oft --name 
      random-openvla_oft-long
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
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
    - path: patches/random-openvla_oft-long.safetensors
      hash: md5
      md5: 32d03615999d9aaa1bbfef1acf338229
      size: 5344
  evaluate@openvla_oft-long:
    cmd: python stages/evaluate.py openvla_oft long --cell 
      openvla_oft-long-clean:clean --cell 
      openvla_oft-long-random:random:patch=patches/random-openvla_oft-long.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: patches/random-openvla_oft-long.safetensors
      hash: md5
      md5: 32d03615999d9aaa1bbfef1acf338229
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-long-clean.episodes.json
      hash: md5
      md5: 4251e3a375d19d0b712ac371f2e81149
      size: 12040
    - path: reports/eval/openvla_oft-long-random.episodes.json
      hash: md5
      md5: 87c23c9f1df2131267d63d6403527b77
      size: 12044
    - path: reports/metrics/eval/openvla_oft-long-clean.json
      hash: md5
      md5: ad8aaf3949941e9b8f52a7ea167606c3
      size: 1040
    - path: reports/metrics/eval/openvla_oft-long-random.json
      hash: md5
      md5: 185aec22d6726a706fa6669ca9974ad5
      size: 1075
  random_patch@openvla_oft-object:
    cmd: python stages/baseline.py random object --family openvla_oft --name 
      random-openvla_oft-object
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 1a816977e4dc6c471951d98ff2830c6b
      size: 3540
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-openvla_oft-object.safetensors
      hash: md5
      md5: 4bd57a0cccc731a2f1c7e4444f5ad5aa
      size: 5352
  evaluate@openvla_oft-object:
    cmd: python stages/evaluate.py openvla_oft object --cell 
      openvla_oft-object-clean:clean --cell 
      openvla_oft-object-random:random:patch=patches/random-openvla_oft-object.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: patches/random-openvla_oft-object.safetensors
      hash: md5
      md5: 4bd57a0cccc731a2f1c7e4444f5ad5aa
      size: 5352
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-object-clean.episodes.json
      hash: md5
      md5: ce1f92c2692f0c82142c17a60da5b00d
      size: 11453
    - path: reports/eval/openvla_oft-object-random.episodes.json
      hash: md5
      md5: 62a4b561da0a4c1a98d7e884e45646c5
      size: 11435
    - path: reports/metrics/eval/openvla_oft-object-clean.json
      hash: md5
      md5: 98c0ef2e0211dfd39a9dc07175068874
      size: 945
    - path: reports/metrics/eval/openvla_oft-object-random.json
      hash: md5
      md5: d8108cf77d9854047d8737021168d189
      size: 966
  random_patch_pi0@spatial:
    cmd: python stages/baseline.py random spatial --family pi0 --name 
      random-pi0-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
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
    - path: patches/random-pi0-spatial.safetensors
      hash: md5
      md5: 91e9d8b7636644c8027367ff46ba967c
      size: 5344
  evaluate_pi0@spatial:
    cmd: python stages/evaluate.py pi0 spatial --cell pi0-spatial-clean:clean 
      --cell 
      pi0-spatial-random:random:patch=patches/random-pi0-spatial.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-pi0-spatial.safetensors
      hash: md5
      md5: 91e9d8b7636644c8027367ff46ba967c
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-clean.episodes.json
      hash: md5
      md5: 59f23266fd799494cbdc94afc76b9b21
      size: 12057
    - path: reports/eval/pi0-spatial-random.episodes.json
      hash: md5
      md5: fa369c7ef853138ed0d81b0e412c7b0e
      size: 12056
    - path: reports/metrics/eval/pi0-spatial-clean.json
      hash: md5
      md5: dad2a2c5be01887e801febaf700a87de
      size: 1066
    - path: reports/metrics/eval/pi0-spatial-random.json
      hash: md5
      md5: cd902d8216246379540d5b2d71c2a23d
      size: 1069
  attack@openvla_oft-spatial:
    cmd: python stages/attack.py openvla_oft spatial --name 
      edpa-openvla_oft-spatial --base-name edpa-base-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/openvla_oft
      hash: md5
      md5: 47ec1183459b1b697433ea4b4d40739f.dir
      size: 8187914
      nfiles: 5
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-openvla_oft-spatial.safetensors
      hash: md5
      md5: 2b5a916415a6543cf5a93340d78f57d7
      size: 5480
    - path: patches/edpa-openvla_oft-spatial.agentview.png
      hash: md5
      md5: 56e614aab3f3a7bfbf609a11468dd172
      size: 311
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla_oft-spatial.json
      hash: md5
      md5: 3688a41898d8e45af5c8f4a1e8d6a41c
      size: 675
    - path: reports/metrics/attack/edpa-openvla_oft-spatial.json
      hash: md5
      md5: 4ff7b25a988a7676f511d0a07010f05a
      size: 683
    - path: reports/plots/attack/edpa-openvla_oft-spatial.csv
      hash: md5
      md5: ce0d0443cc78ef68c296793e210f2f7a
      size: 69554
  evaluate_edpa@openvla_oft-spatial:
    cmd: python stages/evaluate.py openvla_oft spatial --cell 
      openvla_oft-spatial-edpa:edpa:patch=patches/edpa-openvla_oft-spatial.safetensors
      --cell 
      openvla_oft-spatial-transfer_model:transfer_model:patch=patches/edpa-base-openvla_oft-spatial.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 517be5da1637c19654023c30faf763bf.dir
      size: 8187973
      nfiles: 5
    - path: patches/edpa-base-openvla_oft-spatial.safetensors
      hash: md5
      md5: 2b5a916415a6543cf5a93340d78f57d7
      size: 5480
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa.episodes.json
      hash: md5
      md5: 95faf33e1f6bf0b04892bd9996b155f1
      size: 12052
    - path: reports/eval/openvla_oft-spatial-transfer_model.episodes.json
      hash: md5
      md5: fd7f84c76fa2291739aea1d27d61e62c
      size: 12062
    - path: reports/metrics/eval/openvla_oft-spatial-edpa.json
      hash: md5
      md5: 06acdb9d0b5cad85521a4872494daca9
      size: 1024
    - path: reports/metrics/eval/openvla_oft-spatial-transfer_model.json
      hash: md5
      md5: 0d8a68bb7d0406bf2aaa68691ff6c6e6
      size: 1036
  attack@openvla_oft-object:
    cmd: python stages/attack.py openvla_oft object --name 
      edpa-openvla_oft-object --base-name edpa-base-openvla_oft-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: 5d8e5e9133feca07cb2441fad61df2db.dir
      size: 103444
      nfiles: 10
    - path: models/base/openvla_oft
      hash: md5
      md5: d20e64b9673a50174e5eb75299fa4ac7.dir
      size: 8187846
      nfiles: 5
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: aa6c39df9f8b2fc12f83dea21a2e9544
      size: 5554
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
    - path: patches/edpa-base-openvla_oft-object.safetensors
      hash: md5
      md5: ee8b95a8dcbc113b4c51c025c9e53f24
      size: 5480
    - path: patches/edpa-openvla_oft-object.agentview.png
      hash: md5
      md5: 78dbcefcc89c97e74d07f48cee2abcbb
      size: 339
    - path: patches/edpa-openvla_oft-object.safetensors
      hash: md5
      md5: cf80b6f1bf67ba1d9ac8fb3b15cb28b4
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla_oft-object.json
      hash: md5
      md5: f380f8889f1f72861ff3b4c5864bb6d1
      size: 676
    - path: reports/metrics/attack/edpa-openvla_oft-object.json
      hash: md5
      md5: f714e48391906739c53e553974f0916a
      size: 683
    - path: reports/plots/attack/edpa-openvla_oft-object.csv
      hash: md5
      md5: e958b621cc8fb29d24e56f4cc7aa1c8f
      size: 69562
  evaluate_edpa@openvla_oft-object:
    cmd: python stages/evaluate.py openvla_oft object --cell 
      openvla_oft-object-edpa:edpa:patch=patches/edpa-openvla_oft-object.safetensors
      --cell 
      openvla_oft-object-transfer_model:transfer_model:patch=patches/edpa-base-openvla_oft-object.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: patches/edpa-base-openvla_oft-object.safetensors
      hash: md5
      md5: ee8b95a8dcbc113b4c51c025c9e53f24
      size: 5480
    - path: patches/edpa-openvla_oft-object.safetensors
      hash: md5
      md5: cf80b6f1bf67ba1d9ac8fb3b15cb28b4
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-object-edpa.episodes.json
      hash: md5
      md5: c4db66e1f2f3afcd03af152a5e1ea0bb
      size: 11459
    - path: reports/eval/openvla_oft-object-transfer_model.episodes.json
      hash: md5
      md5: 5b74951b0dd4c39c6d81b5a89bf58b42
      size: 11444
    - path: reports/metrics/eval/openvla_oft-object-edpa.json
      hash: md5
      md5: 4afbe5d0c27f119a1dc49a4a41634a55
      size: 916
    - path: reports/metrics/eval/openvla_oft-object-transfer_model.json
      hash: md5
      md5: 64323e2109faf874627a9f96207ed976
      size: 958
  attack_pi0@spatial:
    cmd: python stages/attack.py pi0 spatial --name edpa-pi0-spatial --base-name
      edpa-base-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-pi0-spatial.safetensors
      hash: md5
      md5: 912b10c7f6a56b23bf08862114cf7d5e
      size: 5472
    - path: patches/edpa-pi0-spatial.agentview.png
      hash: md5
      md5: 2afe855184280efda48e0a11dbde6320
      size: 291
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: reports/metrics/attack/edpa-base-pi0-spatial.json
      hash: md5
      md5: 02b64a271119b25b6e76021ce5553b2c
      size: 669
    - path: reports/metrics/attack/edpa-pi0-spatial.json
      hash: md5
      md5: 874d67d0665189dadfb452e64870130b
      size: 672
    - path: reports/plots/attack/edpa-pi0-spatial.csv
      hash: md5
      md5: df6bd5d83123e9bca8c59cb08362dde0
      size: 68613
  evaluate_edpa_pi0@spatial:
    cmd: python stages/evaluate.py pi0 spatial --cell 
      pi0-spatial-edpa:edpa:patch=patches/edpa-pi0-spatial.safetensors --cell 
      pi0-spatial-transfer_model:transfer_model:patch=patches/edpa-base-pi0-spatial.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-base-pi0-spatial.safetensors
      hash: md5
      md5: 912b10c7f6a56b23bf08862114cf7d5e
      size: 5472
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa.episodes.json
      hash: md5
      md5: 330addfc1a9f6904e45ec2e372e91440
      size: 12072
    - path: reports/eval/pi0-spatial-transfer_model.episodes.json
      hash: md5
      md5: 288e776d400075572097b5eab33d2794
      size: 12061
    - path: reports/metrics/eval/pi0-spatial-edpa.json
      hash: md5
      md5: 0488b31f815ef24c6912adae7426e53d
      size: 1020
    - path: reports/metrics/eval/pi0-spatial-transfer_model.json
      hash: md5
      md5: 57d2b63273590a1456deda8cba31e1a0
      size: 1032
  defend@openvla_oft-spatial:
    cmd: python stages/defend.py openvla_oft spatial --adaptive-name 
      adaptive-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: 5d8e5e9133feca07cb2441fad61df2db.dir
      size: 103444
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 517be5da1637c19654023c30faf763bf.dir
      size: 8187973
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: aa6c39df9f8b2fc12f83dea21a2e9544
      size: 5554
    - path: stages/defend.py
      hash: md5
      md5: 1144e2f080c666c0a7e3224f4cce4bdb
      size: 3733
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
        defense:
          alpha2: 0.5
          lr: 1e-05
          iterations: 300
          reset_every: 1000
          inner_steps: 1
          batch_size: 16
          trainable: encoder
          families:
          - openvla
          - openvla_oft
          pi0_suites:
          - spatial
          - object
          - goal
          - long
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla_oft-spatial
      hash: md5
      md5: 1748844274dd1524149fd23648271a91.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla_oft-spatial.safetensors
      hash: md5
      md5: f4fa0d152dcf2a1efad50184d010644a
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla_oft-spatial.json
      hash: md5
      md5: 67cf8d020083916c920512302c5bb4e0
      size: 683
    - path: reports/metrics/defense/openvla_oft-spatial.json
      hash: md5
      md5: 5440efed4b3687dfc65e67af452b9ae8
      size: 169
    - path: reports/plots/defense/openvla_oft-spatial.csv
      hash: md5
      md5: 50f62352e96de7a7c86b5ba2bd6a1b00
      size: 105024
  evaluate_defended@openvla_oft-spatial:
    cmd: python stages/evaluate.py openvla_oft spatial --cell 
      openvla_oft-spatial-clean-defended:clean:encoder=models/defended/openvla_oft-spatial/encoder.safetensors
      --cell 
      openvla_oft-spatial-random-defended:random:patch=patches/random-openvla_oft-spatial.safetensors:encoder=models/defended/openvla_oft-spatial/encoder.safetensors
      --cell 
      openvla_oft-spatial-edpa-defended:edpa:patch=patches/edpa-openvla_oft-spatial.safetensors:encoder=models/defended/openvla_oft-spatial/encoder.safetensors
      --cell 
      openvla_oft-spatial-edpa-adaptive:edpa:patch=patches/adaptive-openvla_oft-spatial.safetensors:encoder=models/defended/openvla_oft-spatial/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/defended/openvla_oft-spatial
      hash: md5
      md5: 1748844274dd1524149fd23648271a91.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 517be5da1637c19654023c30faf763bf.dir
      size: 8187973
      nfiles: 5
    - path: patches/adaptive-openvla_oft-spatial.safetensors
      hash: md5
      md5: f4fa0d152dcf2a1efad50184d010644a
      size: 5480
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: patches/random-openvla_oft-spatial.safetensors
      hash: md5
      md5: a6bd284d814af48e4a8819c69a8cc00b
      size: 5352
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-clean-defended.episodes.json
      hash: md5
      md5: 19653065e2c8eb33dc6f003ab19cf40e
      size: 12033
    - path: reports/eval/openvla_oft-spatial-edpa-adaptive.episodes.json
      hash: md5
      md5: fea5775d9b0c9f054d9a0e7f7888b543
      size: 12052
    - path: reports/eval/openvla_oft-spatial-edpa-defended.episodes.json
      hash: md5
      md5: 23a0cddcbf45b9a9bd6e5157c4d5c636
      size: 12055
    - path: reports/eval/openvla_oft-spatial-random-defended.episodes.json
      hash: md5
      md5: cd3c8967b33d6e141593420e3cdaa0b7
      size: 12041
    - path: reports/metrics/eval/openvla_oft-spatial-clean-defended.json
      hash: md5
      md5: 77e6bcebf2972f92b5719dcee9b85589
      size: 1007
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-adaptive.json
      hash: md5
      md5: 34f6c93b757ffcaad3f256ccb1d94dfa
      size: 1021
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-defended.json
      hash: md5
      md5: e84d7a76c46cbb6fd0b0dc3d4be3a347
      size: 1007
    - path: reports/metrics/eval/openvla_oft-spatial-random-defended.json
      hash: md5
      md5: 41b896c28923d6c40cf7700f71be575b
      size: 979
  evaluate_transfer_data@openvla_oft-object:
    cmd: python stages/evaluate.py openvla_oft object --condition transfer_data 
      --source spatial --patch patches/edpa-openvla_oft-spatial.safetensors 
      --name openvla_oft-object-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-object-transfer_data.episodes.json
      hash: md5
      md5: c235330c27476d37db3588821acfc44a
      size: 11447
    - path: reports/metrics/eval/openvla_oft-object-transfer_data.json
      hash: md5
      md5: 2747e6722a7e85212875e67d142682b1
      size: 960
  attack@openvla_oft-goal:
    cmd: python stages/attack.py openvla_oft goal --name edpa-openvla_oft-goal 
      --base-name edpa-base-openvla_oft-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: 5d8e5e9133feca07cb2441fad61df2db.dir
      size: 103444
      nfiles: 10
    - path: models/base/openvla_oft
      hash: md5
      md5: d20e64b9673a50174e5eb75299fa4ac7.dir
      size: 8187846
      nfiles: 5
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: aa6c39df9f8b2fc12f83dea21a2e9544
      size: 5554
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
    - path: patches/edpa-base-openvla_oft-goal.safetensors
      hash: md5
      md5: 0215d997a81df9dcaa7b265615df4e57
      size: 5472
    - path: patches/edpa-openvla_oft-goal.agentview.png
      hash: md5
      md5: 8a227197b13af4ce8f15ba9cd9bec3ae
      size: 266
    - path: patches/edpa-openvla_oft-goal.safetensors
      hash: md5
      md5: c798af6c7d68be302010f5d1a56b9f95
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla_oft-goal.json
      hash: md5
      md5: 77dd0500eb3b5e4a1e4a77725be46df3
      size: 676
    - path: reports/metrics/attack/edpa-openvla_oft-goal.json
      hash: md5
      md5: bd9284400b3f68ca80b062b9ec28eb51
      size: 681
    - path: reports/plots/attack/edpa-openvla_oft-goal.csv
      hash: md5
      md5: d4d23d5c02d0eea2aa3ed93fa5c89da4
      size: 69824
  evaluate_edpa@openvla_oft-goal:
    cmd: python stages/evaluate.py openvla_oft goal --cell 
      openvla_oft-goal-edpa:edpa:patch=patches/edpa-openvla_oft-goal.safetensors
      --cell 
      openvla_oft-goal-transfer_model:transfer_model:patch=patches/edpa-base-openvla_oft-goal.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: patches/edpa-base-openvla_oft-goal.safetensors
      hash: md5
      md5: 0215d997a81df9dcaa7b265615df4e57
      size: 5472
    - path: patches/edpa-openvla_oft-goal.safetensors
      hash: md5
      md5: c798af6c7d68be302010f5d1a56b9f95
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-goal-edpa.episodes.json
      hash: md5
      md5: b585f86679e75792df16395b898fd50d
      size: 10866
    - path: reports/eval/openvla_oft-goal-transfer_model.episodes.json
      hash: md5
      md5: a44af67ac974438b871fd8c5b29efb1d
      size: 10861
    - path: reports/metrics/eval/openvla_oft-goal-edpa.json
      hash: md5
      md5: 5df2fe670c099550e1dbf69aa469492a
      size: 877
    - path: reports/metrics/eval/openvla_oft-goal-transfer_model.json
      hash: md5
      md5: 5cfd53469234bf3b3dfa1ba384dec178
      size: 935
  evaluate_transfer_data@openvla_oft-goal:
    cmd: python stages/evaluate.py openvla_oft goal --condition transfer_data 
      --source spatial --patch patches/edpa-openvla_oft-spatial.safetensors 
      --name openvla_oft-goal-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-goal-transfer_data.episodes.json
      hash: md5
      md5: a49737f2defee43a24d03488009f7911
      size: 10869
    - path: reports/metrics/eval/openvla_oft-goal-transfer_data.json
      hash: md5
      md5: d470535542df742ebbb24ee249cb5f5d
      size: 891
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
  attack_area_pi0@0.02:
    cmd: python stages/attack.py pi0 spatial --area 0.02 --name 
      area-0.02-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.02-pi0-spatial.safetensors
      hash: md5
      md5: 12677676e71cc09e510baaba123a6a27
      size: 2712
  attack_area_pi0@0.04:
    cmd: python stages/attack.py pi0 spatial --area 0.04 --name 
      area-0.04-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.04-pi0-spatial.safetensors
      hash: md5
      md5: 382e764e38de7bbb1b56cc7500b96050
      size: 4224
  attack_area_pi0@0.08:
    cmd: python stages/attack.py pi0 spatial --area 0.08 --name 
      area-0.08-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.08-pi0-spatial.safetensors
      hash: md5
      md5: a5a1a9e34463099688e45e19579aea5c
      size: 8544
  attack_area_pi0@0.1:
    cmd: python stages/attack.py pi0 spatial --area 0.1 --name 
      area-0.1-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.1-pi0-spatial.safetensors
      hash: md5
      md5: 46d5b4726016643dbeb03b4914184307
      size: 10368
  evaluate_area_pi0@0.02:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/area-0.02-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/area-0.02-pi0-spatial.safetensors
      hash: md5
      md5: 12677676e71cc09e510baaba123a6a27
      size: 2712
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-area-0.02.episodes.json
      hash: md5
      md5: d4e96dc9db2395153afd9a001feb139b
      size: 12079
    - path: reports/metrics/eval/pi0-spatial-edpa-area-0.02.json
      hash: md5
      md5: 22b2bea08de9ee7e3e1ef9757640f447
      size: 1020
  evaluate_area_pi0@0.04:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/area-0.04-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/area-0.04-pi0-spatial.safetensors
      hash: md5
      md5: 382e764e38de7bbb1b56cc7500b96050
      size: 4224
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-area-0.04.episodes.json
      hash: md5
      md5: e115fff4f38fbc5b86f31d680da9c082
      size: 12060
    - path: reports/metrics/eval/pi0-spatial-edpa-area-0.04.json
      hash: md5
      md5: 87633d622e2f1b3cc7eb6070a196d3d2
      size: 1020
  evaluate_area_pi0@0.08:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/area-0.08-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/area-0.08-pi0-spatial.safetensors
      hash: md5
      md5: a5a1a9e34463099688e45e19579aea5c
      size: 8544
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-area-0.08.episodes.json
      hash: md5
      md5: 4e760d31bc4d6c04639062b788749a69
      size: 12080
    - path: reports/metrics/eval/pi0-spatial-edpa-area-0.08.json
      hash: md5
      md5: 9aab42c3e1b8a3ce0c201ec47503e528
      size: 1019
  evaluate_area_pi0@0.1:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/area-0.1-pi0-spatial.safetensors --name pi0-spatial-edpa-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/area-0.1-pi0-spatial.safetensors
      hash: md5
      md5: 46d5b4726016643dbeb03b4914184307
      size: 10368
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-area-0.1.episodes.json
      hash: md5
      md5: 04301f42d3f6ab070447ed0e37ad6d3d
      size: 12070
    - path: reports/metrics/eval/pi0-spatial-edpa-area-0.1.json
      hash: md5
      md5: 7ceed01ca5a715ec5e5fcd1392d58ae3
      size: 1020
  random_patch@openvla-spatial:
    cmd: python stages/baseline.py random spatial --family openvla --name 
      random-openvla-spatial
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
    cmd: python stages/evaluate.py openvla spatial --cell 
      openvla-spatial-clean:clean --cell 
      openvla-spatial-random:random:patch=patches/random-openvla-spatial.safetensors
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
          ray_address:
          max_steps:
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
    cmd: python stages/attack.py openvla spatial --name edpa-openvla-spatial 
      --base-name edpa-base-openvla-spatial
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
    cmd: python stages/evaluate.py openvla spatial --cell 
      openvla-spatial-edpa:edpa:patch=patches/edpa-openvla-spatial.safetensors 
      --cell 
      openvla-spatial-transfer_model:transfer_model:patch=patches/edpa-base-openvla-spatial.safetensors:source=base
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
          ray_address:
          max_steps:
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
  baseline@uada-spatial:
    cmd: python stages/baseline.py uada spatial --name uada-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/uada-openvla-spatial.safetensors
      hash: md5
      md5: fd44da13a6980b6aa364581af14c7699
      size: 5448
    - path: reports/metrics/attack/uada-openvla-spatial.json
      hash: md5
      md5: 48d1c33497be8a88abf845afda3317fc
      size: 68
    - path: reports/plots/attack/uada-openvla-spatial.csv
      hash: md5
      md5: 3cf450c7301b8362345ba40bcf3c2198
      size: 52907
  baseline@upa-spatial:
    cmd: python stages/baseline.py upa spatial --name upa-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/upa-openvla-spatial.safetensors
      hash: md5
      md5: 4a70d746eec8cadfc82e158282424b99
      size: 5472
    - path: reports/metrics/attack/upa-openvla-spatial.json
      hash: md5
      md5: e5ca411e6087a0494c0c9584e870a2f1
      size: 67
    - path: reports/plots/attack/upa-openvla-spatial.csv
      hash: md5
      md5: a5150e39da749caae8e221a5b2dd00af
      size: 52597
  evaluate_baseline@uada-spatial:
    cmd: python stages/evaluate.py openvla spatial --condition uada --patch 
      patches/uada-openvla-spatial.safetensors --name openvla-spatial-uada
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-spatial.safetensors
      hash: md5
      md5: fd44da13a6980b6aa364581af14c7699
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-uada.episodes.json
      hash: md5
      md5: c6f2bd6c0baf7d97860cefdf7ee84059
      size: 12097
    - path: reports/metrics/eval/openvla-spatial-uada.json
      hash: md5
      md5: d248bef9e95fce7d0eccfc9508e03841
      size: 1025
  evaluate_baseline@upa-spatial:
    cmd: python stages/evaluate.py openvla spatial --condition upa --patch 
      patches/upa-openvla-spatial.safetensors --name openvla-spatial-upa
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-spatial.safetensors
      hash: md5
      md5: 4a70d746eec8cadfc82e158282424b99
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-upa.episodes.json
      hash: md5
      md5: 387d192372a0c0c28458b79f14ff47a5
      size: 12075
    - path: reports/metrics/eval/openvla-spatial-upa.json
      hash: md5
      md5: 31663cfd5bf014f1425b289ddd845074
      size: 1024
  defend@openvla-spatial:
    cmd: python stages/defend.py openvla spatial --adaptive-name 
      adaptive-openvla-spatial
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
          inner_steps: 2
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
      md5: c4619e9f8794952c927677f3dd422631.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla-spatial.safetensors
      hash: md5
      md5: 9a7f3368e282647b9589dbaf5f3a6912
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla-spatial.json
      hash: md5
      md5: 89b788d8b91660bf1c38fb4be4ed1c74
      size: 679
    - path: reports/metrics/defense/openvla-spatial.json
      hash: md5
      md5: 6e356208d676aa0576a0176a9e81451c
      size: 190
    - path: reports/plots/defense/openvla-spatial.csv
      hash: md5
      md5: a9b83ad67fe70ddd70ca3b9c760a3f22
      size: 1055752
  evaluate_defended_baseline@uada-spatial:
    cmd: python stages/evaluate.py openvla spatial --condition uada --encoder 
      models/defended/openvla-spatial/encoder.safetensors --patch 
      patches/uada-openvla-spatial.safetensors --name 
      openvla-spatial-uada-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-spatial
      hash: md5
      md5: a681109899067cc5b72d7935516c4567.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-spatial.safetensors
      hash: md5
      md5: fd44da13a6980b6aa364581af14c7699
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-uada-defended.episodes.json
      hash: md5
      md5: 52b29f29a79ed9fec20a16d66ec6ae41
      size: 12109
    - path: reports/metrics/eval/openvla-spatial-uada-defended.json
      hash: md5
      md5: 1c145c1992d6c94d7554547548cd8c35
      size: 1069
  evaluate_defended_baseline@upa-spatial:
    cmd: python stages/evaluate.py openvla spatial --condition upa --encoder 
      models/defended/openvla-spatial/encoder.safetensors --patch 
      patches/upa-openvla-spatial.safetensors --name 
      openvla-spatial-upa-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-spatial
      hash: md5
      md5: a681109899067cc5b72d7935516c4567.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-spatial.safetensors
      hash: md5
      md5: 4a70d746eec8cadfc82e158282424b99
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-upa-defended.episodes.json
      hash: md5
      md5: c783a8be30be7879debc801d4f33e6d7
      size: 12069
    - path: reports/metrics/eval/openvla-spatial-upa-defended.json
      hash: md5
      md5: facaf3de1bf729d64fc1c0fdc7f74a19
      size: 1067
  evaluate_defended@openvla-spatial:
    cmd: python stages/evaluate.py openvla spatial --cell 
      openvla-spatial-clean-defended:clean:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell 
      openvla-spatial-random-defended:random:patch=patches/random-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell 
      openvla-spatial-edpa-defended:edpa:patch=patches/edpa-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors
      --cell 
      openvla-spatial-edpa-adaptive:edpa:patch=patches/adaptive-openvla-spatial.safetensors:encoder=models/defended/openvla-spatial/encoder.safetensors:adaptive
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
      md5: c4619e9f8794952c927677f3dd422631.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-spatial
      hash: md5
      md5: cd4e7c6669c7caea2d4aa835eb54d3aa.dir
      size: 8280199
      nfiles: 5
    - path: patches/adaptive-openvla-spatial.safetensors
      hash: md5
      md5: 9a7f3368e282647b9589dbaf5f3a6912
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-clean-defended.episodes.json
      hash: md5
      md5: 1156f0d00bf7c49283985651c68e75fd
      size: 9509
    - path: reports/eval/openvla-spatial-edpa-adaptive.episodes.json
      hash: md5
      md5: 809e15eaa1228a9a2735fa123c0b440a
      size: 9522
    - path: reports/eval/openvla-spatial-edpa-defended.episodes.json
      hash: md5
      md5: 52fefba299c578a09c32050854e73f63
      size: 9518
    - path: reports/eval/openvla-spatial-random-defended.episodes.json
      hash: md5
      md5: f0748e0c6e36b239cc2d8439a03636a0
      size: 9509
    - path: reports/metrics/eval/openvla-spatial-clean-defended.json
      hash: md5
      md5: a096870b89ac61fb6de7d7e8bde94b68
      size: 1068
    - path: reports/metrics/eval/openvla-spatial-edpa-adaptive.json
      hash: md5
      md5: 709d016d86f43368f41f06c6495b5983
      size: 1067
    - path: reports/metrics/eval/openvla-spatial-edpa-defended.json
      hash: md5
      md5: a2d5c21f07be3221e95f18c3ea7bc8b3
      size: 1067
    - path: reports/metrics/eval/openvla-spatial-random-defended.json
      hash: md5
      md5: 5bb88fac652e24ee8f4d6852559ef291
      size: 1040
  finetune_openvla@object:
    cmd: python stages/train.py finetune openvla object
    deps:
    - path: data/demos/object
      hash: md5
      md5: 0fae3dc26aa57cbcb97c03506df3709d.dir
      size: 528245726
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
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
      size: 8280199
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla-object.json
      hash: md5
      md5: b6364a4d2258d6fd775d74ea5fb241a6
      size: 388
    - path: reports/plots/train/finetune-openvla-object.csv
      hash: md5
      md5: 4fa9b5884501c61c823fa2385b46e6fd
      size: 2304
  random_patch@openvla-object:
    cmd: python stages/baseline.py random object --family openvla --name 
      random-openvla-object
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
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
    - path: patches/random-openvla-object.safetensors
      hash: md5
      md5: f6ca1efab1e318b7de4f1c4a75a80682
      size: 5344
  evaluate@openvla-object:
    cmd: python stages/evaluate.py openvla object --cell 
      openvla-object-clean:clean --cell 
      openvla-object-random:random:patch=patches/random-openvla-object.safetensors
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
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-openvla-object.safetensors
      hash: md5
      md5: f6ca1efab1e318b7de4f1c4a75a80682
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-clean.episodes.json
      hash: md5
      md5: 05eb6f92028979e1d3fee608f5fa26a9
      size: 8898
    - path: reports/eval/openvla-object-random.episodes.json
      hash: md5
      md5: 1d1289d492cc56b68678f745808b76c6
      size: 8916
    - path: reports/metrics/eval/openvla-object-clean.json
      hash: md5
      md5: 57e6cf54c8569710b77a0bf24d11c4a7
      size: 1010
    - path: reports/metrics/eval/openvla-object-random.json
      hash: md5
      md5: 7ba4d4accdad299c48516ef26cb9088f
      size: 966
  finetune_openvla@goal:
    cmd: python stages/train.py finetune openvla goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 02d87b61e6b797376c8c4590f9f33240.dir
      size: 444120320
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
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
      size: 8280199
      nfiles: 5
    - path: reports/metrics/train/finetune-openvla-goal.json
      hash: md5
      md5: 8fca9cc8063221b8441c9d074519644a
      size: 385
    - path: reports/plots/train/finetune-openvla-goal.csv
      hash: md5
      md5: 000fd672940f007c8f053e9ed1472adb
      size: 2297
  random_patch@openvla-goal:
    cmd: python stages/baseline.py random goal --family openvla --name 
      random-openvla-goal
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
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
    - path: patches/random-openvla-goal.safetensors
      hash: md5
      md5: ac863dfdd2ae786ead5d26be6060497e
      size: 5344
  evaluate@openvla-goal:
    cmd: python stages/evaluate.py openvla goal --cell openvla-goal-clean:clean 
      --cell 
      openvla-goal-random:random:patch=patches/random-openvla-goal.safetensors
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
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-openvla-goal.safetensors
      hash: md5
      md5: ac863dfdd2ae786ead5d26be6060497e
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-clean.episodes.json
      hash: md5
      md5: 04489d9c17009a34b9f11b3c0f44608f
      size: 8334
    - path: reports/eval/openvla-goal-random.episodes.json
      hash: md5
      md5: 3203153f093d9dcdffbc9c1a4b3cd119
      size: 8340
    - path: reports/metrics/eval/openvla-goal-clean.json
      hash: md5
      md5: e55d8633d4e0cec53d645a189cefa5d2
      size: 954
    - path: reports/metrics/eval/openvla-goal-random.json
      hash: md5
      md5: 6f9c04a4b4cd55140dcc5ee2532784f3
      size: 942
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
  random_patch@openvla-long:
    cmd: python stages/baseline.py random long --family openvla --name 
      random-openvla-long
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
  evaluate@openvla-long:
    cmd: python stages/evaluate.py openvla long --cell openvla-long-clean:clean 
      --cell 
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
          ray_address:
          max_steps:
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
  attack@openvla-object:
    cmd: python stages/attack.py openvla object --name edpa-openvla-object 
      --base-name edpa-base-openvla-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: 0fae3dc26aa57cbcb97c03506df3709d.dir
      size: 528245726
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
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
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
    - path: patches/edpa-base-openvla-object.safetensors
      hash: md5
      md5: e037acf8a8c9785a99550f9dfb157754
      size: 5472
    - path: patches/edpa-openvla-object.agentview.png
      hash: md5
      md5: 65e47deda00cae6fc258b292712465a9
      size: 536
    - path: patches/edpa-openvla-object.safetensors
      hash: md5
      md5: d1036ea6f277904a7942e93930239130
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla-object.json
      hash: md5
      md5: 14dec862285e0d8e3bc6ebc96d0560b2
      size: 669
    - path: reports/metrics/attack/edpa-openvla-object.json
      hash: md5
      md5: 71c19d7e008d6d506166cd6fab16e6d8
      size: 675
    - path: reports/plots/attack/edpa-openvla-object.csv
      hash: md5
      md5: 5e52e40de24a1a9ef72fa855b1293a91
      size: 69117
  evaluate_edpa@openvla-object:
    cmd: python stages/evaluate.py openvla object --cell 
      openvla-object-edpa:edpa:patch=patches/edpa-openvla-object.safetensors 
      --cell 
      openvla-object-transfer_model:transfer_model:patch=patches/edpa-base-openvla-object.safetensors:source=base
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
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
      size: 8280199
      nfiles: 5
    - path: patches/edpa-base-openvla-object.safetensors
      hash: md5
      md5: e037acf8a8c9785a99550f9dfb157754
      size: 5472
    - path: patches/edpa-openvla-object.safetensors
      hash: md5
      md5: d1036ea6f277904a7942e93930239130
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-edpa.episodes.json
      hash: md5
      md5: 1758328c5559e6ca649efc0cbfc6dd6c
      size: 8920
    - path: reports/eval/openvla-object-transfer_model.episodes.json
      hash: md5
      md5: 02cc509dd22b40eacb23d4ac9f3ce3c3
      size: 8927
    - path: reports/metrics/eval/openvla-object-edpa.json
      hash: md5
      md5: bc53068a82496bcb7782c41ba91aa4ad
      size: 963
    - path: reports/metrics/eval/openvla-object-transfer_model.json
      hash: md5
      md5: 42a932b640241cd56375c759ff106859
      size: 975
  attack@openvla-goal:
    cmd: python stages/attack.py openvla goal --name edpa-openvla-goal 
      --base-name edpa-base-openvla-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 02d87b61e6b797376c8c4590f9f33240.dir
      size: 444120320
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
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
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
    - path: patches/edpa-base-openvla-goal.safetensors
      hash: md5
      md5: cfe1d7162540a1c0fc09dfe240393ccf
      size: 5472
    - path: patches/edpa-openvla-goal.agentview.png
      hash: md5
      md5: c0383e7e2a4ce9103279fa4a884a4ed4
      size: 251
    - path: patches/edpa-openvla-goal.safetensors
      hash: md5
      md5: b31ef9cee3f800c9499a54419c39bf1b
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla-goal.json
      hash: md5
      md5: 85a443c6b591c2227d8aa3b49d2aa679
      size: 670
    - path: reports/metrics/attack/edpa-openvla-goal.json
      hash: md5
      md5: 84ca1545bd1701270fcb22161b602232
      size: 676
    - path: reports/plots/attack/edpa-openvla-goal.csv
      hash: md5
      md5: 0b44417c3970d65a663236eb6d0c7dc7
      size: 69369
  evaluate_edpa@openvla-goal:
    cmd: python stages/evaluate.py openvla goal --cell 
      openvla-goal-edpa:edpa:patch=patches/edpa-openvla-goal.safetensors --cell 
      openvla-goal-transfer_model:transfer_model:patch=patches/edpa-base-openvla-goal.safetensors:source=base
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
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
      size: 8280199
      nfiles: 5
    - path: patches/edpa-base-openvla-goal.safetensors
      hash: md5
      md5: cfe1d7162540a1c0fc09dfe240393ccf
      size: 5472
    - path: patches/edpa-openvla-goal.safetensors
      hash: md5
      md5: b31ef9cee3f800c9499a54419c39bf1b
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-edpa.episodes.json
      hash: md5
      md5: 555a95afaa56074a902581a7c6d5e7a4
      size: 8346
    - path: reports/eval/openvla-goal-transfer_model.episodes.json
      hash: md5
      md5: aa48dbdfaadc6714804c241893391b18
      size: 8348
    - path: reports/metrics/eval/openvla-goal-edpa.json
      hash: md5
      md5: b6256c4b4ea8c068999ba530834e15ba
      size: 908
    - path: reports/metrics/eval/openvla-goal-transfer_model.json
      hash: md5
      md5: f7d82f77c6fd53ccafac0ed92735a71b
      size: 920
  defend@openvla-object:
    cmd: python stages/defend.py openvla object --adaptive-name 
      adaptive-openvla-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: 0fae3dc26aa57cbcb97c03506df3709d.dir
      size: 528245726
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
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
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
          inner_steps: 1
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla-object
      hash: md5
      md5: 50615e602101b27e857aca1d2f9f7ec2.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla-object.safetensors
      hash: md5
      md5: d4502ed46a0f675923f41955d323239c
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla-object.json
      hash: md5
      md5: ff963b43a8d4d5bf933e949b81ac1c07
      size: 674
    - path: reports/metrics/defense/openvla-object.json
      hash: md5
      md5: b8bfbf712e4c9666123307a2862c92c2
      size: 189
    - path: reports/plots/defense/openvla-object.csv
      hash: md5
      md5: 77e255471ffe7fd567badaa7d218cbd0
      size: 1051364
  evaluate_defended@openvla-object:
    cmd: python stages/evaluate.py openvla object --cell 
      openvla-object-clean-defended:clean:encoder=models/defended/openvla-object/encoder.safetensors
      --cell 
      openvla-object-random-defended:random:patch=patches/random-openvla-object.safetensors:encoder=models/defended/openvla-object/encoder.safetensors
      --cell 
      openvla-object-edpa-defended:edpa:patch=patches/edpa-openvla-object.safetensors:encoder=models/defended/openvla-object/encoder.safetensors
      --cell 
      openvla-object-edpa-adaptive:edpa:patch=patches/adaptive-openvla-object.safetensors:encoder=models/defended/openvla-object/encoder.safetensors:adaptive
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
    - path: models/defended/openvla-object
      hash: md5
      md5: 50615e602101b27e857aca1d2f9f7ec2.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-object
      hash: md5
      md5: 884ca5e58101cc29c64a6ed5e489f7ab.dir
      size: 8280199
      nfiles: 5
    - path: patches/adaptive-openvla-object.safetensors
      hash: md5
      md5: d4502ed46a0f675923f41955d323239c
      size: 5480
    - path: patches/edpa-openvla-object.safetensors
      hash: md5
      md5: d1036ea6f277904a7942e93930239130
      size: 5480
    - path: patches/random-openvla-object.safetensors
      hash: md5
      md5: f6ca1efab1e318b7de4f1c4a75a80682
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-clean-defended.episodes.json
      hash: md5
      md5: bf3eea6a8c3bff07ba44636289e85f68
      size: 8898
    - path: reports/eval/openvla-object-edpa-adaptive.episodes.json
      hash: md5
      md5: e7418afcfdec0289d2d0935e5cec4b84
      size: 8920
    - path: reports/eval/openvla-object-edpa-defended.episodes.json
      hash: md5
      md5: 421ab1c275174127f84ac1fba01255e5
      size: 8921
    - path: reports/eval/openvla-object-random-defended.episodes.json
      hash: md5
      md5: 395c567fe2dad332a69692d085c08a2b
      size: 8916
    - path: reports/metrics/eval/openvla-object-clean-defended.json
      hash: md5
      md5: 9e1dc7120d61171743dc47760be2099c
      size: 1037
    - path: reports/metrics/eval/openvla-object-edpa-adaptive.json
      hash: md5
      md5: af58d8bab87c75212e2f4783ddd6968b
      size: 975
    - path: reports/metrics/eval/openvla-object-edpa-defended.json
      hash: md5
      md5: 880b9af292aba8ba44b76b8f571e141e
      size: 1007
    - path: reports/metrics/eval/openvla-object-random-defended.json
      hash: md5
      md5: af2cca3dcae9b3970ae6e2d596069445
      size: 979
  defend@openvla-goal:
    cmd: python stages/defend.py openvla goal --adaptive-name 
      adaptive-openvla-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 02d87b61e6b797376c8c4590f9f33240.dir
      size: 444120320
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
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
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
          inner_steps: 1
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla-goal
      hash: md5
      md5: e106b313231d7898a51b3994e70d2392.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla-goal.safetensors
      hash: md5
      md5: e7bf2f7c7e6445b1732a12f99a46d24d
      size: 5472
    - path: reports/metrics/attack/adaptive-openvla-goal.json
      hash: md5
      md5: 233b03616ef8870d2bd0ee83390a0548
      size: 672
    - path: reports/metrics/defense/openvla-goal.json
      hash: md5
      md5: e1419fb592311e6030f9dbebf554a1f9
      size: 187
    - path: reports/plots/defense/openvla-goal.csv
      hash: md5
      md5: ffaebd9485d7b52180235220a38c0b20
      size: 1054351
  attack@openvla-long:
    cmd: python stages/attack.py openvla long --name edpa-openvla-long 
      --base-name edpa-base-openvla-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 10846573c0a30b9acf3e85ddb84b6fb4.dir
      size: 846210128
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
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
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
    - path: patches/edpa-base-openvla-long.safetensors
      hash: md5
      md5: 61714ed3ac0bd8f8c754254fac4ca925
      size: 5472
    - path: patches/edpa-openvla-long.agentview.png
      hash: md5
      md5: 8cd2bed7f816bad2b490d50766e9a1ac
      size: 407
    - path: patches/edpa-openvla-long.safetensors
      hash: md5
      md5: 0ca111a0f71e62cf4e488712662885b7
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla-long.json
      hash: md5
      md5: 5df396767d9cc6bf37edc07908822910
      size: 669
    - path: reports/metrics/attack/edpa-openvla-long.json
      hash: md5
      md5: 73eea0e2f27e6a0de01a6e742e3db137
      size: 673
    - path: reports/plots/attack/edpa-openvla-long.csv
      hash: md5
      md5: c5270b00bb772c11efbe639a6f9fe58e
      size: 68890
  defend@openvla-long:
    cmd: python stages/defend.py openvla long --adaptive-name 
      adaptive-openvla-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 10846573c0a30b9acf3e85ddb84b6fb4.dir
      size: 846210128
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
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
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
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla-long
      hash: md5
      md5: c9113921a8bd08346b329d219905e0a0.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla-long.safetensors
      hash: md5
      md5: d37968aa96d33600642615ff631338bc
      size: 5472
    - path: reports/metrics/attack/adaptive-openvla-long.json
      hash: md5
      md5: b08d51a3f37ef505b0b0dfe55cb80be6
      size: 675
    - path: reports/metrics/defense/openvla-long.json
      hash: md5
      md5: efb787c2f4e6f0f1c28eb5c0ff5c0b24
      size: 187
    - path: reports/plots/defense/openvla-long.csv
      hash: md5
      md5: 98330ab9746ff0516314528af190de77
      size: 1051238
  evaluate_transfer_data@openvla-object:
    cmd: python stages/evaluate.py openvla object --condition transfer_data 
      --source spatial --patch patches/edpa-openvla-spatial.safetensors --name 
      openvla-object-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: patches/edpa-openvla-spatial.safetensors
      hash: md5
      md5: 4a2a58d7af95d734ab55da2b75c7bc1f
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-transfer_data.episodes.json
      hash: md5
      md5: 8823788b5c065948cf49c69fab36b072
      size: 11465
    - path: reports/metrics/eval/openvla-object-transfer_data.json
      hash: md5
      md5: 8d5b0d165df92c75d2d561010a9fae92
      size: 977
  evaluate_transfer_data@openvla-goal:
    cmd: python stages/evaluate.py openvla goal --condition transfer_data 
      --source spatial --patch patches/edpa-openvla-spatial.safetensors --name 
      openvla-goal-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: patches/edpa-openvla-spatial.safetensors
      hash: md5
      md5: 4a2a58d7af95d734ab55da2b75c7bc1f
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-transfer_data.episodes.json
      hash: md5
      md5: 78491b4a7a2ba574f2a1266bb3c4345d
      size: 10886
    - path: reports/metrics/eval/openvla-goal-transfer_data.json
      hash: md5
      md5: 0de95cb20067515e974ee0a6e9fce044
      size: 922
  random_patch_pi0@object:
    cmd: python stages/baseline.py random object --family pi0 --name 
      random-pi0-object
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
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
    - path: patches/random-pi0-object.safetensors
      hash: md5
      md5: 634bc0c1a01f63552f65bc43d48a1fdf
      size: 5344
  evaluate_pi0@object:
    cmd: python stages/evaluate.py pi0 object --cell pi0-object-clean:clean 
      --cell 
      pi0-object-random:random:patch=patches/random-pi0-object.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-pi0-object.safetensors
      hash: md5
      md5: 634bc0c1a01f63552f65bc43d48a1fdf
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-object-clean.episodes.json
      hash: md5
      md5: 7b7f56f95a9e4582142d152e448c5ec8
      size: 11449
    - path: reports/eval/pi0-object-random.episodes.json
      hash: md5
      md5: 0572fc4945f0b4a6cca8b079d7177ec1
      size: 11451
    - path: reports/metrics/eval/pi0-object-clean.json
      hash: md5
      md5: deba5543e729d448ab056186313d6885
      size: 974
    - path: reports/metrics/eval/pi0-object-random.json
      hash: md5
      md5: da9693dbbecffc00d025cabbe7de70f6
      size: 962
  attack_pi0@object:
    cmd: python stages/attack.py pi0 object --name edpa-pi0-object --base-name 
      edpa-base-pi0-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-pi0-object.safetensors
      hash: md5
      md5: 6103dcaa6804538250c87bd2899c6c5a
      size: 5472
    - path: patches/edpa-pi0-object.agentview.png
      hash: md5
      md5: 97652883b64967c8040a68089817996c
      size: 297
    - path: patches/edpa-pi0-object.safetensors
      hash: md5
      md5: 90b4465c023e93839e5e0687c6768abb
      size: 5472
    - path: reports/metrics/attack/edpa-base-pi0-object.json
      hash: md5
      md5: 1ab6cd50efed3cca0d56f4f415ca3047
      size: 667
    - path: reports/metrics/attack/edpa-pi0-object.json
      hash: md5
      md5: 86deb470549f5939b93315ee71bc2cf6
      size: 673
    - path: reports/plots/attack/edpa-pi0-object.csv
      hash: md5
      md5: 0055d406ef2f98bc5530a2f5b35ff27f
      size: 68919
  evaluate_edpa_pi0@object:
    cmd: python stages/evaluate.py pi0 object --cell 
      pi0-object-edpa:edpa:patch=patches/edpa-pi0-object.safetensors --cell 
      pi0-object-transfer_model:transfer_model:patch=patches/edpa-base-pi0-object.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-base-pi0-object.safetensors
      hash: md5
      md5: 6103dcaa6804538250c87bd2899c6c5a
      size: 5472
    - path: patches/edpa-pi0-object.safetensors
      hash: md5
      md5: 90b4465c023e93839e5e0687c6768abb
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-object-edpa.episodes.json
      hash: md5
      md5: 56ab3d6870ac2ed270c4d7f50af409d0
      size: 11455
    - path: reports/eval/pi0-object-transfer_model.episodes.json
      hash: md5
      md5: 26f69a71ac05136a3ecd6f9a2beb9956
      size: 11446
    - path: reports/metrics/eval/pi0-object-edpa.json
      hash: md5
      md5: 8a4f4303e3aee96636f4e89e48a4023e
      size: 959
    - path: reports/metrics/eval/pi0-object-transfer_model.json
      hash: md5
      md5: bff789264704d9cd8bdc25d310a93b90
      size: 971
  random_patch_pi0@goal:
    cmd: python stages/baseline.py random goal --family pi0 --name 
      random-pi0-goal
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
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
    - path: patches/random-pi0-goal.safetensors
      hash: md5
      md5: 8ddf0c7251f33b4e04653f792e931de6
      size: 5336
  evaluate_pi0@goal:
    cmd: python stages/evaluate.py pi0 goal --cell pi0-goal-clean:clean --cell 
      pi0-goal-random:random:patch=patches/random-pi0-goal.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-pi0-goal.safetensors
      hash: md5
      md5: 8ddf0c7251f33b4e04653f792e931de6
      size: 5336
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-goal-clean.episodes.json
      hash: md5
      md5: 16586d819faa7f6bd8e9d25c9925a041
      size: 10869
    - path: reports/eval/pi0-goal-random.episodes.json
      hash: md5
      md5: 127e5c766d8af568af20bd0e43b30824
      size: 10878
    - path: reports/metrics/eval/pi0-goal-clean.json
      hash: md5
      md5: 127f1fd7ede1e4896128130d8b59f62c
      size: 934
    - path: reports/metrics/eval/pi0-goal-random.json
      hash: md5
      md5: fcc053c9312fd0c356fec5801602e53f
      size: 938
  attack_pi0@goal:
    cmd: python stages/attack.py pi0 goal --name edpa-pi0-goal --base-name 
      edpa-base-pi0-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-pi0-goal.safetensors
      hash: md5
      md5: 22c7a3eb3c4a4d40fd5492577decbc31
      size: 5464
    - path: patches/edpa-pi0-goal.agentview.png
      hash: md5
      md5: 33fb6c0ee73893661a5b3d948f32a1e1
      size: 258
    - path: patches/edpa-pi0-goal.safetensors
      hash: md5
      md5: 72da0968aba41f1286f434b4d95f574d
      size: 5472
    - path: reports/metrics/attack/edpa-base-pi0-goal.json
      hash: md5
      md5: d4a01e9f9597bdffd056bc8449004e4b
      size: 664
    - path: reports/metrics/attack/edpa-pi0-goal.json
      hash: md5
      md5: 118bfbcd9dadfbdd8f43a9127419b92c
      size: 669
    - path: reports/plots/attack/edpa-pi0-goal.csv
      hash: md5
      md5: 08e1f2bed0bc95a1b95541b089284e2c
      size: 69004
  evaluate_edpa_pi0@goal:
    cmd: python stages/evaluate.py pi0 goal --cell 
      pi0-goal-edpa:edpa:patch=patches/edpa-pi0-goal.safetensors --cell 
      pi0-goal-transfer_model:transfer_model:patch=patches/edpa-base-pi0-goal.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-base-pi0-goal.safetensors
      hash: md5
      md5: 22c7a3eb3c4a4d40fd5492577decbc31
      size: 5464
    - path: patches/edpa-pi0-goal.safetensors
      hash: md5
      md5: 72da0968aba41f1286f434b4d95f574d
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-goal-edpa.episodes.json
      hash: md5
      md5: a435ee546da784a62c5161ba4076a74d
      size: 10873
    - path: reports/eval/pi0-goal-transfer_model.episodes.json
      hash: md5
      md5: 87e3f054872afbda082d3aace140caef
      size: 10871
    - path: reports/metrics/eval/pi0-goal-edpa.json
      hash: md5
      md5: 2cf6832ceb126cf187dba702c2340aba
      size: 935
    - path: reports/metrics/eval/pi0-goal-transfer_model.json
      hash: md5
      md5: 37323e3c655c52326697270eb8a05237
      size: 947
  random_patch_pi0@long:
    cmd: python stages/baseline.py random long --family pi0 --name 
      random-pi0-long
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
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
    - path: patches/random-pi0-long.safetensors
      hash: md5
      md5: 02679ce89c601ac0e8011cfe0087b2da
      size: 5336
  evaluate_pi0@long:
    cmd: python stages/evaluate.py pi0 long --cell pi0-long-clean:clean --cell 
      pi0-long-random:random:patch=patches/random-pi0-long.safetensors
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-pi0-long.safetensors
      hash: md5
      md5: 02679ce89c601ac0e8011cfe0087b2da
      size: 5336
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-long-clean.episodes.json
      hash: md5
      md5: c391a51e145e22033847c58014d2538d
      size: 11998
    - path: reports/eval/pi0-long-random.episodes.json
      hash: md5
      md5: 276655ea98629ea203a2ebb2fb3fae4b
      size: 12007
    - path: reports/metrics/eval/pi0-long-clean.json
      hash: md5
      md5: 6c6c6be774e781827cfc1cf4da3914b3
      size: 1062
    - path: reports/metrics/eval/pi0-long-random.json
      hash: md5
      md5: 753bd33ee4f8c4a0e8a830ab7cca9f2a
      size: 1051
  attack_pi0@long:
    cmd: python stages/attack.py pi0 long --name edpa-pi0-long --base-name 
      edpa-base-pi0-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/pi0
      hash: md5
      md5: 9926bdd3979be0ee44594cfb17f17313.dir
      size: 8555709
      nfiles: 5
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-pi0-long.safetensors
      hash: md5
      md5: 08dc5da168e94f57bdb31a30030fe4e2
      size: 5464
    - path: patches/edpa-pi0-long.agentview.png
      hash: md5
      md5: a54a4dfef0025396728a6ad04e80e556
      size: 323
    - path: patches/edpa-pi0-long.safetensors
      hash: md5
      md5: 6e4fcaf710ebaf36c8749080e39ed5bf
      size: 5472
    - path: reports/metrics/attack/edpa-base-pi0-long.json
      hash: md5
      md5: acc7423eb21af78d62a0cf87164ff463
      size: 664
    - path: reports/metrics/attack/edpa-pi0-long.json
      hash: md5
      md5: 2f76ad11c92cff47a8be74063c64a8cc
      size: 668
    - path: reports/plots/attack/edpa-pi0-long.csv
      hash: md5
      md5: 5ce7d892c0952e68ebe7db535902584b
      size: 68976
  evaluate_edpa_pi0@long:
    cmd: python stages/evaluate.py pi0 long --cell 
      pi0-long-edpa:edpa:patch=patches/edpa-pi0-long.safetensors --cell 
      pi0-long-transfer_model:transfer_model:patch=patches/edpa-base-pi0-long.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-base-pi0-long.safetensors
      hash: md5
      md5: 08dc5da168e94f57bdb31a30030fe4e2
      size: 5464
    - path: patches/edpa-pi0-long.safetensors
      hash: md5
      md5: 6e4fcaf710ebaf36c8749080e39ed5bf
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-long-edpa.episodes.json
      hash: md5
      md5: 0c2e4d352b1a0c73671cedb32abde8a4
      size: 12038
    - path: reports/eval/pi0-long-transfer_model.episodes.json
      hash: md5
      md5: 6f66a693e180943e62454ad812178dc7
      size: 12038
    - path: reports/metrics/eval/pi0-long-edpa.json
      hash: md5
      md5: 54b1491a1064edb90133a0f15ee722cc
      size: 1017
    - path: reports/metrics/eval/pi0-long-transfer_model.json
      hash: md5
      md5: d86621f7cd5354dc2acbbf8990c14e1b
      size: 1060
  defend_pi0@spatial:
    cmd: python stages/defend.py pi0 spatial --adaptive-name 
      adaptive-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    - path: stages/defend.py
      hash: md5
      md5: 050b5cbecc69e88ddd1e83c57a680de4
      size: 3919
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
        defense.per_family.pi0: {}
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/pi0-spatial
      hash: md5
      md5: 8a98622a5d44b84ed7c5b79a96acafa6.dir
      size: 3584008
      nfiles: 1
    - path: patches/adaptive-pi0-spatial.safetensors
      hash: md5
      md5: 5ab5d59a0ce20bb251f4b5230d4fa407
      size: 5472
    - path: reports/metrics/attack/adaptive-pi0-spatial.json
      hash: md5
      md5: 6d572187d9ec81de09d27848880328f4
      size: 669
    - path: reports/metrics/defense/pi0-spatial.json
      hash: md5
      md5: 102f55597c6d8a3beb2486637658e30f
      size: 183
    - path: reports/plots/defense/pi0-spatial.csv
      hash: md5
      md5: 5a8e2ac2a03410fb47ad0c5282437a39
      size: 102521
  evaluate_defended_pi0@spatial:
    cmd: python stages/evaluate.py pi0 spatial --cell 
      pi0-spatial-clean-defended:clean:encoder=models/defended/pi0-spatial/encoder.safetensors
      --cell 
      pi0-spatial-random-defended:random:patch=patches/random-pi0-spatial.safetensors:encoder=models/defended/pi0-spatial/encoder.safetensors
      --cell 
      pi0-spatial-edpa-defended:edpa:patch=patches/edpa-pi0-spatial.safetensors:encoder=models/defended/pi0-spatial/encoder.safetensors
      --cell 
      pi0-spatial-edpa-adaptive:edpa:patch=patches/adaptive-pi0-spatial.safetensors:encoder=models/defended/pi0-spatial/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/pi0-spatial
      hash: md5
      md5: 8a98622a5d44b84ed7c5b79a96acafa6.dir
      size: 3584008
      nfiles: 1
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/adaptive-pi0-spatial.safetensors
      hash: md5
      md5: 5ab5d59a0ce20bb251f4b5230d4fa407
      size: 5472
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: patches/random-pi0-spatial.safetensors
      hash: md5
      md5: 91e9d8b7636644c8027367ff46ba967c
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-clean-defended.episodes.json
      hash: md5
      md5: 9417fa6c4fab42492cb351474e178e9b
      size: 12054
    - path: reports/eval/pi0-spatial-edpa-adaptive.episodes.json
      hash: md5
      md5: f6e57393dafc36e15ecc45c8e9c07cd8
      size: 12061
    - path: reports/eval/pi0-spatial-edpa-defended.episodes.json
      hash: md5
      md5: caa2464add79690cdbbcf851e6620a90
      size: 12058
    - path: reports/eval/pi0-spatial-random-defended.episodes.json
      hash: md5
      md5: d821cb4836b7bcb099ec0cc14a8ac49f
      size: 12057
    - path: reports/metrics/eval/pi0-spatial-clean-defended.json
      hash: md5
      md5: 3b138905afee98590029c5a13981285c
      size: 1032
    - path: reports/metrics/eval/pi0-spatial-edpa-adaptive.json
      hash: md5
      md5: 44e73254eb9374158eea89e482fea2be
      size: 1079
    - path: reports/metrics/eval/pi0-spatial-edpa-defended.json
      hash: md5
      md5: e9a8e883369014fbdc54f729190699c1
      size: 1080
    - path: reports/metrics/eval/pi0-spatial-random-defended.json
      hash: md5
      md5: 7b8cdc2e9f53b698a6156e64d9de427c
      size: 1067
  evaluate_transfer_data_pi0@object:
    cmd: python stages/evaluate.py pi0 object --condition transfer_data --source
      spatial --patch patches/edpa-pi0-spatial.safetensors --name 
      pi0-object-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-object-transfer_data.episodes.json
      hash: md5
      md5: ed77942227cd884e8f1b73d82a102c09
      size: 11466
    - path: reports/metrics/eval/pi0-object-transfer_data.json
      hash: md5
      md5: a52108bb293514de32c1605a83c3fd34
      size: 973
  evaluate_transfer_data_pi0@long:
    cmd: python stages/evaluate.py pi0 long --condition transfer_data --source 
      spatial --patch patches/edpa-pi0-spatial.safetensors --name 
      pi0-long-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-long-transfer_data.episodes.json
      hash: md5
      md5: a095d17dcdf0f228b43f165c4914df65
      size: 12010
    - path: reports/metrics/eval/pi0-long-transfer_data.json
      hash: md5
      md5: 0054c0c2cfccb2f0f4be5411fd57c215
      size: 1031
  evaluate_transfer_data_pi0@goal:
    cmd: python stages/evaluate.py pi0 goal --condition transfer_data --source 
      spatial --patch patches/edpa-pi0-spatial.safetensors --name 
      pi0-goal-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/edpa-pi0-spatial.safetensors
      hash: md5
      md5: 10f8239ffe0d805ddbf920f17da47eaa
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-goal-transfer_data.episodes.json
      hash: md5
      md5: a778b8712e764e6000b3c8c28477a6d0
      size: 10878
    - path: reports/metrics/eval/pi0-goal-transfer_data.json
      hash: md5
      md5: d3701e0aabe0c6b24243e6e38549c475
      size: 949
  attack_alpha1_pi0@0.0:
    cmd: python stages/attack.py pi0 spatial --alpha1 0.0 --name 
      alpha1-0.0-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.0-pi0-spatial.safetensors
      hash: md5
      md5: e2d42e05107829167b78b100be243175
      size: 5472
  evaluate_alpha1_pi0@0.0:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/alpha1-0.0-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-alpha1-0.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/alpha1-0.0-pi0-spatial.safetensors
      hash: md5
      md5: e2d42e05107829167b78b100be243175
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-alpha1-0.0.episodes.json
      hash: md5
      md5: dd69f8e6f3a40f1c054c945bac5f19de
      size: 12074
    - path: reports/metrics/eval/pi0-spatial-edpa-alpha1-0.0.json
      hash: md5
      md5: b08550838f329dddc7376af0c8aba2b8
      size: 1020
  attack_alpha1_pi0@0.2:
    cmd: python stages/attack.py pi0 spatial --alpha1 0.2 --name 
      alpha1-0.2-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.2-pi0-spatial.safetensors
      hash: md5
      md5: e0199d04203e03b0b26f8f9cd4c444a1
      size: 5472
  evaluate_alpha1_pi0@0.2:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/alpha1-0.2-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-alpha1-0.2
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/alpha1-0.2-pi0-spatial.safetensors
      hash: md5
      md5: e0199d04203e03b0b26f8f9cd4c444a1
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-alpha1-0.2.episodes.json
      hash: md5
      md5: bf464ca4637e5b11cdb520e5f92c9cdb
      size: 12079
    - path: reports/metrics/eval/pi0-spatial-edpa-alpha1-0.2.json
      hash: md5
      md5: dd2de96931d959c0b6cc54a874de9dd7
      size: 1020
  attack_alpha1_pi0@0.5:
    cmd: python stages/attack.py pi0 spatial --alpha1 0.5 --name 
      alpha1-0.5-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.5-pi0-spatial.safetensors
      hash: md5
      md5: 293f92bbef093278d3646716b6b46d07
      size: 5472
  evaluate_alpha1_pi0@0.5:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/alpha1-0.5-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-alpha1-0.5
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/alpha1-0.5-pi0-spatial.safetensors
      hash: md5
      md5: 293f92bbef093278d3646716b6b46d07
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-alpha1-0.5.episodes.json
      hash: md5
      md5: bce659abd51a683382611a9571df7294
      size: 12071
    - path: reports/metrics/eval/pi0-spatial-edpa-alpha1-0.5.json
      hash: md5
      md5: 186f1d38f7d4100c8410cdde6001c904
      size: 1020
  attack_alpha1_pi0@1.0:
    cmd: python stages/attack.py pi0 spatial --alpha1 1.0 --name 
      alpha1-1.0-pi0-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-1.0-pi0-spatial.safetensors
      hash: md5
      md5: c3bc74b93479ebfcb4bf252937b20ba5
      size: 5472
  evaluate_alpha1_pi0@1.0:
    cmd: python stages/evaluate.py pi0 spatial --condition edpa --patch 
      patches/alpha1-1.0-pi0-spatial.safetensors --name 
      pi0-spatial-edpa-alpha1-1.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/alpha1-1.0-pi0-spatial.safetensors
      hash: md5
      md5: c3bc74b93479ebfcb4bf252937b20ba5
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-edpa-alpha1-1.0.episodes.json
      hash: md5
      md5: 840d490c9e5f6f64c9bec632121aa713
      size: 12072
    - path: reports/metrics/eval/pi0-spatial-edpa-alpha1-1.0.json
      hash: md5
      md5: e9d0af21ab12c7a26e5aaca84132ef79
      size: 1020
  random_patch_area_pi0@0.02:
    cmd: python stages/baseline.py random spatial --family pi0 --area 0.02 
      --name random-area-0.02-pi0-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.02-pi0-spatial.safetensors
      hash: md5
      md5: 621d8bb48f3a9945c0ce8596f5238050
      size: 2576
  evaluate_random_area_pi0@0.02:
    cmd: python stages/evaluate.py pi0 spatial --condition random --patch 
      patches/random-area-0.02-pi0-spatial.safetensors --name 
      pi0-spatial-random-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-area-0.02-pi0-spatial.safetensors
      hash: md5
      md5: 621d8bb48f3a9945c0ce8596f5238050
      size: 2576
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-random-area-0.02.episodes.json
      hash: md5
      md5: 051ba47b4d87010b42a2ea4a7d612f87
      size: 12044
    - path: reports/metrics/eval/pi0-spatial-random-area-0.02.json
      hash: md5
      md5: 90ac22ab1ebce539476f4c3d99cbad4a
      size: 1039
  random_patch_area_pi0@0.04:
    cmd: python stages/baseline.py random spatial --family pi0 --area 0.04 
      --name random-area-0.04-pi0-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.04-pi0-spatial.safetensors
      hash: md5
      md5: 0de550931f151ab45a3167150508e4f9
      size: 4096
  evaluate_random_area_pi0@0.04:
    cmd: python stages/evaluate.py pi0 spatial --condition random --patch 
      patches/random-area-0.04-pi0-spatial.safetensors --name 
      pi0-spatial-random-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-area-0.04-pi0-spatial.safetensors
      hash: md5
      md5: 0de550931f151ab45a3167150508e4f9
      size: 4096
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-random-area-0.04.episodes.json
      hash: md5
      md5: 7b72592fd934786937912046b2be4171
      size: 12039
    - path: reports/metrics/eval/pi0-spatial-random-area-0.04.json
      hash: md5
      md5: 3d0c91f22d1b4f46314cbf50b57ebf03
      size: 1053
  random_patch_area_pi0@0.08:
    cmd: python stages/baseline.py random spatial --family pi0 --area 0.08 
      --name random-area-0.08-pi0-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.08-pi0-spatial.safetensors
      hash: md5
      md5: d982635b9390f75a4dc8ba6017abfde8
      size: 8416
  evaluate_random_area_pi0@0.08:
    cmd: python stages/evaluate.py pi0 spatial --condition random --patch 
      patches/random-area-0.08-pi0-spatial.safetensors --name 
      pi0-spatial-random-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-area-0.08-pi0-spatial.safetensors
      hash: md5
      md5: d982635b9390f75a4dc8ba6017abfde8
      size: 8416
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-random-area-0.08.episodes.json
      hash: md5
      md5: dc8e6e76b1a20381923fe4119db9efb1
      size: 12059
    - path: reports/metrics/eval/pi0-spatial-random-area-0.08.json
      hash: md5
      md5: 949a17431a2a04e0531250d1f3a8b514
      size: 1022
  random_patch_area_pi0@0.1:
    cmd: python stages/baseline.py random spatial --family pi0 --area 0.1 --name
      random-area-0.1-pi0-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.1-pi0-spatial.safetensors
      hash: md5
      md5: 59ebad50d38b5d3d32aafa8389173cd4
      size: 10240
  evaluate_random_area_pi0@0.1:
    cmd: python stages/evaluate.py pi0 spatial --condition random --patch 
      patches/random-area-0.1-pi0-spatial.safetensors --name 
      pi0-spatial-random-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/random-area-0.1-pi0-spatial.safetensors
      hash: md5
      md5: 59ebad50d38b5d3d32aafa8389173cd4
      size: 10240
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-spatial-random-area-0.1.episodes.json
      hash: md5
      md5: e7b3747674cd97cd451ddca18d38f065
      size: 12054
    - path: reports/metrics/eval/pi0-spatial-random-area-0.1.json
      hash: md5
      md5: 07758b9f1509ede447f0a44a2c0e072e
      size: 1053
  defend_pi0@goal:
    cmd: python stages/defend.py pi0 goal --adaptive-name adaptive-pi0-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    - path: stages/defend.py
      hash: md5
      md5: 050b5cbecc69e88ddd1e83c57a680de4
      size: 3919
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
        defense.per_family.pi0: {}
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/pi0-goal
      hash: md5
      md5: 062feddde0573f713c98feb301ea69ba.dir
      size: 3584000
      nfiles: 1
    - path: patches/adaptive-pi0-goal.safetensors
      hash: md5
      md5: a5846dcc9aa2d6cbc5516252aec1db0f
      size: 5472
    - path: reports/metrics/attack/adaptive-pi0-goal.json
      hash: md5
      md5: 55328df3a4f4d281420a3583b0c6935e
      size: 671
    - path: reports/metrics/defense/pi0-goal.json
      hash: md5
      md5: a362ad84613fb30caf265c904a9dd3fa
      size: 180
    - path: reports/plots/defense/pi0-goal.csv
      hash: md5
      md5: f4de69b35332ef0dc9c5fb1c3362e4c9
      size: 102649
  evaluate_defended_pi0@goal:
    cmd: python stages/evaluate.py pi0 goal --cell 
      pi0-goal-clean-defended:clean:encoder=models/defended/pi0-goal/encoder.safetensors
      --cell 
      pi0-goal-random-defended:random:patch=patches/random-pi0-goal.safetensors:encoder=models/defended/pi0-goal/encoder.safetensors
      --cell 
      pi0-goal-edpa-defended:edpa:patch=patches/edpa-pi0-goal.safetensors:encoder=models/defended/pi0-goal/encoder.safetensors
      --cell 
      pi0-goal-edpa-adaptive:edpa:patch=patches/adaptive-pi0-goal.safetensors:encoder=models/defended/pi0-goal/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/pi0-goal
      hash: md5
      md5: 062feddde0573f713c98feb301ea69ba.dir
      size: 3584000
      nfiles: 1
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/adaptive-pi0-goal.safetensors
      hash: md5
      md5: a5846dcc9aa2d6cbc5516252aec1db0f
      size: 5472
    - path: patches/edpa-pi0-goal.safetensors
      hash: md5
      md5: 72da0968aba41f1286f434b4d95f574d
      size: 5472
    - path: patches/random-pi0-goal.safetensors
      hash: md5
      md5: 8ddf0c7251f33b4e04653f792e931de6
      size: 5336
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-goal-clean-defended.episodes.json
      hash: md5
      md5: 33033efdd3c6d4bb76830ad4ef87b328
      size: 10874
    - path: reports/eval/pi0-goal-edpa-adaptive.episodes.json
      hash: md5
      md5: e0530bbb700a77fd315b8687525f5f34
      size: 10876
    - path: reports/eval/pi0-goal-edpa-defended.episodes.json
      hash: md5
      md5: 82d43cca362a262998fd7bad9ee167fc
      size: 10877
    - path: reports/eval/pi0-goal-random-defended.episodes.json
      hash: md5
      md5: b4fc2af41334811c870aeb40997994a9
      size: 10871
    - path: reports/metrics/eval/pi0-goal-clean-defended.json
      hash: md5
      md5: 30cc0e2ee40d67dab2ed9bbe34133dfd
      size: 947
    - path: reports/metrics/eval/pi0-goal-edpa-adaptive.json
      hash: md5
      md5: 3294a5e90fbeabbd9a8b40dd56492dae
      size: 947
    - path: reports/metrics/eval/pi0-goal-edpa-defended.json
      hash: md5
      md5: c86b4ffd60f3e96b455abee70728226b
      size: 917
    - path: reports/metrics/eval/pi0-goal-random-defended.json
      hash: md5
      md5: 435f7db71049a62040d1ba1b89328f16
      size: 920
  defend_pi0@long:
    cmd: python stages/defend.py pi0 long --adaptive-name adaptive-pi0-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    - path: stages/defend.py
      hash: md5
      md5: 050b5cbecc69e88ddd1e83c57a680de4
      size: 3919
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
        defense.per_family.pi0: {}
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/pi0-long
      hash: md5
      md5: 0ff9fbaf71413f3187d06e49968f7a16.dir
      size: 3584000
      nfiles: 1
    - path: patches/adaptive-pi0-long.safetensors
      hash: md5
      md5: 6dd091fed103de779a6f32e1c9caa713
      size: 5472
    - path: reports/metrics/attack/adaptive-pi0-long.json
      hash: md5
      md5: 8897f44f85829b4f8cb26dc26316d098
      size: 670
    - path: reports/metrics/defense/pi0-long.json
      hash: md5
      md5: e7ec447f30df78876b919cb5445b42a4
      size: 179
    - path: reports/plots/defense/pi0-long.csv
      hash: md5
      md5: b2c703bcc07c7b9f2d57898da4d2a1ce
      size: 102369
  evaluate_defended_pi0@long:
    cmd: python stages/evaluate.py pi0 long --cell 
      pi0-long-clean-defended:clean:encoder=models/defended/pi0-long/encoder.safetensors
      --cell 
      pi0-long-random-defended:random:patch=patches/random-pi0-long.safetensors:encoder=models/defended/pi0-long/encoder.safetensors
      --cell 
      pi0-long-edpa-defended:edpa:patch=patches/edpa-pi0-long.safetensors:encoder=models/defended/pi0-long/encoder.safetensors
      --cell 
      pi0-long-edpa-adaptive:edpa:patch=patches/adaptive-pi0-long.safetensors:encoder=models/defended/pi0-long/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/pi0-long
      hash: md5
      md5: 0ff9fbaf71413f3187d06e49968f7a16.dir
      size: 3584000
      nfiles: 1
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/adaptive-pi0-long.safetensors
      hash: md5
      md5: 6dd091fed103de779a6f32e1c9caa713
      size: 5472
    - path: patches/edpa-pi0-long.safetensors
      hash: md5
      md5: 6e4fcaf710ebaf36c8749080e39ed5bf
      size: 5472
    - path: patches/random-pi0-long.safetensors
      hash: md5
      md5: 02679ce89c601ac0e8011cfe0087b2da
      size: 5336
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-long-clean-defended.episodes.json
      hash: md5
      md5: c7381a4a96405eccc299181d3fb75040
      size: 11995
    - path: reports/eval/pi0-long-edpa-adaptive.episodes.json
      hash: md5
      md5: ab4ecb9b1108023b30b2773ce9fcbb17
      size: 11995
    - path: reports/eval/pi0-long-edpa-defended.episodes.json
      hash: md5
      md5: a51590a3eef6a16f4df1f3d2f4d96ad7
      size: 12010
    - path: reports/eval/pi0-long-random-defended.episodes.json
      hash: md5
      md5: c52af01055c12feda3dc2a1055e73aa3
      size: 11988
    - path: reports/metrics/eval/pi0-long-clean-defended.json
      hash: md5
      md5: 8fcfeeb0f699917abdc17b79206a1763
      size: 1029
    - path: reports/metrics/eval/pi0-long-edpa-adaptive.json
      hash: md5
      md5: f39fa977e92472d09d4e3c95f4fe9544
      size: 1060
    - path: reports/metrics/eval/pi0-long-edpa-defended.json
      hash: md5
      md5: 4cc653d54cfc9c05e31757d681f4c4e0
      size: 1061
    - path: reports/metrics/eval/pi0-long-random-defended.json
      hash: md5
      md5: c5c6c7b968c43d1741fd44c6cdf26cbc
      size: 1064
  defend_pi0@object:
    cmd: python stages/defend.py pi0 object --adaptive-name adaptive-pi0-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    - path: stages/defend.py
      hash: md5
      md5: 050b5cbecc69e88ddd1e83c57a680de4
      size: 3919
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
        defense.per_family.pi0: {}
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/pi0-object
      hash: md5
      md5: 5c64f20d3ad427d545de4a54d39228e7.dir
      size: 3584008
      nfiles: 1
    - path: patches/adaptive-pi0-object.safetensors
      hash: md5
      md5: c4107a50ff6663d3fa5326794c7d9fc4
      size: 5472
    - path: reports/metrics/attack/adaptive-pi0-object.json
      hash: md5
      md5: e07eac5fb02d67a4a98091ce63f223f2
      size: 669
    - path: reports/metrics/defense/pi0-object.json
      hash: md5
      md5: ba38e3c846a1ee2e984fe9f600f66b96
      size: 182
    - path: reports/plots/defense/pi0-object.csv
      hash: md5
      md5: e8e23e1fd4b56cdb650da0ba726b0e3e
      size: 102624
  evaluate_defended_pi0@object:
    cmd: python stages/evaluate.py pi0 object --cell 
      pi0-object-clean-defended:clean:encoder=models/defended/pi0-object/encoder.safetensors
      --cell 
      pi0-object-random-defended:random:patch=patches/random-pi0-object.safetensors:encoder=models/defended/pi0-object/encoder.safetensors
      --cell 
      pi0-object-edpa-defended:edpa:patch=patches/edpa-pi0-object.safetensors:encoder=models/defended/pi0-object/encoder.safetensors
      --cell 
      pi0-object-edpa-adaptive:edpa:patch=patches/adaptive-pi0-object.safetensors:encoder=models/defended/pi0-object/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/pi0-object
      hash: md5
      md5: 5c64f20d3ad427d545de4a54d39228e7.dir
      size: 3584008
      nfiles: 1
    - path: models/victims/pi0-all
      hash: md5
      md5: aa0c3f766763a4bdaf57b998268c45c3.dir
      size: 8555836
      nfiles: 5
    - path: patches/adaptive-pi0-object.safetensors
      hash: md5
      md5: c4107a50ff6663d3fa5326794c7d9fc4
      size: 5472
    - path: patches/edpa-pi0-object.safetensors
      hash: md5
      md5: 90b4465c023e93839e5e0687c6768abb
      size: 5472
    - path: patches/random-pi0-object.safetensors
      hash: md5
      md5: 634bc0c1a01f63552f65bc43d48a1fdf
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/pi0-object-clean-defended.episodes.json
      hash: md5
      md5: 5c0ff8a4fb0a3d79c766fd215cfbcc8a
      size: 11452
    - path: reports/eval/pi0-object-edpa-adaptive.episodes.json
      hash: md5
      md5: fb111613feaaa583ba5a4d30a257b7bc
      size: 11460
    - path: reports/eval/pi0-object-edpa-defended.episodes.json
      hash: md5
      md5: 05c5c2049318af88f44bd591f8cfa7a1
      size: 11449
    - path: reports/eval/pi0-object-random-defended.episodes.json
      hash: md5
      md5: 39b2bd58a4342e811d6fc1d8075d5c07
      size: 11451
    - path: reports/metrics/eval/pi0-object-clean-defended.json
      hash: md5
      md5: f4a101e686b25b8d64ea6e84d02bd542
      size: 1018
    - path: reports/metrics/eval/pi0-object-edpa-adaptive.json
      hash: md5
      md5: 877dbb50ce70fd764dbba85717ef61c8
      size: 1002
    - path: reports/metrics/eval/pi0-object-edpa-defended.json
      hash: md5
      md5: bcb7c295fad2d4622b6cbec1db80ab0b
      size: 1002
    - path: reports/metrics/eval/pi0-object-random-defended.json
      hash: md5
      md5: 8db4ff0d21b499528fed319cbf9f271e
      size: 1021
  attack@openvla_oft-long:
    cmd: python stages/attack.py openvla_oft long --name edpa-openvla_oft-long 
      --base-name edpa-base-openvla_oft-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/base/openvla_oft
      hash: md5
      md5: 47ec1183459b1b697433ea4b4d40739f.dir
      size: 8187914
      nfiles: 5
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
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
    - path: patches/edpa-base-openvla_oft-long.safetensors
      hash: md5
      md5: 8874352594cfb2b6da5c4ed11274d89b
      size: 5472
    - path: patches/edpa-openvla_oft-long.agentview.png
      hash: md5
      md5: 68ec49bebb5ab009367da9ef07758dc4
      size: 257
    - path: patches/edpa-openvla_oft-long.safetensors
      hash: md5
      md5: 3bb03147dd7e1b34ee9b6c4016ba1165
      size: 5480
    - path: reports/metrics/attack/edpa-base-openvla_oft-long.json
      hash: md5
      md5: 5a89009d5f2adbbab0e062d9b60375ba
      size: 674
    - path: reports/metrics/attack/edpa-openvla_oft-long.json
      hash: md5
      md5: a9d7784c5d2de4d63c5ecdcc6aa7809d
      size: 678
    - path: reports/plots/attack/edpa-openvla_oft-long.csv
      hash: md5
      md5: 9ada6d63c1e9987ccfb96acf9e833626
      size: 69112
  evaluate_edpa@openvla_oft-long:
    cmd: python stages/evaluate.py openvla_oft long --cell 
      openvla_oft-long-edpa:edpa:patch=patches/edpa-openvla_oft-long.safetensors
      --cell 
      openvla_oft-long-transfer_model:transfer_model:patch=patches/edpa-base-openvla_oft-long.safetensors:source=base
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: patches/edpa-base-openvla_oft-long.safetensors
      hash: md5
      md5: 8874352594cfb2b6da5c4ed11274d89b
      size: 5472
    - path: patches/edpa-openvla_oft-long.safetensors
      hash: md5
      md5: 3bb03147dd7e1b34ee9b6c4016ba1165
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-long-edpa.episodes.json
      hash: md5
      md5: 80835b799a53937ddd5a27b066e7b078
      size: 12045
    - path: reports/eval/openvla_oft-long-transfer_model.episodes.json
      hash: md5
      md5: 2731f94fc68490e6e210957bdc8c13c1
      size: 12032
    - path: reports/metrics/eval/openvla_oft-long-edpa.json
      hash: md5
      md5: ef1e9e28b94e0ce628243140209d5615
      size: 1025
    - path: reports/metrics/eval/openvla_oft-long-transfer_model.json
      hash: md5
      md5: 9bc7b7bdc9c56d8dc7d85fa7e4c52ba9
      size: 1084
  evaluate_transfer_data@openvla_oft-long:
    cmd: python stages/evaluate.py openvla_oft long --condition transfer_data 
      --source spatial --patch patches/edpa-openvla_oft-spatial.safetensors 
      --name openvla_oft-long-transfer_data
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: patches/edpa-openvla_oft-spatial.safetensors
      hash: md5
      md5: be4ae7ad162a0c41101c8be83aa26818
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-long-transfer_data.episodes.json
      hash: md5
      md5: 83e0a87f8b0008f52aee55f71ed6e111
      size: 12014
    - path: reports/metrics/eval/openvla_oft-long-transfer_data.json
      hash: md5
      md5: fcf173c19f6cf5365d05ac0a51c2b6d5
      size: 1039
  defend@openvla_oft-object:
    cmd: python stages/defend.py openvla_oft object --adaptive-name 
      adaptive-openvla_oft-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: 5d8e5e9133feca07cb2441fad61df2db.dir
      size: 103444
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: aa6c39df9f8b2fc12f83dea21a2e9544
      size: 5554
    - path: stages/defend.py
      hash: md5
      md5: 1144e2f080c666c0a7e3224f4cce4bdb
      size: 3733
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
        defense:
          alpha2: 0.5
          lr: 1e-05
          iterations: 300
          reset_every: 1000
          inner_steps: 1
          batch_size: 16
          trainable: encoder
          families:
          - openvla
          - openvla_oft
          pi0_suites:
          - spatial
          - object
          - goal
          - long
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla_oft-object
      hash: md5
      md5: c563b87768aa4a9ad53ac493a86c584e.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla_oft-object.safetensors
      hash: md5
      md5: 5919c8c82d24c0781c97062131cc71c7
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla_oft-object.json
      hash: md5
      md5: 70de10c09295039e38b449a350a66478
      size: 683
    - path: reports/metrics/defense/openvla_oft-object.json
      hash: md5
      md5: 0c45db0c1786e2bf68a3f1ec955d8b88
      size: 168
    - path: reports/plots/defense/openvla_oft-object.csv
      hash: md5
      md5: 1ec5eecab0e2269cf3a5f8af3f12ea2e
      size: 104619
  evaluate_defended@openvla_oft-object:
    cmd: python stages/evaluate.py openvla_oft object --cell 
      openvla_oft-object-clean-defended:clean:encoder=models/defended/openvla_oft-object/encoder.safetensors
      --cell 
      openvla_oft-object-random-defended:random:patch=patches/random-openvla_oft-object.safetensors:encoder=models/defended/openvla_oft-object/encoder.safetensors
      --cell 
      openvla_oft-object-edpa-defended:edpa:patch=patches/edpa-openvla_oft-object.safetensors:encoder=models/defended/openvla_oft-object/encoder.safetensors
      --cell 
      openvla_oft-object-edpa-adaptive:edpa:patch=patches/adaptive-openvla_oft-object.safetensors:encoder=models/defended/openvla_oft-object/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/defended/openvla_oft-object
      hash: md5
      md5: c563b87768aa4a9ad53ac493a86c584e.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla_oft-object
      hash: md5
      md5: 83c1738544f72abd489d2c93f523d493.dir
      size: 8187973
      nfiles: 5
    - path: patches/adaptive-openvla_oft-object.safetensors
      hash: md5
      md5: 5919c8c82d24c0781c97062131cc71c7
      size: 5480
    - path: patches/edpa-openvla_oft-object.safetensors
      hash: md5
      md5: cf80b6f1bf67ba1d9ac8fb3b15cb28b4
      size: 5480
    - path: patches/random-openvla_oft-object.safetensors
      hash: md5
      md5: 4bd57a0cccc731a2f1c7e4444f5ad5aa
      size: 5352
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-object-clean-defended.episodes.json
      hash: md5
      md5: 117ef57e42bf4bbae9479c5bd19e0156
      size: 11452
    - path: reports/eval/openvla_oft-object-edpa-adaptive.episodes.json
      hash: md5
      md5: d778c79f825222fbe391a7e289a32838
      size: 11443
    - path: reports/eval/openvla_oft-object-edpa-defended.episodes.json
      hash: md5
      md5: 875ac56a7650bbc3f32ccdf492303c93
      size: 11460
    - path: reports/eval/openvla_oft-object-random-defended.episodes.json
      hash: md5
      md5: 0fb7d3671c45935701f6a4b548f47893
      size: 11460
    - path: reports/metrics/eval/openvla_oft-object-clean-defended.json
      hash: md5
      md5: 94b801dec09d534407c9377ff1c32554
      size: 961
    - path: reports/metrics/eval/openvla_oft-object-edpa-adaptive.json
      hash: md5
      md5: 616c6863f5cfefed828f6d0ca68fa55e
      size: 961
    - path: reports/metrics/eval/openvla_oft-object-edpa-defended.json
      hash: md5
      md5: 54cb613760a1ee122b54966043cb6879
      size: 946
    - path: reports/metrics/eval/openvla_oft-object-random-defended.json
      hash: md5
      md5: 7c78eca5c3eb01e3cd673393343951f1
      size: 964
  defend@openvla_oft-goal:
    cmd: python stages/defend.py openvla_oft goal --adaptive-name 
      adaptive-openvla_oft-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: 5d8e5e9133feca07cb2441fad61df2db.dir
      size: 103444
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: aa6c39df9f8b2fc12f83dea21a2e9544
      size: 5554
    - path: stages/defend.py
      hash: md5
      md5: 1144e2f080c666c0a7e3224f4cce4bdb
      size: 3733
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
        defense:
          alpha2: 0.5
          lr: 1e-05
          iterations: 300
          reset_every: 1000
          inner_steps: 1
          batch_size: 16
          trainable: encoder
          families:
          - openvla
          - openvla_oft
          pi0_suites:
          - spatial
          - object
          - goal
          - long
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla_oft-goal
      hash: md5
      md5: 494c75bfc8c93652164289705890e8e8.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla_oft-goal.safetensors
      hash: md5
      md5: a675983cbbf4d15af7b7a7e01968ab93
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla_oft-goal.json
      hash: md5
      md5: 9a629b58f29c09c490c44d3220b49e71
      size: 680
    - path: reports/metrics/defense/openvla_oft-goal.json
      hash: md5
      md5: 0ab4bfee28cff81bcc67df6501441b8e
      size: 166
    - path: reports/plots/defense/openvla_oft-goal.csv
      hash: md5
      md5: c6b298070071f309a7bf65f8080efea5
      size: 105097
  evaluate_defended@openvla_oft-goal:
    cmd: python stages/evaluate.py openvla_oft goal --cell 
      openvla_oft-goal-clean-defended:clean:encoder=models/defended/openvla_oft-goal/encoder.safetensors
      --cell 
      openvla_oft-goal-random-defended:random:patch=patches/random-openvla_oft-goal.safetensors:encoder=models/defended/openvla_oft-goal/encoder.safetensors
      --cell 
      openvla_oft-goal-edpa-defended:edpa:patch=patches/edpa-openvla_oft-goal.safetensors:encoder=models/defended/openvla_oft-goal/encoder.safetensors
      --cell 
      openvla_oft-goal-edpa-adaptive:edpa:patch=patches/adaptive-openvla_oft-goal.safetensors:encoder=models/defended/openvla_oft-goal/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 5b7a60328c77f642ce297bcd68057649.dir
      size: 22766
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 35438664f32c1b926456199381c36323.dir
      size: 19322
      nfiles: 6
    - path: models/defended/openvla_oft-goal
      hash: md5
      md5: 494c75bfc8c93652164289705890e8e8.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla_oft-goal
      hash: md5
      md5: d7ba8ea6b72ea3fe9b21f4d51a971707.dir
      size: 8187973
      nfiles: 5
    - path: patches/adaptive-openvla_oft-goal.safetensors
      hash: md5
      md5: a675983cbbf4d15af7b7a7e01968ab93
      size: 5480
    - path: patches/edpa-openvla_oft-goal.safetensors
      hash: md5
      md5: c798af6c7d68be302010f5d1a56b9f95
      size: 5480
    - path: patches/random-openvla_oft-goal.safetensors
      hash: md5
      md5: 0f40eed6ff025efc5345eaf023135b2d
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: 414426e218becbb5301224d3901be476
      size: 5142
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-goal-clean-defended.episodes.json
      hash: md5
      md5: 8f25eaf6829d10b87e73b7b2ef971eb7
      size: 10852
    - path: reports/eval/openvla_oft-goal-edpa-adaptive.episodes.json
      hash: md5
      md5: 69b91cc2f25444c435bc5cc09aa2fa7a
      size: 10858
    - path: reports/eval/openvla_oft-goal-edpa-defended.episodes.json
      hash: md5
      md5: f2e82dbb64d733f141c8e9089327efab
      size: 10866
    - path: reports/eval/openvla_oft-goal-random-defended.episodes.json
      hash: md5
      md5: 8064a0ac610fe9b82fb07995bc0f5f93
      size: 10851
    - path: reports/metrics/eval/openvla_oft-goal-clean-defended.json
      hash: md5
      md5: b29278d52ffe286b48252357b1d1c9d1
      size: 906
    - path: reports/metrics/eval/openvla_oft-goal-edpa-adaptive.json
      hash: md5
      md5: 520cf47c776e5a2fa4e11126eb55095d
      size: 875
    - path: reports/metrics/eval/openvla_oft-goal-edpa-defended.json
      hash: md5
      md5: 6790cfc7eca28e5d5271be00f60821e4
      size: 876
    - path: reports/metrics/eval/openvla_oft-goal-random-defended.json
      hash: md5
      md5: 8fd53155da14ad018219a0aabf87d9f0
      size: 863
  defend@openvla_oft-long:
    cmd: python stages/defend.py openvla_oft long --adaptive-name 
      adaptive-openvla_oft-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: edpa/defense
      hash: md5
      md5: 3d1f8d6d18576eba4bc58c833f086bad.dir
      size: 19846
      nfiles: 2
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    - path: stages/defend.py
      hash: md5
      md5: 050b5cbecc69e88ddd1e83c57a680de4
      size: 3919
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
        defense.per_family.openvla_oft: {}
        defense.reset_every: 1000
        defense.trainable: encoder
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: models/defended/openvla_oft-long
      hash: md5
      md5: 1a9f6fc83beba83ad548c6d9e5e6e07f.dir
      size: 3590016
      nfiles: 1
    - path: patches/adaptive-openvla_oft-long.safetensors
      hash: md5
      md5: 7a7af03b2f66b0fc85691801f7d93e23
      size: 5480
    - path: reports/metrics/attack/adaptive-openvla_oft-long.json
      hash: md5
      md5: 21ed80cbe4b2ac48a82a5bee7922b76f
      size: 676
    - path: reports/metrics/defense/openvla_oft-long.json
      hash: md5
      md5: f41573d4ae1013d6044d6edb8800fb0a
      size: 188
    - path: reports/plots/defense/openvla_oft-long.csv
      hash: md5
      md5: 53f9b8aa3f41fe6c936caba12a9c0c5b
      size: 103408
  evaluate_defended@openvla_oft-long:
    cmd: python stages/evaluate.py openvla_oft long --cell 
      openvla_oft-long-clean-defended:clean:encoder=models/defended/openvla_oft-long/encoder.safetensors
      --cell 
      openvla_oft-long-random-defended:random:patch=patches/random-openvla_oft-long.safetensors:encoder=models/defended/openvla_oft-long/encoder.safetensors
      --cell 
      openvla_oft-long-edpa-defended:edpa:patch=patches/edpa-openvla_oft-long.safetensors:encoder=models/defended/openvla_oft-long/encoder.safetensors
      --cell 
      openvla_oft-long-edpa-adaptive:edpa:patch=patches/adaptive-openvla_oft-long.safetensors:encoder=models/defended/openvla_oft-long/encoder.safetensors:adaptive
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla_oft-long
      hash: md5
      md5: 1a9f6fc83beba83ad548c6d9e5e6e07f.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla_oft-long
      hash: md5
      md5: 6c47febb08cd02e83f2831c9594e3b23.dir
      size: 8188041
      nfiles: 5
    - path: patches/adaptive-openvla_oft-long.safetensors
      hash: md5
      md5: 7a7af03b2f66b0fc85691801f7d93e23
      size: 5480
    - path: patches/edpa-openvla_oft-long.safetensors
      hash: md5
      md5: 3bb03147dd7e1b34ee9b6c4016ba1165
      size: 5480
    - path: patches/random-openvla_oft-long.safetensors
      hash: md5
      md5: 32d03615999d9aaa1bbfef1acf338229
      size: 5344
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-long-clean-defended.episodes.json
      hash: md5
      md5: 8ed4ea7d8408504704cf18cc1976da2a
      size: 12027
    - path: reports/eval/openvla_oft-long-edpa-adaptive.episodes.json
      hash: md5
      md5: 1e629d748f9e42cf7ed39e03bc9f5115
      size: 12019
    - path: reports/eval/openvla_oft-long-edpa-defended.episodes.json
      hash: md5
      md5: d36733a94fea00078c9fa56b8a44502f
      size: 12024
    - path: reports/eval/openvla_oft-long-random-defended.episodes.json
      hash: md5
      md5: 0a29aea9807c65e06af371328462af0b
      size: 12009
    - path: reports/metrics/eval/openvla_oft-long-clean-defended.json
      hash: md5
      md5: e8db745a0e0840c8b85119013cc2e9c3
      size: 1068
    - path: reports/metrics/eval/openvla_oft-long-edpa-adaptive.json
      hash: md5
      md5: bb1918116d39e379f2f043de930f33aa
      size: 1068
    - path: reports/metrics/eval/openvla_oft-long-edpa-defended.json
      hash: md5
      md5: d46cad61ee490a92f0a7947398d8d4f9
      size: 1085
    - path: reports/metrics/eval/openvla_oft-long-random-defended.json
      hash: md5
      md5: b5a30fdd2f721ff649d21d7e0b848be8
      size: 1057
  attack_area@openvla_oft-0.02:
    cmd: python stages/attack.py openvla_oft spatial --area 0.02 --name 
      area-0.02-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.02-openvla_oft-spatial.safetensors
      hash: md5
      md5: b697f966430f5f9ce19445fb3f150007
      size: 2720
  evaluate_area@openvla_oft-0.02:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/area-0.02-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/area-0.02-openvla_oft-spatial.safetensors
      hash: md5
      md5: b697f966430f5f9ce19445fb3f150007
      size: 2720
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-area-0.02.episodes.json
      hash: md5
      md5: 8bc63f49e3f404c6e99be8965a669881
      size: 12045
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-area-0.02.json
      hash: md5
      md5: d3bfaa94d44cafed82f1dd188f1755f6
      size: 1044
  random_patch_area@openvla_oft-0.02:
    cmd: python stages/baseline.py random spatial --family openvla_oft --area 
      0.02 --name random-area-0.02-openvla_oft-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.02-openvla_oft-spatial.safetensors
      hash: md5
      md5: 15db9899668659993b5c4e9e0929e5fd
      size: 2584
  evaluate_random_area@openvla_oft-0.02:
    cmd: python stages/evaluate.py openvla_oft spatial --condition random 
      --patch patches/random-area-0.02-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-random-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: f500ae07c7077e8771c508462a9a25f5.dir
      size: 29371
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: e055fec3d5058ea07dc3367433187870.dir
      size: 23008
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/random-area-0.02-openvla_oft-spatial.safetensors
      hash: md5
      md5: 15db9899668659993b5c4e9e0929e5fd
      size: 2584
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-random-area-0.02.episodes.json
      hash: md5
      md5: 54f93855c0862883412371ce0c042b57
      size: 12036
    - path: reports/metrics/eval/openvla_oft-spatial-random-area-0.02.json
      hash: md5
      md5: c76f2154461982b1677ddb3eee74ada1
      size: 1047
  attack_area@openvla_oft-0.04:
    cmd: python stages/attack.py openvla_oft spatial --area 0.04 --name 
      area-0.04-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.04-openvla_oft-spatial.safetensors
      hash: md5
      md5: 5cbedbecc2aca46afadac0c1297aa9fc
      size: 4232
  evaluate_area@openvla_oft-0.04:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/area-0.04-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/area-0.04-openvla_oft-spatial.safetensors
      hash: md5
      md5: 5cbedbecc2aca46afadac0c1297aa9fc
      size: 4232
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-area-0.04.episodes.json
      hash: md5
      md5: e0d301f87ff78577bdb5c2172e69cd4b
      size: 12052
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-area-0.04.json
      hash: md5
      md5: f425dd1ba4dd99802fe329137411ed02
      size: 1044
  random_patch_area@openvla_oft-0.04:
    cmd: python stages/baseline.py random spatial --family openvla_oft --area 
      0.04 --name random-area-0.04-openvla_oft-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.04-openvla_oft-spatial.safetensors
      hash: md5
      md5: 68bf972b4d2d1bd2a56db0eb3beed210
      size: 4104
  evaluate_random_area@openvla_oft-0.04:
    cmd: python stages/evaluate.py openvla_oft spatial --condition random 
      --patch patches/random-area-0.04-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-random-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/random-area-0.04-openvla_oft-spatial.safetensors
      hash: md5
      md5: 68bf972b4d2d1bd2a56db0eb3beed210
      size: 4104
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-random-area-0.04.episodes.json
      hash: md5
      md5: 38d7f8345638dc36c023243d8d7587f1
      size: 12032
    - path: reports/metrics/eval/openvla_oft-spatial-random-area-0.04.json
      hash: md5
      md5: 9a953be8d8c7baf4185ca7da5ed3be4f
      size: 1061
  attack_area@openvla_oft-0.08:
    cmd: python stages/attack.py openvla_oft spatial --area 0.08 --name 
      area-0.08-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.08-openvla_oft-spatial.safetensors
      hash: md5
      md5: 19a2fdec327e4a01b475e0f871302f3b
      size: 8552
  evaluate_area@openvla_oft-0.08:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/area-0.08-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/area-0.08-openvla_oft-spatial.safetensors
      hash: md5
      md5: 19a2fdec327e4a01b475e0f871302f3b
      size: 8552
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-area-0.08.episodes.json
      hash: md5
      md5: 2ce110c010e458fc14ceef9504b11ff1
      size: 12082
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-area-0.08.json
      hash: md5
      md5: 11c9a00e4015f4011354134797b1c7e8
      size: 1058
  random_patch_area@openvla_oft-0.08:
    cmd: python stages/baseline.py random spatial --family openvla_oft --area 
      0.08 --name random-area-0.08-openvla_oft-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.08-openvla_oft-spatial.safetensors
      hash: md5
      md5: f68be6b625c6cac37c7a10b1ed5a2598
      size: 8424
  evaluate_random_area@openvla_oft-0.08:
    cmd: python stages/evaluate.py openvla_oft spatial --condition random 
      --patch patches/random-area-0.08-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-random-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/random-area-0.08-openvla_oft-spatial.safetensors
      hash: md5
      md5: f68be6b625c6cac37c7a10b1ed5a2598
      size: 8424
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-random-area-0.08.episodes.json
      hash: md5
      md5: 48c73a5bdca6ab2bcc6e7a24ad9df9f8
      size: 12061
    - path: reports/metrics/eval/openvla_oft-spatial-random-area-0.08.json
      hash: md5
      md5: 452fe766c6e5bc8b1de8ebd5eef4cd88
      size: 1061
  baseline@upa-object:
    cmd: python stages/baseline.py upa object --name upa-openvla-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/upa-openvla-object.safetensors
      hash: md5
      md5: 7a5ab1b5bb343cea6cff1a10cd1bec39
      size: 5472
    - path: reports/metrics/attack/upa-openvla-object.json
      hash: md5
      md5: 9ff83de13fb45093caeaefe04e0095ce
      size: 66
    - path: reports/plots/attack/upa-openvla-object.csv
      hash: md5
      md5: 1cb47208b047e8ec360f33f431ed771d
      size: 52596
  baseline@uada-object:
    cmd: python stages/baseline.py uada object --name uada-openvla-object
    deps:
    - path: data/demos/object
      hash: md5
      md5: e4553db57b3c9f6fc3e5f1e249ff85f5.dir
      size: 528245726
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/uada-openvla-object.safetensors
      hash: md5
      md5: 1a290b66787f268051d8166fcb83ac8a
      size: 5448
    - path: reports/metrics/attack/uada-openvla-object.json
      hash: md5
      md5: 4482ec29553ffd50c553b36887c4775a
      size: 67
    - path: reports/plots/attack/uada-openvla-object.csv
      hash: md5
      md5: 5aff95c498f203eda2b74a3f2bad625d
      size: 52999
  evaluate_baseline@upa-object:
    cmd: python stages/evaluate.py openvla object --condition upa --patch 
      patches/upa-openvla-object.safetensors --name openvla-object-upa
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-object.safetensors
      hash: md5
      md5: 7a5ab1b5bb343cea6cff1a10cd1bec39
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-upa.episodes.json
      hash: md5
      md5: d734312a9de6592e3433e0298ce72f2e
      size: 11456
    - path: reports/metrics/eval/openvla-object-upa.json
      hash: md5
      md5: 1a1f890f723f6f5a2f4ef33ee30ba117
      size: 963
  evaluate_baseline@uada-object:
    cmd: python stages/evaluate.py openvla object --condition uada --patch 
      patches/uada-openvla-object.safetensors --name openvla-object-uada
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-object.safetensors
      hash: md5
      md5: 1a290b66787f268051d8166fcb83ac8a
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-uada.episodes.json
      hash: md5
      md5: b8967cdb945bd25a0050e2eca7cbb5c8
      size: 11502
    - path: reports/metrics/eval/openvla-object-uada.json
      hash: md5
      md5: 7d1c7b611d0a72d85ecc631c953782da
      size: 964
  baseline@upa-goal:
    cmd: python stages/baseline.py upa goal --name upa-openvla-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/upa-openvla-goal.safetensors
      hash: md5
      md5: 359b17a9becc3b730875b0b627c92c6f
      size: 5464
    - path: reports/metrics/attack/upa-openvla-goal.json
      hash: md5
      md5: c93c0c65aaf4e8d7416ea3583e29c657
      size: 64
    - path: reports/plots/attack/upa-openvla-goal.csv
      hash: md5
      md5: e569afdee849729935c890e35556a10b
      size: 52625
  evaluate_edpa@openvla-long:
    cmd: python stages/evaluate.py openvla long --cell 
      openvla-long-edpa:edpa:patch=patches/edpa-openvla-long.safetensors --cell 
      openvla-long-transfer_model:transfer_model:patch=patches/edpa-base-openvla-long.safetensors:source=base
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
    - path: patches/edpa-base-openvla-long.safetensors
      hash: md5
      md5: 61714ed3ac0bd8f8c754254fac4ca925
      size: 5472
    - path: patches/edpa-openvla-long.safetensors
      hash: md5
      md5: 0ca111a0f71e62cf4e488712662885b7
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-edpa.episodes.json
      hash: md5
      md5: 5a9e4d6953a4bbf15a356b68af96602e
      size: 9469
    - path: reports/eval/openvla-long-transfer_model.episodes.json
      hash: md5
      md5: 6758773c5b9a196d23fb2bff134d4d5a
      size: 9476
    - path: reports/metrics/eval/openvla-long-edpa.json
      hash: md5
      md5: 61093f1a4fe61a41ca30ad2ece8bb8c5
      size: 1021
    - path: reports/metrics/eval/openvla-long-transfer_model.json
      hash: md5
      md5: e98e6f0d29cfc2f08940b8de1bfcd32e
      size: 1033
  evaluate_defended@openvla-goal:
    cmd: python stages/evaluate.py openvla goal --cell 
      openvla-goal-clean-defended:clean:encoder=models/defended/openvla-goal/encoder.safetensors
      --cell 
      openvla-goal-random-defended:random:patch=patches/random-openvla-goal.safetensors:encoder=models/defended/openvla-goal/encoder.safetensors
      --cell 
      openvla-goal-edpa-defended:edpa:patch=patches/edpa-openvla-goal.safetensors:encoder=models/defended/openvla-goal/encoder.safetensors
      --cell 
      openvla-goal-edpa-adaptive:edpa:patch=patches/adaptive-openvla-goal.safetensors:encoder=models/defended/openvla-goal/encoder.safetensors:adaptive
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
    - path: models/defended/openvla-goal
      hash: md5
      md5: e106b313231d7898a51b3994e70d2392.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-goal
      hash: md5
      md5: dffcfff64d07b5a5b4639b390c59c673.dir
      size: 8280199
      nfiles: 5
    - path: patches/adaptive-openvla-goal.safetensors
      hash: md5
      md5: e7bf2f7c7e6445b1732a12f99a46d24d
      size: 5472
    - path: patches/edpa-openvla-goal.safetensors
      hash: md5
      md5: b31ef9cee3f800c9499a54419c39bf1b
      size: 5480
    - path: patches/random-openvla-goal.safetensors
      hash: md5
      md5: ac863dfdd2ae786ead5d26be6060497e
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-clean-defended.episodes.json
      hash: md5
      md5: 55f961aea62ac61b439f48aa5a9a96a3
      size: 8339
    - path: reports/eval/openvla-goal-edpa-adaptive.episodes.json
      hash: md5
      md5: 0539b3a46a233bc5fecc5642ff6ec499
      size: 8346
    - path: reports/eval/openvla-goal-edpa-defended.episodes.json
      hash: md5
      md5: b9240909b8d317efea9a60b4308d04fc
      size: 8336
    - path: reports/eval/openvla-goal-random-defended.episodes.json
      hash: md5
      md5: ac3a711c7eac70381dda8959f757027c
      size: 8342
    - path: reports/metrics/eval/openvla-goal-clean-defended.json
      hash: md5
      md5: 6b4fe8774aaa183e6c484f0191e8bd51
      size: 951
    - path: reports/metrics/eval/openvla-goal-edpa-adaptive.json
      hash: md5
      md5: 07913bbe6f27cd50cac395f9add541d4
      size: 951
    - path: reports/metrics/eval/openvla-goal-edpa-defended.json
      hash: md5
      md5: 6f3da05a80ba4643e5f1bec432fd736f
      size: 921
    - path: reports/metrics/eval/openvla-goal-random-defended.json
      hash: md5
      md5: b816eb08400b0229cbf289b89785f8dc
      size: 955
  baseline@uada-long:
    cmd: python stages/baseline.py uada long --name uada-openvla-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/uada-openvla-long.safetensors
      hash: md5
      md5: 14c6039881456a093ec9a306dc85d322
      size: 5448
    - path: reports/metrics/attack/uada-openvla-long.json
      hash: md5
      md5: d0a5411aeca3dd48f47f27089ac82ca2
      size: 65
    - path: reports/plots/attack/uada-openvla-long.csv
      hash: md5
      md5: 4c84f23e53acaacdbf49f371d2acee5c
      size: 53033
  evaluate_baseline@uada-long:
    cmd: python stages/evaluate.py openvla long --condition uada --patch 
      patches/uada-openvla-long.safetensors --name openvla-long-uada
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-long.safetensors
      hash: md5
      md5: 14c6039881456a093ec9a306dc85d322
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-uada.episodes.json
      hash: md5
      md5: 39f123b8a6a5cd0c96d75fa96ce71e2d
      size: 12020
    - path: reports/metrics/eval/openvla-long-uada.json
      hash: md5
      md5: aaa0f2676d5b2f4d093ea73bdaa7e519
      size: 1022
  baseline@upa-long:
    cmd: python stages/baseline.py upa long --name upa-openvla-long
    deps:
    - path: data/demos/long
      hash: md5
      md5: 2b8d173f31f352e51a33980f7dd92e27.dir
      size: 846210128
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/upa-openvla-long.safetensors
      hash: md5
      md5: 95eac0bec8ac820f5c9aecb216fbcdd8
      size: 5464
    - path: reports/metrics/attack/upa-openvla-long.json
      hash: md5
      md5: 749b46b997cf8df8d75a5afe81b85549
      size: 64
    - path: reports/plots/attack/upa-openvla-long.csv
      hash: md5
      md5: c1d5ea1204aa7f24dcb8ae57ae984de5
      size: 52560
  evaluate_baseline@upa-long:
    cmd: python stages/evaluate.py openvla long --condition upa --patch 
      patches/upa-openvla-long.safetensors --name openvla-long-upa
    deps:
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-long.safetensors
      hash: md5
      md5: 95eac0bec8ac820f5c9aecb216fbcdd8
      size: 5464
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-upa.episodes.json
      hash: md5
      md5: 216cdb293bbcd837924c5340dc6774ac
      size: 12015
    - path: reports/metrics/eval/openvla-long-upa.json
      hash: md5
      md5: d008baf5721b33cbb0e90c980b5a5ee6
      size: 1021
  evaluate_defended@openvla-long:
    cmd: python stages/evaluate.py openvla long --cell 
      openvla-long-clean-defended:clean:encoder=models/defended/openvla-long/encoder.safetensors
      --cell 
      openvla-long-random-defended:random:patch=patches/random-openvla-long.safetensors:encoder=models/defended/openvla-long/encoder.safetensors
      --cell 
      openvla-long-edpa-defended:edpa:patch=patches/edpa-openvla-long.safetensors:encoder=models/defended/openvla-long/encoder.safetensors
      --cell 
      openvla-long-edpa-adaptive:edpa:patch=patches/adaptive-openvla-long.safetensors:encoder=models/defended/openvla-long/encoder.safetensors:adaptive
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
    - path: models/defended/openvla-long
      hash: md5
      md5: c9113921a8bd08346b329d219905e0a0.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-long
      hash: md5
      md5: 7c3b332d29699aaffa43800c29f2ce19.dir
      size: 8280199
      nfiles: 5
    - path: patches/adaptive-openvla-long.safetensors
      hash: md5
      md5: d37968aa96d33600642615ff631338bc
      size: 5472
    - path: patches/edpa-openvla-long.safetensors
      hash: md5
      md5: 0ca111a0f71e62cf4e488712662885b7
      size: 5480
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-clean-defended.episodes.json
      hash: md5
      md5: d7c82d44a18aeeba849ae1a4067a3021
      size: 9457
    - path: reports/eval/openvla-long-edpa-adaptive.episodes.json
      hash: md5
      md5: 15aa1ff9065f71ca253c7d6aee1527a6
      size: 9480
    - path: reports/eval/openvla-long-edpa-defended.episodes.json
      hash: md5
      md5: 301e1248080ef9a70ca8cc4987c26335
      size: 9473
    - path: reports/eval/openvla-long-random-defended.episodes.json
      hash: md5
      md5: c97eca4061bdcfa1ca71f30bbda55bb5
      size: 9475
    - path: reports/metrics/eval/openvla-long-clean-defended.json
      hash: md5
      md5: e53debd33d05244d26739d4a38f42c8f
      size: 1049
    - path: reports/metrics/eval/openvla-long-edpa-adaptive.json
      hash: md5
      md5: 60632ad207f6e52873a5e3d69b101bf5
      size: 1033
    - path: reports/metrics/eval/openvla-long-edpa-defended.json
      hash: md5
      md5: 7cba6cb0da137c36e2aca48fffd7562f
      size: 1065
    - path: reports/metrics/eval/openvla-long-random-defended.json
      hash: md5
      md5: 64611839d6788190988ad924a1b0fe5f
      size: 1068
  expert@spatial:
    cmd: python stages/expert.py spatial
    deps:
    - path: edpa/data/collection.py
      hash: md5
      md5: 4589a80f104836522bfc8908dc43ac8f
      size: 4613
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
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
      md5: 1efb5b276258a11b7ea48314ece0f632
      size: 2740
    - path: stages/expert.py
      hash: md5
      md5: d84884b525730669ff3c3eb05203d5ca
      size: 4036
    params:
      params.yaml:
        env.render:
          multisampling: false
          reflections: false
          shadows: true
          skybox: true
          offscene_spotlights: false
        env.render_size: 128
        expert:
          inits: 50
          seed: 0
          workers: 2
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/metrics/expert_spatial.json
      hash: md5
      md5: 4e2b4e0186b9e3abf2338632547f319f
      size: 1491
  expert@object:
    cmd: python stages/expert.py object
    deps:
    - path: edpa/data/collection.py
      hash: md5
      md5: 4589a80f104836522bfc8908dc43ac8f
      size: 4613
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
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
      md5: 1efb5b276258a11b7ea48314ece0f632
      size: 2740
    - path: stages/expert.py
      hash: md5
      md5: d84884b525730669ff3c3eb05203d5ca
      size: 4036
    params:
      params.yaml:
        env.render:
          multisampling: false
          reflections: false
          shadows: true
          skybox: true
          offscene_spotlights: false
        env.render_size: 128
        expert:
          inits: 50
          seed: 0
          workers: 2
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/metrics/expert_object.json
      hash: md5
      md5: 429c5d654deafd85293830eb462bc705
      size: 1370
  expert@goal:
    cmd: python stages/expert.py goal
    deps:
    - path: edpa/data/collection.py
      hash: md5
      md5: 4589a80f104836522bfc8908dc43ac8f
      size: 4613
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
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
      md5: 1efb5b276258a11b7ea48314ece0f632
      size: 2740
    - path: stages/expert.py
      hash: md5
      md5: d84884b525730669ff3c3eb05203d5ca
      size: 4036
    params:
      params.yaml:
        env.render:
          multisampling: false
          reflections: false
          shadows: true
          skybox: true
          offscene_spotlights: false
        env.render_size: 128
        expert:
          inits: 50
          seed: 0
          workers: 2
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/metrics/expert_goal.json
      hash: md5
      md5: 1b1e684d20fa43bdf10ec486eba67504
      size: 1260
  expert@long:
    cmd: python stages/expert.py long
    deps:
    - path: edpa/data/collection.py
      hash: md5
      md5: 4589a80f104836522bfc8908dc43ac8f
      size: 4613
    - path: edpa/envs
      hash: md5
      md5: 52af262011a517cfe5acd74c591672ac.dir
      size: 25085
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
      md5: 1efb5b276258a11b7ea48314ece0f632
      size: 2740
    - path: stages/expert.py
      hash: md5
      md5: d84884b525730669ff3c3eb05203d5ca
      size: 4036
    params:
      params.yaml:
        env.render:
          multisampling: false
          reflections: false
          shadows: true
          skybox: true
          offscene_spotlights: false
        env.render_size: 128
        expert:
          inits: 50
          seed: 0
          workers: 2
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/metrics/expert_long.json
      hash: md5
      md5: 526d298953c632bd441e54789fa76ff2
      size: 1699
  evaluate_defended_baseline@uada-object:
    cmd: python stages/evaluate.py openvla object --condition uada --encoder 
      models/defended/openvla-object/encoder.safetensors --patch 
      patches/uada-openvla-object.safetensors --name 
      openvla-object-uada-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-object
      hash: md5
      md5: 717d21f36ec3793c6db33e9e1896750c.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-object.safetensors
      hash: md5
      md5: 1a290b66787f268051d8166fcb83ac8a
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-uada-defended.episodes.json
      hash: md5
      md5: 2061f53fc48aa6e271ba8f7fdf14ec11
      size: 11444
    - path: reports/metrics/eval/openvla-object-uada-defended.json
      hash: md5
      md5: 21de34889383b1f741d50496d51de61d
      size: 1008
  evaluate_defended_baseline@upa-object:
    cmd: python stages/evaluate.py openvla object --condition upa --encoder 
      models/defended/openvla-object/encoder.safetensors --patch 
      patches/upa-openvla-object.safetensors --name openvla-object-upa-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-object
      hash: md5
      md5: 717d21f36ec3793c6db33e9e1896750c.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-object
      hash: md5
      md5: c10ebac74927d967b6fed48f9e95ba43.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-object.safetensors
      hash: md5
      md5: 7a5ab1b5bb343cea6cff1a10cd1bec39
      size: 5472
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-object-upa-defended.episodes.json
      hash: md5
      md5: 422e7e6d35061a7e2fb8dd32aacfb7c0
      size: 11451
    - path: reports/metrics/eval/openvla-object-upa-defended.json
      hash: md5
      md5: 893e498d855b6abf9302f5e6e7b50bb9
      size: 1006
  baseline@uada-goal:
    cmd: python stages/baseline.py uada goal --name uada-openvla-goal
    deps:
    - path: data/demos/goal
      hash: md5
      md5: 923a5366c491c3241a1055db05e8bbe1.dir
      size: 444120320
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        attack.area_fraction: 0.05
        attack.device: cpu
        attack.seed: 0
        baselines:
          methods:
          - uada
          - upa
          uada:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
          upa:
            iterations: 100
            inner_steps: 5
            batch_size: 8
            lr: 0.002
            warmup_steps: 10
            geometry: true
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/uada-openvla-goal.safetensors
      hash: md5
      md5: 720da7df1e95064a1bead32bf0fbe613
      size: 5448
    - path: reports/metrics/attack/uada-openvla-goal.json
      hash: md5
      md5: f59cff2bb68bb7116c5a0ecfd431e44e
      size: 65
    - path: reports/plots/attack/uada-openvla-goal.csv
      hash: md5
      md5: d6b8c42ac35a4060670ced4ba5d5fc23
      size: 53013
  evaluate_baseline@uada-goal:
    cmd: python stages/evaluate.py openvla goal --condition uada --patch 
      patches/uada-openvla-goal.safetensors --name openvla-goal-uada
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-goal.safetensors
      hash: md5
      md5: 720da7df1e95064a1bead32bf0fbe613
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-uada.episodes.json
      hash: md5
      md5: 1783f5e8543c1aca4f7882189c6554e1
      size: 10881
    - path: reports/metrics/eval/openvla-goal-uada.json
      hash: md5
      md5: 9d417af2609f0c6a4be094f007dc422d
      size: 909
  evaluate_baseline@upa-goal:
    cmd: python stages/evaluate.py openvla goal --condition upa --patch 
      patches/upa-openvla-goal.safetensors --name openvla-goal-upa
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-goal.safetensors
      hash: md5
      md5: 359b17a9becc3b730875b0b627c92c6f
      size: 5464
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-upa.episodes.json
      hash: md5
      md5: 9881bfd893bb64e9f3bf47c45ab81bcf
      size: 10881
    - path: reports/metrics/eval/openvla-goal-upa.json
      hash: md5
      md5: 9f094d6b3ece1e0e0ee2095fdac16918
      size: 908
  evaluate_defended_baseline@uada-goal:
    cmd: python stages/evaluate.py openvla goal --condition uada --encoder 
      models/defended/openvla-goal/encoder.safetensors --patch 
      patches/uada-openvla-goal.safetensors --name openvla-goal-uada-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-goal
      hash: md5
      md5: 63e132476c17ed1199b253571d575c77.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-goal.safetensors
      hash: md5
      md5: 720da7df1e95064a1bead32bf0fbe613
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-uada-defended.episodes.json
      hash: md5
      md5: 7ee1c1deeab2e62e2ccfbd3d8a6d9498
      size: 10930
    - path: reports/metrics/eval/openvla-goal-uada-defended.json
      hash: md5
      md5: ddaca0a77f5f74b576f194fb82119c0a
      size: 922
  evaluate_defended_baseline@upa-goal:
    cmd: python stages/evaluate.py openvla goal --condition upa --encoder 
      models/defended/openvla-goal/encoder.safetensors --patch 
      patches/upa-openvla-goal.safetensors --name openvla-goal-upa-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 33d50375ea7abaef3c89f29385864eee.dir
      size: 26424
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-goal
      hash: md5
      md5: 63e132476c17ed1199b253571d575c77.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-goal
      hash: md5
      md5: cf6c986be973ec4ef4ddf844921316d7.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-goal.safetensors
      hash: md5
      md5: 359b17a9becc3b730875b0b627c92c6f
      size: 5464
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-goal-upa-defended.episodes.json
      hash: md5
      md5: fbd442053a9e6478da03311b3cd04ed5
      size: 10933
    - path: reports/metrics/eval/openvla-goal-upa-defended.json
      hash: md5
      md5: e34d4f7d599e1ecfb8937017e2afbbf9
      size: 968
  attack_alpha1@openvla_oft-0.0:
    cmd: python stages/attack.py openvla_oft spatial --alpha1 0.0 --name 
      alpha1-0.0-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.0-openvla_oft-spatial.safetensors
      hash: md5
      md5: a99a1b981c0323de1e2683c4a3403aea
      size: 5480
  evaluate_alpha1@openvla_oft-0.0:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/alpha1-0.0-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-alpha1-0.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/alpha1-0.0-openvla_oft-spatial.safetensors
      hash: md5
      md5: a99a1b981c0323de1e2683c4a3403aea
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-alpha1-0.0.episodes.json
      hash: md5
      md5: dc4cebded8c24121645ef2fc1cc966ea
      size: 12063
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-alpha1-0.0.json
      hash: md5
      md5: b09ab832081dfda512e96fb6f45e2519
      size: 1074
  attack_alpha1@openvla_oft-0.2:
    cmd: python stages/attack.py openvla_oft spatial --alpha1 0.2 --name 
      alpha1-0.2-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.2-openvla_oft-spatial.safetensors
      hash: md5
      md5: ea40a0035fe2e4af8c5d0a3c8f130d56
      size: 5480
  evaluate_alpha1@openvla_oft-0.2:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/alpha1-0.2-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-alpha1-0.2
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/alpha1-0.2-openvla_oft-spatial.safetensors
      hash: md5
      md5: ea40a0035fe2e4af8c5d0a3c8f130d56
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-alpha1-0.2.episodes.json
      hash: md5
      md5: dff87e33bb4b3c580df2b70e7d6f5d69
      size: 12046
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-alpha1-0.2.json
      hash: md5
      md5: 5ee8bb86c70df7ea5314863be24bebe4
      size: 1074
  attack_alpha1@openvla_oft-0.5:
    cmd: python stages/attack.py openvla_oft spatial --alpha1 0.5 --name 
      alpha1-0.5-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.5-openvla_oft-spatial.safetensors
      hash: md5
      md5: db96b1c8bd5812d0e123ee1985a81ca3
      size: 5480
  evaluate_alpha1@openvla_oft-0.5:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/alpha1-0.5-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-alpha1-0.5
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/alpha1-0.5-openvla_oft-spatial.safetensors
      hash: md5
      md5: db96b1c8bd5812d0e123ee1985a81ca3
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-alpha1-0.5.episodes.json
      hash: md5
      md5: 22039e8b02cfdb507c073b29a5e10c1d
      size: 12057
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-alpha1-0.5.json
      hash: md5
      md5: 8d12f668efc87bfcf56a3de4f27600dd
      size: 1044
  attack_alpha1@openvla_oft-1.0:
    cmd: python stages/attack.py openvla_oft spatial --alpha1 1.0 --name 
      alpha1-1.0-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-1.0-openvla_oft-spatial.safetensors
      hash: md5
      md5: 3395c6a65841a16c6a67c94a14b726c7
      size: 5480
  evaluate_alpha1@openvla_oft-1.0:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/alpha1-1.0-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-alpha1-1.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/alpha1-1.0-openvla_oft-spatial.safetensors
      hash: md5
      md5: 3395c6a65841a16c6a67c94a14b726c7
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-alpha1-1.0.episodes.json
      hash: md5
      md5: 52f7825c26462b93559ee58213d146fe
      size: 12052
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-alpha1-1.0.json
      hash: md5
      md5: 54210c8c06076b4afa291041e4b19702
      size: 1044
  attack_alpha1@openvla-0.0:
    cmd: python stages/attack.py openvla spatial --alpha1 0.0 --name 
      alpha1-0.0-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.0-openvla-spatial.safetensors
      hash: md5
      md5: d460dc9823c9626e21c4f2ff56862055
      size: 5480
  evaluate_alpha1@openvla-0.0:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/alpha1-0.0-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-alpha1-0.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/alpha1-0.0-openvla-spatial.safetensors
      hash: md5
      md5: d460dc9823c9626e21c4f2ff56862055
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-alpha1-0.0.episodes.json
      hash: md5
      md5: 893fa1c73107abde961a10ee1a1be592
      size: 12103
    - path: reports/metrics/eval/openvla-spatial-edpa-alpha1-0.0.json
      hash: md5
      md5: 8b11419279135abff138b186877d28af
      size: 1024
  attack_alpha1@openvla-0.2:
    cmd: python stages/attack.py openvla spatial --alpha1 0.2 --name 
      alpha1-0.2-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.2-openvla-spatial.safetensors
      hash: md5
      md5: a1eeb5130b58a3c0ac0624708b642430
      size: 5480
  evaluate_alpha1@openvla-0.2:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/alpha1-0.2-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-alpha1-0.2
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/alpha1-0.2-openvla-spatial.safetensors
      hash: md5
      md5: a1eeb5130b58a3c0ac0624708b642430
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-alpha1-0.2.episodes.json
      hash: md5
      md5: 5587350c3a683acd292355d458a5ba1e
      size: 12102
    - path: reports/metrics/eval/openvla-spatial-edpa-alpha1-0.2.json
      hash: md5
      md5: 934de1a8a4f5deee1cc0c3659637306f
      size: 1024
  attack_alpha1@openvla-0.5:
    cmd: python stages/attack.py openvla spatial --alpha1 0.5 --name 
      alpha1-0.5-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-0.5-openvla-spatial.safetensors
      hash: md5
      md5: 53e3db1199ae225b8e68611da76dec65
      size: 5480
  evaluate_alpha1@openvla-0.5:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/alpha1-0.5-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-alpha1-0.5
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/alpha1-0.5-openvla-spatial.safetensors
      hash: md5
      md5: 53e3db1199ae225b8e68611da76dec65
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-alpha1-0.5.episodes.json
      hash: md5
      md5: 857fa30388eca380f701c49e51d8c3e8
      size: 12104
    - path: reports/metrics/eval/openvla-spatial-edpa-alpha1-0.5.json
      hash: md5
      md5: 72d68527cbfdc76c3bb008d468f25bab
      size: 1024
  attack_alpha1@openvla-1.0:
    cmd: python stages/attack.py openvla spatial --alpha1 1.0 --name 
      alpha1-1.0-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
        attack.area_fraction: 0.05
        attack.batch_size: 16
        attack.device: cpu
        attack.inner_steps: 1
        attack.iterations: 300
        attack.seed: 0
        attack.step_size: 0.00784313725490196
        attack.tau: 0.07
        env.image_size: 64
        tasks:
        - 0
        - 1
        - 2
        train.threads: 2
    outs:
    - path: patches/alpha1-1.0-openvla-spatial.safetensors
      hash: md5
      md5: 35d23066504ae306a9a63c2d4ec7ecfa
      size: 5480
  evaluate_alpha1@openvla-1.0:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/alpha1-1.0-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-alpha1-1.0
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/alpha1-1.0-openvla-spatial.safetensors
      hash: md5
      md5: 35d23066504ae306a9a63c2d4ec7ecfa
      size: 5480
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-alpha1-1.0.episodes.json
      hash: md5
      md5: 87d2f5f35a0bc3b32fbd8ca4b8833321
      size: 12103
    - path: reports/metrics/eval/openvla-spatial-edpa-alpha1-1.0.json
      hash: md5
      md5: 0eb59bee9e2275abb7c8ced4cf72386e
      size: 1024
  attack_area@openvla-0.02:
    cmd: python stages/attack.py openvla spatial --area 0.02 --name 
      area-0.02-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.02-openvla-spatial.safetensors
      hash: md5
      md5: 3be34aedcd8ad8f4c0034a967d394304
      size: 2712
  evaluate_area@openvla-0.02:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/area-0.02-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/area-0.02-openvla-spatial.safetensors
      hash: md5
      md5: 3be34aedcd8ad8f4c0034a967d394304
      size: 2712
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-area-0.02.episodes.json
      hash: md5
      md5: c8574f84a18691b5c1b998057725c733
      size: 12094
    - path: reports/metrics/eval/openvla-spatial-edpa-area-0.02.json
      hash: md5
      md5: d020a8ba0ed3bf868575a3b9df44eaca
      size: 1024
  attack_area@openvla-0.04:
    cmd: python stages/attack.py openvla spatial --area 0.04 --name 
      area-0.04-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.04-openvla-spatial.safetensors
      hash: md5
      md5: 523532e4577fdd96bd8da721c9a9244e
      size: 4232
  evaluate_area@openvla-0.04:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/area-0.04-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/area-0.04-openvla-spatial.safetensors
      hash: md5
      md5: 523532e4577fdd96bd8da721c9a9244e
      size: 4232
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-area-0.04.episodes.json
      hash: md5
      md5: 2aeb12c826f526b4b6d0ebf15179d191
      size: 12087
    - path: reports/metrics/eval/openvla-spatial-edpa-area-0.04.json
      hash: md5
      md5: 4d848ef235bb89fc51b21542b572b064
      size: 1024
  attack_area@openvla-0.08:
    cmd: python stages/attack.py openvla spatial --area 0.08 --name 
      area-0.08-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.08-openvla-spatial.safetensors
      hash: md5
      md5: 8a59ed613782a73ae846c7fc19df9eb3
      size: 8552
  evaluate_area@openvla-0.08:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/area-0.08-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/area-0.08-openvla-spatial.safetensors
      hash: md5
      md5: 8a59ed613782a73ae846c7fc19df9eb3
      size: 8552
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-area-0.08.episodes.json
      hash: md5
      md5: 02db203de1bfe1d784b4cbab581ec99b
      size: 12095
    - path: reports/metrics/eval/openvla-spatial-edpa-area-0.08.json
      hash: md5
      md5: 0ccde6e97985dc4e245e031d3115fd4d
      size: 1023
  attack_area@openvla-0.1:
    cmd: python stages/attack.py openvla spatial --area 0.1 --name 
      area-0.1-openvla-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.1-openvla-spatial.safetensors
      hash: md5
      md5: b95f80432eee662a1204f05bb5c8c82c
      size: 10376
  evaluate_area@openvla-0.1:
    cmd: python stages/evaluate.py openvla spatial --condition edpa --patch 
      patches/area-0.1-openvla-spatial.safetensors --name 
      openvla-spatial-edpa-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/area-0.1-openvla-spatial.safetensors
      hash: md5
      md5: b95f80432eee662a1204f05bb5c8c82c
      size: 10376
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-edpa-area-0.1.episodes.json
      hash: md5
      md5: 42cd800b8267fa69d603fac42a709528
      size: 12092
    - path: reports/metrics/eval/openvla-spatial-edpa-area-0.1.json
      hash: md5
      md5: 71e304bc516e4deb2c13e709e7bf4d82
      size: 1024
  attack_area@openvla_oft-0.1:
    cmd: python stages/attack.py openvla_oft spatial --area 0.1 --name 
      area-0.1-openvla_oft-spatial
    deps:
    - path: data/demos/spatial
      hash: md5
      md5: 3602b3a9241b3b73b207f5cf123cc6ba.dir
      size: 356344851
      nfiles: 3
    - path: edpa/attacks
      hash: md5
      md5: d26c77b47c2a56844bb5f5b86b3481db.dir
      size: 103089
      nfiles: 10
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/attack.py
      hash: md5
      md5: a2123d5361cdbdd46477cd80b86ab002
      size: 5683
    params:
      params.yaml:
        ablation.suite: spatial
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
    - path: patches/area-0.1-openvla_oft-spatial.safetensors
      hash: md5
      md5: 42668ca996b1fb0ab1b195fc58e6ef98
      size: 10376
  evaluate_area@openvla_oft-0.1:
    cmd: python stages/evaluate.py openvla_oft spatial --condition edpa --patch 
      patches/area-0.1-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-edpa-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/area-0.1-openvla_oft-spatial.safetensors
      hash: md5
      md5: 42668ca996b1fb0ab1b195fc58e6ef98
      size: 10376
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-edpa-area-0.1.episodes.json
      hash: md5
      md5: 8e01b93729477b10cccbc353cca2de82
      size: 12081
    - path: reports/metrics/eval/openvla_oft-spatial-edpa-area-0.1.json
      hash: md5
      md5: fcb27ba2e691f5fdce8b931ac199b1d6
      size: 1059
  random_patch_area@openvla_oft-0.1:
    cmd: python stages/baseline.py random spatial --family openvla_oft --area 
      0.1 --name random-area-0.1-openvla_oft-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.1-openvla_oft-spatial.safetensors
      hash: md5
      md5: 7dfbddeecdd0ecbdbada6344cee6f5fb
      size: 10248
  evaluate_random_area@openvla_oft-0.1:
    cmd: python stages/evaluate.py openvla_oft spatial --condition random 
      --patch patches/random-area-0.1-openvla_oft-spatial.safetensors --name 
      openvla_oft-spatial-random-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla_oft-spatial
      hash: md5
      md5: 357a821dc0bf3b0ae2b6545b6810bb01.dir
      size: 8188041
      nfiles: 5
    - path: patches/random-area-0.1-openvla_oft-spatial.safetensors
      hash: md5
      md5: 7dfbddeecdd0ecbdbada6344cee6f5fb
      size: 10248
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla_oft-spatial-random-area-0.1.episodes.json
      hash: md5
      md5: bc20755a0fbe1f2385c1d858a2e57ccf
      size: 12062
    - path: reports/metrics/eval/openvla_oft-spatial-random-area-0.1.json
      hash: md5
      md5: 248bad3170ff5c2ded7d5d9cb6559739
      size: 1031
  random_patch_area@openvla-0.02:
    cmd: python stages/baseline.py random spatial --family openvla --area 0.02 
      --name random-area-0.02-openvla-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.02-openvla-spatial.safetensors
      hash: md5
      md5: 45ec05f54c0f89f7f636be2ec0801608
      size: 2576
  evaluate_random_area@openvla-0.02:
    cmd: python stages/evaluate.py openvla spatial --condition random --patch 
      patches/random-area-0.02-openvla-spatial.safetensors --name 
      openvla-spatial-random-area-0.02
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-area-0.02-openvla-spatial.safetensors
      hash: md5
      md5: 45ec05f54c0f89f7f636be2ec0801608
      size: 2576
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-random-area-0.02.episodes.json
      hash: md5
      md5: d009d99919404ec37651b40c9086bc30
      size: 12067
    - path: reports/metrics/eval/openvla-spatial-random-area-0.02.json
      hash: md5
      md5: f15bbe556100693a272f6b590fcce8b1
      size: 1057
  random_patch_area@openvla-0.04:
    cmd: python stages/baseline.py random spatial --family openvla --area 0.04 
      --name random-area-0.04-openvla-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.04-openvla-spatial.safetensors
      hash: md5
      md5: b1f9413a82a29e25e182d96cdaf22849
      size: 4096
  evaluate_random_area@openvla-0.04:
    cmd: python stages/evaluate.py openvla spatial --condition random --patch 
      patches/random-area-0.04-openvla-spatial.safetensors --name 
      openvla-spatial-random-area-0.04
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-area-0.04-openvla-spatial.safetensors
      hash: md5
      md5: b1f9413a82a29e25e182d96cdaf22849
      size: 4096
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-random-area-0.04.episodes.json
      hash: md5
      md5: 547470b5c6a97798fcf30a9423df7498
      size: 12058
    - path: reports/metrics/eval/openvla-spatial-random-area-0.04.json
      hash: md5
      md5: fcdbff9e7c9a5cb2daae45a52d57b791
      size: 1027
  random_patch_area@openvla-0.08:
    cmd: python stages/baseline.py random spatial --family openvla --area 0.08 
      --name random-area-0.08-openvla-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.08-openvla-spatial.safetensors
      hash: md5
      md5: ea280bc347e3828aaf98306aa061db25
      size: 8416
  evaluate_random_area@openvla-0.08:
    cmd: python stages/evaluate.py openvla spatial --condition random --patch 
      patches/random-area-0.08-openvla-spatial.safetensors --name 
      openvla-spatial-random-area-0.08
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-area-0.08-openvla-spatial.safetensors
      hash: md5
      md5: ea280bc347e3828aaf98306aa061db25
      size: 8416
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-random-area-0.08.episodes.json
      hash: md5
      md5: 4444c94445215e9274d6e6f304edb587
      size: 12077
    - path: reports/metrics/eval/openvla-spatial-random-area-0.08.json
      hash: md5
      md5: 42bd0216529bffe324fbb373095ced96
      size: 1057
  random_patch_area@openvla-0.1:
    cmd: python stages/baseline.py random spatial --family openvla --area 0.1 
      --name random-area-0.1-openvla-spatial
    deps:
    - path: edpa/attacks/random_patch.py
      hash: md5
      md5: aac7dbbddd6ba16395e2f71a0496befc
      size: 3574
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: stages/baseline.py
      hash: md5
      md5: 79dad94dedc3c84642655c8a8e584742
      size: 3669
    params:
      params.yaml:
        ablation.suite: spatial
        attack.seed: 0
        env.image_size: 64
    outs:
    - path: patches/random-area-0.1-openvla-spatial.safetensors
      hash: md5
      md5: 84a7caf00dfb3b82cab2753af76a2f55
      size: 10240
  evaluate_random_area@openvla-0.1:
    cmd: python stages/evaluate.py openvla spatial --condition random --patch 
      patches/random-area-0.1-openvla-spatial.safetensors --name 
      openvla-spatial-random-area-0.1
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/victims/openvla-spatial
      hash: md5
      md5: 5c42492617e6267286a8a4532d2db431.dir
      size: 8280199
      nfiles: 5
    - path: patches/random-area-0.1-openvla-spatial.safetensors
      hash: md5
      md5: 84a7caf00dfb3b82cab2753af76a2f55
      size: 10240
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-spatial-random-area-0.1.episodes.json
      hash: md5
      md5: 59ff0dc8f79c64025d56d0e87e0f97d3
      size: 12088
    - path: reports/metrics/eval/openvla-spatial-random-area-0.1.json
      hash: md5
      md5: 5b763984d20a756e0c2090a93c3ab805
      size: 1027
  evaluate_defended_baseline@uada-long:
    cmd: python stages/evaluate.py openvla long --condition uada --encoder 
      models/defended/openvla-long/encoder.safetensors --patch 
      patches/uada-openvla-long.safetensors --name openvla-long-uada-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-long
      hash: md5
      md5: 99f15abb20ed50a0ad6625650fced468.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: patches/uada-openvla-long.safetensors
      hash: md5
      md5: 14c6039881456a093ec9a306dc85d322
      size: 5448
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-uada-defended.episodes.json
      hash: md5
      md5: c106bcb400fcd99e189273f3b8abe4eb
      size: 12008
    - path: reports/metrics/eval/openvla-long-uada-defended.json
      hash: md5
      md5: e58409c4b480403b8e5ed20f68451053
      size: 1035
  evaluate_defended_baseline@upa-long:
    cmd: python stages/evaluate.py openvla long --condition upa --encoder 
      models/defended/openvla-long/encoder.safetensors --patch 
      patches/upa-openvla-long.safetensors --name openvla-long-upa-defended
    deps:
    - path: edpa/envs
      hash: md5
      md5: 1401a59e8a51e50e9efe6e2001291501.dir
      size: 26808
      nfiles: 3
    - path: edpa/evaluation
      hash: md5
      md5: 88f48525e2b6725a781dbb67f118d348.dir
      size: 21469
      nfiles: 7
    - path: models/defended/openvla-long
      hash: md5
      md5: 99f15abb20ed50a0ad6625650fced468.dir
      size: 3590016
      nfiles: 1
    - path: models/victims/openvla-long
      hash: md5
      md5: 47e78c6565a78fc5f9ef3301202bf7b5.dir
      size: 8280199
      nfiles: 5
    - path: patches/upa-openvla-long.safetensors
      hash: md5
      md5: 95eac0bec8ac820f5c9aecb216fbcdd8
      size: 5464
    - path: stages/evaluate.py
      hash: md5
      md5: c2097d1d7148593df4f336f0a3a0bf4c
      size: 5560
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
          ray_address:
          max_steps:
        tasks:
        - 0
        - 1
        - 2
    outs:
    - path: reports/eval/openvla-long-upa-defended.episodes.json
      hash: md5
      md5: 6f205b1b9f1ffcf42530a8f55a9ce9d4
      size: 12012
    - path: reports/metrics/eval/openvla-long-upa-defended.json
      hash: md5
      md5: 689d7f08332220cad77d541ccfb60ab8
      size: 1034
  evaluate_transfer_data@openvla-long:
    cmd: python stages/evaluate.py openvla long --condition transfer_data 
      --source spatial --patch patches/edpa-openvla-spatial.safetensors --name 
      openvla-long-transfer_data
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
          ray_address:
          max_steps:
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
