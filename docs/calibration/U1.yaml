# M3 from its phase 1 on (U0) with one change in phase 1 only, undone at 280: fall_penalty: -30.0
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
max_episode_steps: 1000
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
fall_penalty: -30.0
phases:
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    fall_penalty: null
  - when_eval_above: 310
    fall_penalty: -10.0
