# WZHQ: WZH (the seventh default) with Q2's onset: phase 0 with h 16, b 8, v 0.06 and an
# observation-std floor of 0.3 (Q2 walked within 1.5 M env steps on 5 of 6 calibration seeds,
# WZ's phase 0 takes 2.2-5.4 M), then WZH's phases, phase 1 back at h 32 and b 16. The floor is
# not a phase key, so it holds in every phase. Q2's onset was left for M1's (the onset of the
# shipped walker's ancestor) when the pipelines after it stalled at 190-275 on seeds 200 and
# 202; the phases after the onset have changed since (v 0.05 in phase 1, winsorized returns and
# h 16 in the last mile).
tensorboard: false
num_directions: 16
top_directions: 8
step_size: 0.04
noise_std: 0.06
obs_std_floor: 0.3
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
    num_directions: 32
    top_directions: 16
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
