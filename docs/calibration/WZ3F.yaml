# WZ3F: WZ (the sixth default) with v 0.04 in its last phase only while the walker falls: from
# an evaluation of 310 the noise is 0.04 (WZ3V), and from the first full check of mean >= 300
# with at most 2% falls it is WZ's 0.03 again. From WZ's walkers that fall in ~5% of episodes,
# v 0.04 lowered the falls (LWV, calibration.md); on calibration seed 203, whose walker fell in
# 1% of its first check, WZ3V solved 2.4 M env steps later than WZ. A check at 310 that also
# passes 300 with few falls begins both phases at once: such a run is WZ's. Until phase 3 a
# run is WZ's.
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
    noise_std: 0.04
  - when_check_above: 300
    noise_std: 0.03
