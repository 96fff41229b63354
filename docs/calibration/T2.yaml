tensorboard: false
# T1 with the ranks in phase 1 only: from an evaluation of 280 the update weighs the returns
# again, so a fall's -100 dominates the iteration (phase 2) and the fall at -10 lets ARS
# compare the torque (phase 3), as in M3. A run matches T1's bit for bit until phase 2.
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
    max_episode_steps: 1000
    fitness: ranks
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    fitness: returns
  - when_eval_above: 310
    fall_penalty: -10.0
