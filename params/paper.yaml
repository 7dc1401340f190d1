# The paper's protocol: every task of the four suites. Run: cp params/paper.yaml params.yaml && dvc repro
suites: [spatial, object, goal, long]
tasks: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]

env:
  image_size: 224
  render:
    multisampling: false
    reflections: false
    shadows: true
    skybox: true

collect:
  demos_per_task: 50       # as the official LIBERO datasets
  max_attempts_per_task: 100
  noise_scale: 0.05
  seed: 0
  workers: 2
  oracle_inits: 50

train:
  families: [openvla, openvla_oft, pi0]
  base: {steps: 20000, batch_size: 32, lr: 3.0e-4, warmup_steps: 500}
  finetune: {steps: 10000, batch_size: 32, lr: 1.0e-4, warmup_steps: 200}
  seed: 0
  threads: 2
  log_every: 100
  augment: true
  models: {}

evaluate:
  episodes_per_task: 50    # the paper: 10 tasks x 50 episodes x 3 seeds
  seeds: [0, 1, 2]
  workers: 2
