# WZHM1: WZH (the seventh default) with WZHM's momentum 0.75 from phase 1 on (an evaluation of
# 100): from zero, WZHM's momentum in phase 0 made the onset later on calibration seeds 200 and
# 201, so here it acts only once a walker exists. Based on WZH, not WZHR, so that it forks WZ's
# states at phase 1 (WZ and WZH agree until phase 2 and carry no phase-2 deadline).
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
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
