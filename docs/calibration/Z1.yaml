# The default (V2) with a posture cost from the start: 0.5 x the hull angle squared off every
# training step (BipedalWalker charges a lean only by its change; the default's walkers lean
# 0.6-0.7 rad, the shipped last-mile walker 0.05).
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
- when_eval_above: 310
  fall_penalty: -10.0
hull_angle_cost: 0.5
