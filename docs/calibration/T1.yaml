tensorboard: false
# M3 with the update weighing directions by the centered ranks of the iteration's returns
# (`fitness: ranks`) from phase 1 on, where falls cost -100 again: one fall then counts as one
# worst return instead of swamping the iteration's few points of speed. Phase 0 is M3's, so a
# run matches M3's bit for bit until it walks.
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
  - when_eval_above: 310
    fall_penalty: -10.0
