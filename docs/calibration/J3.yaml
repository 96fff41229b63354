tensorboard: false
num_directions: 16
top_directions: 8
step_size: 0.04
noise_std: 0.06
reward_clip: 1.0
max_episode_steps: 1200
obs_std_floor: 0.3
check_mean: 310
check_max_falls: 0.02
restart_env_steps: 6000000
restart_phase: 2
max_restarts: 3
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 100
    reward_clip: null
    num_directions: 32
    top_directions: 16
    step_size: 0.02
    noise_std: 0.03
    max_episode_steps: 1000
    action_cost: 0.056
  - when_eval_above: 300
    fall_penalty: -10.0
    max_episode_steps: null
