# Probe: W0 (M3's last mile: the unmodified reward, full-length episodes, alpha 0.02, v 0.03,
# the fall at -10 from an evaluation of 310) with 2 training episodes per side of each direction
# (r+ and r- their means), for runs that --init from a walker on a plateau. W1 found the spread of
# a plateau walker's returns to be its own falls on some terrains: two terrains per direction
# halve that noise in each direction's returns, at twice the env steps per iteration.
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
rollouts_per_direction: 2
check_mean: 310
check_max_falls: 0.02
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
