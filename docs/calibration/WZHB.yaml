# WZHB: WZH (the seventh default) with every direction in phase 1's step (top_directions 32 of
# h 32; b 16 before and after). benchmarks/step_quality.py measured, from the states at which
# WZHR's phase 1 began on seeds 0-2, the share of a step that is signal at 0.036-0.053 with b 16
# and 0.071-0.074 with b 32, the same env steps an iteration. Based on WZH, not WZHR, so that it
# forks WZ's states at phase 1 (as WZHM1 does). Not kept: its steps are 0.54 times as long, and
# from WZ's slow onsets on calibration seeds 202 and 204 it did worse than WZ in 5 M env steps
# (best evaluations 198.5 and 187.7 against 230.0 and 265.5; docs/calibration.md, WZHB).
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
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
