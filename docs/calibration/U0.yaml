# Probe: M3 from its phase 1 on (the unmodified reward, alpha 0.04, 1000-step episodes), for
# runs that --init from an M3 run's state at its onset of walking (the start of its phase 1).
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
max_episode_steps: 1000
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
  - when_eval_above: 310
    fall_penalty: -10.0
