# The default (V2) with the posture cost of Z1 from the onset of walking (phase 1) on: phase 0
# is the default's, so a run walks at the default's iteration.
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
  hull_angle_cost: 0.5
- when_eval_above: 280
  step_size: 0.02
  max_episode_steps: null
  noise_std: 0.03
- when_eval_above: 310
  fall_penalty: -10.0
