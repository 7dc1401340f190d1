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
