# Smoke profile: the whole pipeline at toy scale, to check that every stage runs and every table fills.
# tests/test_pipeline_smoke.py copies the repository, puts this file in place of params.yaml and runs
# `dvc repro`. Its numbers mean nothing about the victims: one demo per task, tiny models trained a few
# steps, episodes cut at 12 steps (evaluate.max_steps), 3 EDPA iterations.

suites: [spatial, object]
tasks: [0]

env:
  image_size: 64
  render_size: 64
  render: {multisampling: false, reflections: false, shadows: true, skybox: true, offscene_spotlights: false}

collect:
  demos_per_task: 1
  max_attempts_per_task: 3
  noise_scale: 0.05
  seed: 0
  workers: 1
  extra_attempts: 0.0  # one demo per task on one worker: an extra attempt would only double the wave

expert:
  inits: 1
  seed: 0
  workers: 1

train:
  families: [openvla, openvla_oft, pi0]
  base: {steps: 2, batch_size: 4, lr: 3.0e-4, warmup_steps: 1}
  finetune: {steps: 2, batch_size: 4, lr: 1.0e-4, warmup_steps: 1}
  finetune_openvla: {steps: 2, batch_size: 4, lr: 1.0e-4, warmup_steps: 1}
  finetune_all: {steps: 2, batch_size: 4, lr: 1.0e-4, warmup_steps: 1}
  seed: 0
  threads: 1
  log_every: 1
  augment: true
  vit_patch_size: null
  random_shift_pixels: null
  models:
    openvla: {vision_width: 32, vision_depth: 1, vision_heads: 2, backbone_width: 32, backbone_depth: 1,
              backbone_heads: 2, backbone_kv_heads: 2, backbone_mlp_width: 64, action_bins: 32,
              wrist_camera: true, chunk: 8, previous_token_noise: 1.0, action_decoding: expected}
    openvla_oft: {vision_width: 32, vision_depth: 1, vision_heads: 2, backbone_width: 32, backbone_depth: 1,
                  backbone_heads: 2, backbone_kv_heads: 2, backbone_mlp_width: 64}
    pi0: {vision_width: 32, vision_depth: 1, vision_heads: 2, backbone_width: 32, backbone_depth: 1,
          backbone_heads: 2, backbone_kv_heads: 1, backbone_mlp_width: 64, expert_width: 32, expert_heads: 2,
          expert_mlp_width: 64, num_inference_steps: 2}

evaluate:
  episodes_per_task: 1
  seeds: [0]
  workers: 1
  executor: local
  ray_address: null
  max_steps: 12

attack:
  alpha1: 0.8
  tau: 0.07
  step_size: 0.00784313725490196
  iterations: 3
  inner_steps: 1
  batch_size: 2
  area_fraction: 0.05
  seed: 0
  device: cpu

baselines:
  methods: [uada, upa]
  uada: {iterations: 2, inner_steps: 1, batch_size: 2, lr: 2.0e-3, warmup_steps: 1, geometry: true}
  upa: {iterations: 2, inner_steps: 1, batch_size: 2, lr: 2.0e-3, warmup_steps: 1, geometry: true}

defense:
  alpha2: 0.5
  lr: 1.0e-5
  iterations: 2
  reset_every: 1000
  inner_steps: 1
  batch_size: 2
  trainable: encoder
  families: [openvla, openvla_oft]
  pi0_suites: [spatial, object]
  per_family: {openvla: {}, openvla_oft: {}, pi0: {}}   # one entry per family (dvc.yaml's defend deps)

transfer:
  source: spatial
  targets: [object]

ablation:
  suite: spatial
  area_fractions: [0.02]
  alpha1: [0.5]
