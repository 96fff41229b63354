# WZ: the default (V2) with the update on winsorized returns from its last mile (phase 2, an
# evaluation of 280, on): the returns below the iteration's median less 3 robust stds (1.4826
# MAD) are raised to that floor, so a fall counts as a bad episode of 3 stds instead of ~150
# points. benchmarks/direction_signal.py on the shipped walker: a pair's r+ - r- predicts
# another terrain's at 0.86 when neither side falls, and a selected pair with a fall carries
# 99% of the step, so the step's direction repeats from one set of terrains to the next with
# a mean cosine of 0.33 on the returns and 0.56 winsorized. Until phase 2 a run is V2's own.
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
  - when_eval_above: 310
    fall_penalty: -10.0
