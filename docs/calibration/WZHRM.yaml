# WZHRM: WZHR (the eighth default) with WZHM1P's momentum: 0.75 in phase 1 only (from an
# evaluation of 100 to one of 280), the paper's step before and after it. WZHM1P is the same on
# WZH, whose keys let it fork WZ's states at phase 1 (see calibration.md); this is the candidate
# as it would ship, with WZHR's deadline on phase 2.
# Its validation over seeds 0-9 (calibration.md, "WZHRM over seeds 0-9") reached 280 later on
# every seed where phase 1 lasted and moved the median the wrong way: not kept.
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
restart_env_steps: 9000000
restart_phase: 2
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
