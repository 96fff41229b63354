env_id: BipedalWalker-v3
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
iterations: 5000
max_env_steps: 25000000
seed: 7
init: null
normalize_observations: true
obs_std_floor: 0.0
mirror: false
sigma_rewards: all
fitness: returns
winsor_k: 3.0
step_size_decay: 1.0
noise_std_decay: 1.0
max_episode_steps: 1200
rollouts_per_direction: 1
fall_penalty: null
reward_clip: 1.0
reward_shift: 0.0
action_cost: 0.0
hull_angle_cost: 0.0
replay_falls: 0
eval_every: 10
eval_episodes: 10
solve_threshold: 300.0
solve_episodes: 100
check_mean: 310.0
check_max_falls: 0.02
confirm_episodes: 100
stop_when_solved: true
restart_env_steps: 6000000
restart_phase: 1
max_restarts: 3
fast_env: true
directions_per_task: 1
tensorboard: false
phases:
- when_eval_above: 100.0
  reward_clip: null
  max_episode_steps: 1000
  noise_std: 0.05
- when_eval_above: 280.0
  step_size: 0.02
  max_episode_steps: null
  noise_std: 0.03
  fitness: winsorized
- when_eval_above: 310.0
  fall_penalty: -10.0
  noise_std: 0.04
- when_check_above: 300.0
  noise_std: 0.03
