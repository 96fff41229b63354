# WZHB2: WZHB (every direction in phase 1's step, b 32 of h 32) with phase 1's alpha 1.85 times
# WZH's (0.074 for 0.04), so that its steps are as long as b 16's: benchmarks/step_quality.py
# measured b 32's steps 0.54 times as long from WZHR's seed-1 state at phase 1, and their share
# of signal 0.072 against 0.053, so at the same length about 17% more of a step goes along the
# expected step. Based on WZH so that it forks WZ's states at phase 1. Not kept: from WZ's slow
# onsets on calibration seeds 202 and 204, best evaluations of 264.2 and 215.8 in 5 M env steps
# against WZ's 230.0 and 265.5, no 280 (docs/calibration.md, WZHB).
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
    top_directions: 32
    step_size: 0.074
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
