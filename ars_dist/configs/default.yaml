# The default: trains BipedalWalker-v3 from the zero policy and stops when a 100-episode check
# on the unmodified reward passes mean >= 310 with at most 2% falls (above gymnasium's 300, so
# the walker keeps a margin on unseen seeds), or at 25 M env steps. How we chose every number,
# and what it gives over seeds 0-9: docs/calibration.md.
#
# Phase 0 learns to walk on a per-step clipped reward ([-1, 1]: a fall costs -1, not -100, so
# falling is not worse than standing still, the trap the raw reward sets), with a large noise
# and a floor of 0.3 on the observation std so the lidar weights are not amplified ~27x.
# When the cheap 10-episode evaluation first shows a walker (mean >= 100), phase 1 trains on
# the unmodified reward (a fall costs -100 again) with 32 directions, a smaller step and noise,
# and 1000-step training episodes, which pay for covering ground fast. From an evaluation of
# 300, phase 2 trains on full-length episodes with a fall at -10: a walker that reaches the flag
# scores ~364 less the env's torque charge, and these episodes let it lower that charge, which
# lifted the last mile past 310 in calibration (benchmarks/gait.py shows the account).
# A run that has not begun to walk within 3 M env steps restarts (deterministically) from zero.
num_directions: 16
top_directions: 8
step_size: 0.04
noise_std: 0.06
reward_clip: 1.0
max_episode_steps: 1200
obs_std_floor: 0.3
check_mean: 310
check_max_falls: 0.02
restart_env_steps: 3000000
max_restarts: 3
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 100
    reward_clip: null
    num_directions: 32
    top_directions: 16
    step_size: 0.02
    noise_std: 0.03
    max_episode_steps: 1000
  - when_eval_above: 300
    fall_penalty: -10.0
    max_episode_steps: null
