# WZ1: WZ (the update on returns winsorized at 3 robust stds below the median) from the walker
# on (phase 1, an evaluation of 100, on): phase 1 trains on the unmodified reward, and its
# perturbed walkers fall in 16-43 of an iteration's 64 episodes (V2's seed 0, whose phase 1
# took 21 M env steps from 100 to 280), so its steps are a fall's as the last mile's are.
# Until phase 1 a run is V2's own, bit for bit.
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
    fitness: winsorized
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
  - when_eval_above: 310
    fall_penalty: -10.0
