# M3 with a larger noise in phase 1 (v 0.05 from the onset of walking, 0.03 again from an
# evaluation of 280): from the slow onsets of seeds 204 and 205 (U2, --init their M3 state at the
# onset) it reached 280 within 5 M env steps where M3's own phase 1 did not; not on seed 202.
tensorboard: false
num_directions: 32
top_directions: 16
step_size: 0.04
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: 1200
check_mean: 310
check_max_falls: 0.02
restart_env_steps: 6000000
max_restarts: 3
iterations: 5000
max_env_steps: 25000000
phases:
  - when_eval_above: 100
    reward_clip: null
    step_size: 0.04
    max_episode_steps: 1000
    noise_std: 0.05
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
  - when_eval_above: 310
    fall_penalty: -10.0
