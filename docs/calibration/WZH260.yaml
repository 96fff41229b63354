# WZH260: WZH with its last mile (phase 2) from an evaluation of 260 instead of 280. Phase 1's
# unclipped, 1000-step training with v 0.05 settles on some seeds at 250-279 for millions of env
# steps (WZ's seed 0 until 24.3 M, calibration seed 204 at ~260 from 6.7 M); this asks whether
# phase 2's smaller step, 1600-step episodes and winsorized returns take such a walker on sooner.
# Until an evaluation of 260 a run is WZ's.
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
  - when_eval_above: 260
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
  - when_eval_above: 310
    fall_penalty: -10.0
