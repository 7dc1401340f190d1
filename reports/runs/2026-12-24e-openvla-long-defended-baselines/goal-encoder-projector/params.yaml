suites:
- spatial
- object
- goal
- long
tasks:
- 0
- 1
- 2
env:
  image_size: 64
  render_size: 128
  render:
    multisampling: false
    reflections: false
    shadows: true
    skybox: true
    offscene_spotlights: false
collect:
  demos_per_task: 20
  max_attempts_per_task: 40
  noise_scale: 0.05
  joint_noise: 0.0
  seed: 0
  workers: 2
expert:
  inits: 50
  seed: 0
  workers: 2
train:
  families:
  - openvla
  - openvla_oft
  - pi0
  base:
    steps: 1500
    batch_size: 32
    lr: 0.0003
    warmup_steps: 100
  finetune:
    steps: 1800
    batch_size: 32
    lr: 0.0003
    warmup_steps: 50
    suite_steps:
      long: 4300
  finetune_openvla:
    steps: 1800
    batch_size: 32
    lr: 0.0003
    warmup_steps: 50
    suite_steps:
      long: 4300
  finetune_all:
    steps: 14400
    batch_size: 32
    lr: 0.0003
    warmup_steps: 50
  seed: 0
  threads: 2
  log_every: 50
  augment: true
  vit_patch_size: null
  random_shift_pixels: 4
  models:
    pi0: {}
    openvla_oft:
      proprio_dropout: 0.5
    openvla:
      wrist_camera: true
      chunk: 8
      previous_token_noise: 1.0
      action_decoding: expected
evaluate:
  episodes_per_task: 10
  seeds:
  - 0
  workers: 2
  executor: local
  ray_address: null
  max_steps: null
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
defense:
  alpha2: 0.5
  lr: 1.0e-05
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
  per_family:
    openvla:
      lr: 0.0001
      iterations: 3000
      trainable: encoder+projector
    openvla_oft: {}
    pi0: {}
transfer:
  source: spatial
  targets:
  - object
  - goal
  - long
ablation:
  suite: spatial
  area_fractions:
  - 0.02
  - 0.04
  - 0.08
  - 0.1
  alpha1:
  - 0.0
  - 0.2
  - 0.5
  - 1.0
