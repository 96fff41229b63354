# Probe base: W0 with V2's confirmation (a passed check must pass again on 100 other episodes).
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
