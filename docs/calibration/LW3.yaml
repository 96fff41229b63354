# Probe: WZ's last mile (phases 2 and 3 from an evaluation of 280: the unmodified reward,
# full-length episodes, alpha 0.02, v 0.03, winsorized returns at 3 robust stds, the fall at -10
# from an evaluation of 310, a passed check confirmed), for runs that --init from a walker.
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
fitness: winsorized
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
