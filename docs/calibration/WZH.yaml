# WZH: WZ (the sixth default) with half the directions in its last mile: from an evaluation of
# 280 on, h 16 and b 8 (WZ: 32 and 16), so an iteration there costs half the env steps. Twice
# the directions there (Y64) did not lift WZ's walkers off their plateaus, which suggests the
# last mile's steps are not limited by h. Until phase 2 a run is WZ's.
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
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
