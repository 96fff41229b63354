# WZHRBT2: WZHRBT (the tenth default) with the last mile's training grass twice as rough, not
# 1.5 times: the one lever that shortened the last mile (WZHRBT), at a larger dose. WZHRBT did not
# rescue seeds 5 and 7, whose second attempts begin phase 2 at 16.3-16.6 M env steps; on grass 2.0
# times as rough their best walkers fall in 46-66% of episodes (`python benchmarks/gait.py
# benchmarks/carry/runs/time_to_solve/WZHRBT/runs/WZHRBT__seed5/best.npz
# benchmarks/carry/runs/time_to_solve/WZHRBT/runs/WZHRBT__seed7/best.npz --episodes 50 --terrain-roughness 2.0`).
# A screen on those two seeds, forked at their phase 2: neither solved (docs/calibration.md).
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
  - when_eval_above: 100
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
    terrain_roughness: 2.0
  - when_eval_above: 310
    fall_penalty: -10.0
