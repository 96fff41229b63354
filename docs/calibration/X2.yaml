# Probe: M3's last mile (W0: the unmodified reward, full-length episodes, alpha 0.02, v 0.03, the
# fall at -10 from an evaluation of 310) with the update on the best 8 of 32 directions (b 8, not
# 16), for runs that --init from a walker on a plateau: does a sharper selection find the
# directions that stop the falls?
tensorboard: false
num_directions: 32
top_directions: 8
step_size: 0.02
noise_std: 0.03
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
