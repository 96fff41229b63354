# WZHRBTA: WZHRBT (the tenth default) with a larger step in the last mile (alpha 0.03, not 0.02).
# WZHRBT's seed-5 walker climbs steadily, 283 -> 307 over 8.3 M env steps of phase 2 with no falls
# in its evaluations, and runs out of budget: a steady direction is one a larger step follows
# faster. A screen on seeds 5 and 7, forked at their phase 2: neither solved (docs/calibration.md).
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
    step_size: 0.03
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
    terrain_roughness: 1.5
  - when_eval_above: 310
    fall_penalty: -10.0
