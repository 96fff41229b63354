# ST1: ST (the step normalized by the std of the 2b selected rewards, Mania et al.'s ARS) from
# the walker on (phase 1, an evaluation of 100, on): phase 1 trains on the unmodified reward, so
# its falls inflate the std of all 2h rewards as the last mile's do. Until phase 1 a run is
# V2's own, bit for bit.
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
    sigma_rewards: top
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
  - when_eval_above: 310
    fall_penalty: -10.0
