# WZHM1P: WZHM1 with momentum in phase 1 only: from an evaluation of 280 on, WZH's last mile
# (the paper's step). From WZHM1's state at phase 2 on calibration seed 202, whose last mile under
# WZHM1 had not passed by 16 M env steps (8.5 M of it).
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: 1200
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
restart_env_steps: 6000000
max_restarts: 3
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 100
    reward_clip: null
    max_episode_steps: 1000
    noise_std: 0.05
    momentum: 0.75
  - when_eval_above: 280
    step_size: 0.02
    momentum: 0.0
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
