cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f pi0cells.sh > /dev/null; do sleep 20; done
date
for a in 0.0 0.2 0.5 1.0; do
  dvc repro -s attack_alpha1_pi0@$a evaluate_alpha1_pi0@$a || echo FAIL pi0 alpha1 $a; date
done
for f in openvla_oft openvla; do for a in 0.0 0.2 0.5 1.0; do
  dvc repro -s attack_alpha1@$f-$a evaluate_alpha1@$f-$a || echo FAIL $f alpha1 $a; date
done; done
for a in 0.02 0.04 0.08 0.1; do
  dvc repro -s attack_area_pi0@$a evaluate_area_pi0@$a || echo FAIL pi0 area $a; date
done
for a in 0.02 0.04 0.08 0.1; do
  dvc repro -s attack_area@openvla-$a evaluate_area@openvla-$a || echo FAIL openvla area $a; date
done
echo ALLDONE
