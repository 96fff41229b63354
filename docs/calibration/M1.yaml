tensorboard: false
# first_default's phase 0 (h 32, b 16, alpha 0.04, v 0.03, clipped reward, 1200-step episodes,
# no std floor), its phase 1 begun by the evaluation instead of at iteration 194, then last_mile.
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: 1200
check_mean: 310
check_max_falls: 0.02
restart_env_steps: 6000000
max_restarts: 3
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 100
    reward_clip: null
    step_size: 0.02
    max_episode_steps: 1000
  - when_eval_above: 280
    fall_penalty: -10.0
    max_episode_steps: null
