# WZHRBT0: WZHRBT (the tenth default) with phase 1 from the first evaluation above 0, not 100.
# Phase 0 trains on the clipped reward, where a fall costs -1: it teaches a walker to cover
# ground, not to stop falling, and the evaluation of 100 that ends it (on the unmodified reward,
# where a fall costs -100) needs a walker that rarely falls. Over WZHRBT's 26 attempts the first
# evaluation above 0 came 0-2.9 M env steps before the first of 100 (seed 7's first attempt:
# 3.44 M against 6.34 M; seed 218's: 4.63 M against 6.99 M; both then missed the deadline on
# phase 2). An evaluation above 0 is a walker that makes progress: standing still scores below 0.
# A screen from zero on seeds 211, 213-215, 218 and 219: phase 1 began sooner on all six and
# two solved sooner, but 218 was lost to its restart's new draws; not validated (docs/calibration.md).
tensorboard: false
policy_bias: true
num_directions: 32
top_directions: 16
step_size: 0.04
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
  - when_eval_above: 0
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
    terrain_roughness: 1.5
  - when_eval_above: 310
    fall_penalty: -10.0
