# Probe: LW3 (WZ's last mile, for runs that --init from a walker) with a larger noise, v 0.04:
# on WZ's seed-6 walker the step's direction repeats across terrains at a cosine of 0.43
# winsorized against 0.30 at v 0.03 (benchmarks/direction_signal.py --sets 4 --noise V).
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.04
fitness: winsorized
check_mean: 310
check_max_falls: 0.02
confirm_episodes: 100
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 310
    fall_penalty: -10.0
