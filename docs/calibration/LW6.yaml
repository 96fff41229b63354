# Probe: LW3 (WZ's last mile, for runs that --init from a walker) with the winsorized floor
# twice as far below the median (winsor_k 6): WZK's last mile.
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
fitness: winsorized
winsor_k: 6.0
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
