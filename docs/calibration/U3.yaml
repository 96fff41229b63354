# M3 from its phase 1 on (U0) with one change in phase 1 only, undone at 280: top_directions: 8
num_directions: 32
step_size: 0.04
noise_std: 0.03
max_episode_steps: 1000
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
top_directions: 8
phases:
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    top_directions: 16
  - when_eval_above: 310
    fall_penalty: -10.0
