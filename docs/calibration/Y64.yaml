# Probe: W0 (M3's last mile) with h 64, b 32: Y2's env steps per iteration spent on twice the
# directions instead of twice the episodes per direction, the control that tells Y2's averaging
# from its larger batch.
tensorboard: false
num_directions: 64
top_directions: 32
step_size: 0.02
noise_std: 0.03
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
