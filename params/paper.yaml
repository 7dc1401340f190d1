# The paper's protocol: every task of the four suites. Run: cp params/paper.yaml params.yaml && dvc repro
suites: [spatial, object, goal, long]
tasks: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]

env:
  image_size: 224
  render_size: 224
  render:
    multisampling: false
    reflections: false
    shadows: true
    skybox: true
    offscene_spotlights: false   # a spotlight whose cone misses the scene (lights nothing seen)

collect:
  demos_per_task: 50       # as the official LIBERO datasets
  max_attempts_per_task: 100
  noise_scale: 0.05
  joint_noise: 0.02        # the arm starts off home, as in LIBERO's init states (and its human demos)
  seed: 0
  workers: 2
  extra_attempts: 0.15     # a wave asks for ceil(missing * 1.15) attempts per task: fewer waves on 2 workers

expert:
  inits: 50
  seed: 0
  workers: 2

train:
  families: [openvla, openvla_oft, pi0]
  base: {steps: 20000, batch_size: 32, lr: 3.0e-4, warmup_steps: 500}
  finetune: {steps: 10000, batch_size: 32, lr: 1.0e-4, warmup_steps: 200}
  finetune_openvla: {steps: 10000, batch_size: 32, lr: 1.0e-4, warmup_steps: 200}
  finetune_all: {steps: 40000, batch_size: 32, lr: 1.0e-4, warmup_steps: 200}   # pi0's, on four suites
  seed: 0
  threads: 2
  log_every: 100
  augment: true
  vit_patch_size: null
  random_shift_pixels: null
  models: {openvla: {}, openvla_oft: {}, pi0: {}}  # the families' own designs; params.yaml's overrides (openvla_oft proprio dropout,
                           # openvla wrist camera, chunk, previous-token noise, expected readout) are what our small
                           # victims needed to read their cameras and solve the tasks

evaluate:
  episodes_per_task: 50    # the paper: 10 tasks x 50 episodes x 3 seeds
  seeds: [0, 1, 2]
  workers: 2
  executor: local
  ray_address: null
  max_steps: null

attack:
  alpha1: 0.8
  tau: 0.07
  step_size: 0.00784313725490196
  iterations: 50000        # the paper's T
  inner_steps: 1
  batch_size: 16
  area_fraction: 0.05
  seed: 0
  device: cuda             # falls back to cpu when no GPU is present

baselines:
  methods: [uada, upa]
  uada: {iterations: 2000, inner_steps: 50, batch_size: 8, lr: 2.0e-3, warmup_steps: 20, geometry: true}
  upa: {iterations: 2000, inner_steps: 50, batch_size: 8, lr: 2.0e-3, warmup_steps: 20, geometry: true}

defense:
  alpha2: 0.5
  lr: 1.0e-5
  iterations: 50000
  reset_every: 1000
  inner_steps: 1
  batch_size: 16
  trainable: encoder
  families: [openvla, openvla_oft]
  pi0_suites: [spatial, object, goal, long]
  per_family: {openvla: {}, openvla_oft: {}, pi0: {}}   # one entry per family (dvc.yaml's defend deps)

transfer:
  source: spatial
  targets: [object, goal, long]

ablation:
  suite: spatial
  area_fractions: [0.02, 0.04, 0.08, 0.10]
  alpha1: [0.0, 0.2, 0.5, 1.0]
