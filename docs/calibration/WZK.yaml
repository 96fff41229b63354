# WZK: WZ with the floor twice as far below the median (winsor_k 6) from its last mile (phase
# 2, an evaluation of 280, on). In WZ's validation its slow last miles (seeds 8 and 9) and an
# unsolved seed (6) failed their checks on 2-19% falls: winsorized at 3 robust stds a fall
# weighs as a bad episode of a few tens of points whatever it costs. At 6 it weighs twice that,
# still a fraction of its ~150 points on the returns. Until phase 2 a run is V2's own.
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
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    winsor_k: 6.0
  - when_eval_above: 310
    fall_penalty: -10.0
