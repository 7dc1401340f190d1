cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
date
for a in 0.02 0.04 0.08 0.1; do
  dvc repro -s attack_area@openvla_oft-$a evaluate_area@openvla_oft-$a random_patch_area@openvla_oft-$a evaluate_random_area@openvla_oft-$a || echo FAIL oft area $a; date
done
for a in 0.02 0.04 0.08 0.1; do
  dvc repro -s random_patch_area_pi0@$a evaluate_random_area_pi0@$a || echo FAIL pi0 random area $a; date
done
for a in 0.02 0.04 0.08 0.1; do
  dvc repro -s random_patch_area@openvla-$a evaluate_random_area@openvla-$a || echo FAIL openvla random area $a; date
done
echo ALLDONE
