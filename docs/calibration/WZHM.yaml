# WZHM: WZHR (the eighth default) with momentum 0.75 in every phase: theta moves by an
# exponential average of the ARS steps (velocity <- 0.75 velocity + 0.25 step), so a step is as long
# as alpha makes it while the part of it that changes from one iteration to the next (the
# terrains' draw: the step's direction repeats across terrains at a cosine of 0.33-0.56) is
# averaged over about 7 iterations.
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.04
momentum: 0.75
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: 1200
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
restart_env_steps: 9000000
restart_phase: 2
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
