# Default profile: what `dvc repro` runs on a 2-core CPU machine. params/paper.yaml: the paper's protocol.
# Every key is checked on load (edpa/config.py): an unknown key, a wrong type or a value out of range
# stops the stage with one line naming the key.

suites: [spatial, object, goal, long]   # LIBERO-Spatial, -Object, -Goal, -Long (= libero_10)
tasks: [0, 1, 2]                        # task indices used in every suite and every later stage

env:
  image_size: 64           # frames the policies see (both cameras); benchmarks/train_throughput.py: 3x faster than 128
  render_size: 128         # camera resolution: demos record it (as LIBERO's datasets); policies get it area-resized
  render:                  # LIBERO default is all true; see benchmarks/env_throughput.py
    multisampling: false
    reflections: false
    shadows: true
    skybox: true
    offscene_spotlights: false   # a spotlight whose cone misses the scene (lights nothing seen)

collect:
  demos_per_task: 20       # successful demos kept per task (new seeded placements, never the eval states)
  max_attempts_per_task: 40
  noise_scale: 0.05        # seeded noise on the expert's actions / waypoints
  joint_noise: 0.0         # rad, std of the arm's start pose around home. LIBERO's init states carry 0.02 (robosuite's
                           # default); 0.0 keeps the demos DVC has. On goal (openvla, fine-tuned from the current base)
                           # 0.02 gave 9/30 clean, as 0.0 did, and 30 demos per task with it 9/30 too (session 42,
                           # reports/runs/2026-12-23c-goal-drawer/)
  seed: 0
  workers: 2               # one simulator per process
  extra_attempts: 0.15     # a wave asks for ceil(missing * 1.15) attempts per task: fewer waves on 2 workers

expert:                    # stage expert@<suite>: the expert's own success, as an oracle policy (no rendering)
  inits: 50                # on LIBERO's fixed init states 0..inits-1 of every task in `tasks`
  seed: 0
  workers: 2

train:
  families: [openvla, openvla_oft, pi0]
  base:                    # all suites' demos: the analogue of the pretrained checkpoint
    steps: 1500
    batch_size: 32
    lr: 3.0e-4
    warmup_steps: 100
  finetune:                # one suite's demos, starting from the base (pi0's all-suite one: finetune_all)
    steps: 1800            # 600 steps at lr 1e-4: openvla_oft 5/30 clean on spatial; 1800 at 3e-4: 25/30
    batch_size: 32         # (reports/runs/2026-12-16e-finetune-recipe/); ~16 min per victim here
    lr: 3.0e-4
    warmup_steps: 50
    suite_steps:           # as finetune_openvla's: long's 13,956 demo frames got 4.1 passes at 1,800 steps and
      long: 4300           # openvla_oft solved 0/30 clean long episodes; 4,300 steps (9.9 passes): 9/30 (session 43,
                           # reports/runs/2026-12-24-oft-long-budget/)
  finetune_openvla:        # openvla's per-suite fine-tune. The one-step arg-max victim: 1800 steps 7/30 clean on spatial,
    steps: 1800            # 5400 9/30 (session 14); the chunked victim with the expected readout: 22/30 at 1800
    batch_size: 32
    lr: 3.0e-4
    warmup_steps: 50
    suite_steps:           # long's 13,956 demo frames got 4.1 passes at 1,800 steps (spatial's 5,887: 9.8) and its
      long: 4300           # victim solved 1/30 clean episodes (session 34); 4,300 steps give it 9.9 passes
  finetune_all:            # pi0's one fine-tune on every suite (34,872 demo frames). 7,200 steps (6.6 passes) solved
    steps: 14400           # 13 / 14 / 2 / 4 of 30 clean episodes on spatial / object / goal / long; 14,400 (13.2
    batch_size: 32         # passes, as the per-suite victims' ~10): 17 / 15 / 8 / 10, goal and long each 6 / 0 paired,
                           # p = 0.031 (session 44, reports/runs/2026-12-24b-pi0-budget/); 80 min here
    lr: 3.0e-4
    warmup_steps: 50
  seed: 0
  threads: 2
  log_every: 50
  augment: true            # random-shift augmentation of the frames (DrQ-style pad and crop)
  vit_patch_size: null     # ViT patch side in px for every family; null = 16 (64 px frame = 4x4 tokens)
  random_shift_pixels: 4   # largest shift in px, every family (null = 8, the families' 128 px default); at 64 px,
                           # 8 px (12.5% of the frame) left a camera-only openvla_oft at 0/15, 4 px gave 6/15;
                           # pi0's EDPA failure 43% -> 97% (random 27% -> 43%); but the proprio-fed openvla_oft
                           # 13/15 -> 1/15 clean (reports/runs/2026-12-13-random-shift/)
  models:                  # per-family config overrides, e.g. {openvla: {backbone_depth: 6}}; one entry per family
                           # ({} = the family's defaults): each train_base stage depends on its own entry
    pi0: {}
    # Without it openvla_oft replays the demos from proprio and ignores both cameras (2/30 clean, reliance
    # 0.005 / 0.015); with it 15/30, reliance 0.05 / 0.08, EDPA 76.7% vs random 46.7% (reports/runs/
    # 2026-12-13-random-shift/openvla_oft-proprio-dropout/). A deviation from OFT, which has no such dropout.
    openvla_oft: {proprio_dropout: 0.5}
    # From the agent view alone openvla solved 0/30 spatial episodes even on 50 demos per task (it closes the
    # gripper above the bowl); with the wrist image as a second set of image tokens, 7/30 (reports/runs/
    # 2026-12-14-openvla-wrist/). A deviation from OpenVLA, which sees the third-person view only.
    # bin_label_sigma (soft targets over neighbouring bins) left at 0: sigma 4 bins gave 4/30 clean on spatial at
    # 1,800 steps, the one-hot victim 9/30 at 5,400 (reports/runs/2026-12-17b-openvla-soft-targets/).
    # random_erasing_prob (Random Erasing, a noise rectangle of 2-10% of the frame) left at 0: at 0.5 the spatial
    # victim solved 6/30 clean episodes (6/30 without it on the same demos) and a random patch still failed 93.3% (96.7%)
    # (reports/runs/2026-12-20-openvla-random-erasing/).
    # chunk: 8 actions (56 tokens, executed open-loop), previous_token_noise: 1.0 (every teacher-forced previous
    # token replaced by a random bin, so no token leans on the ones before it), action_decoding: expected (the
    # softmax-weighted mean bin of the six arm dimensions, the gripper's arg-max bin): spatial, 30 paired episodes,
    # base on spatial's demos, 1,800 fine-tune steps (reports/runs/2026-12-21-openvla-chunk/, 2026-12-21b-openvla-
    # readout/): this victim 22/30 clean, the same weights read by arg-max 6/30 (p = 1.5e-4); one action per step
    # with the readout 2/30 (noise 0) and 11/30 (noise 1.0), both p <= 0.001 against it; chunk 8 by arg-max 2/30.
    # Deviations from OpenVLA (one action per step, arg-max tokens); the 7 tokens per step and the 256 bins stay.
    openvla: {wrist_camera: true, chunk: 8, previous_token_noise: 1.0, action_decoding: expected}

