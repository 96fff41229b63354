# WZHN: WZH with a push of std 0.1 on every action of a training episode in its last phase
# (from an evaluation of 310; action_noise), the same pushes for theta + v delta and theta - v
# delta: a walker that falls in a few percent of episodes falls more often under the pushes, so
# the update sees more of what makes it fall. Until phase 3 a run is WZH's.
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
    action_noise: 0.1
