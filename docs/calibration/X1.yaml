# Probe: M3's last mile (W0: the unmodified reward, full-length episodes, v 0.03, the fall at
# -10 from an evaluation of 310) with phase 1's step kept (alpha 0.04, not 0.02), for runs that
# --init from a walker on a plateau: is the last mile slow because its steps are small?
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