evaluate:
  episodes_per_task: 10    # episode i starts from LIBERO's fixed init state i
  seeds: [0]
  workers: 2
  executor: local          # or ray: the same episodes as Ray tasks (README: running on a cluster)
  ray_address: null        # null = a local Ray with `workers` CPUs; "auto" joins this machine's cluster
  max_steps: null          # null = each suite's protocol limit (220/280/300/520); a number only for smoke runs

attack:                    # EDPA, the paper's Sec. 3
  alpha1: 0.8
  tau: 0.07
  step_size: 0.00784313725490196   # 2/255
  iterations: 300          # paper: 50,000
  inner_steps: 1
  batch_size: 16
  area_fraction: 0.05      # 50x50 on 224x224 -> 28x28 on 128x128
  seed: 0
  device: cpu

baselines:                 # white-box, on openvla (Wang et al., 2024)
  methods: [uada, upa]
  uada: {iterations: 100, inner_steps: 5, batch_size: 8, lr: 2.0e-3, warmup_steps: 10, geometry: true}
  upa: {iterations: 100, inner_steps: 5, batch_size: 8, lr: 2.0e-3, warmup_steps: 10, geometry: true}

defense:                   # adversarial fine-tuning of the visual encoder (Algorithm 1)
  alpha2: 0.5
  lr: 1.0e-5
  iterations: 300
  reset_every: 1000
  inner_steps: 1
  batch_size: 16
  trainable: encoder
  families: [openvla, openvla_oft]   # per-suite victims (the paper defends openvla only; issue: all three)
  pi0_suites: [spatial, object, goal, long]   # pi0 has one victim, pi0-all, defended per suite
  # openvla's chunked victim at the shared 300 iterations, lr 1e-5: EDPA 76.7 -> 86.7% (no protection); at 3,000
  # iterations, lr 1e-4: EDPA 76.7 -> 43.3% (11 / 1 paired, p = 0.006), clean 26.7 -> 30.0%, adaptive EDPA 86.7%
  # (spatial, 30 episodes; reports/runs/2026-12-21c-openvla-defense-budget/). ~23 min per suite here.
  # openvla's K = 4 inner EDPA steps (the paper's K is 1; params/paper.yaml keeps it): on four own-chain victims, 120
  # paired episodes, EDPA 100 -> 77.5% vs K = 1's 85.0% (4 / 13, p = 0.049), adaptive 84.2 vs 93.3% (3 / 14, p =
  # 0.013), clean 46.7 vs 48.3% (13 / 15, p = 0.85); 28-31 min per suite vs 15-17 (reports/runs/2026-12-25e-*/four_suites.txt).
  per_family:              # one entry per family ({} = the shared fields): defend@<family> depends on its own entry
    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 4}
    openvla_oft: {}
    pi0: {}

transfer:                  # cross-dataset: EDPA patches made on `source`, evaluated on `targets`
  source: spatial
  targets: [object, goal, long]

ablation:                  # EDPA patch size and alpha1 sweeps (the paper's Figs. on patch size and alpha1)
  suite: spatial           # the default profile sweeps one suite; the paper averages over four
  area_fractions: [0.02, 0.04, 0.08, 0.10]
  alpha1: [0.0, 0.2, 0.5, 1.0]   # plus attack.alpha1 (0.8) from the main cells
