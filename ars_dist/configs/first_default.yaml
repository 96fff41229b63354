# The first default, which trained the walker that shipped first (`python -m ars_dist.run
# --config first_default --seed 0` reproduces it; `last_mile` made the shipped last-mile walker
# from it). It solves seed 0 (at iteration 290, 14.1 M env steps) but not seeds 1 and 2
# (docs/calibration.md); `default` replaces it.
# Phase 1 learns to walk on a per-step clipped reward ([-1, 1]: a fall costs -1, not -100).
# Phase 2, from iteration 194, trains on the unmodified reward with a smaller step and
# 1000-step training episodes. Evaluation always uses the unmodified reward.
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: 1200
iterations: 1000
phases:
  - from_iteration: 194
    step_size: 0.02
    reward_clip: null
    max_episode_steps: 1000
