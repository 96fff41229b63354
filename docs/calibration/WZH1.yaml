# WZH1: WZH (WZ with h 16 and b 8 from an evaluation of 280) with h 16 and b 8 from phase 1
# on (an evaluation of 100): WZH's last miles went about as far an iteration with 16 directions
# as WZ's with 32, on half the env steps; this asks the same of phase 1, where most runs spend
# most of their env steps. Phase 0 is WZ's.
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
    num_directions: 16
    top_directions: 8
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
  - when_eval_above: 310
    fall_penalty: -10.0
