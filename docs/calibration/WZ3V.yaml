# WZ3V: WZ (the sixth default) with a larger noise, v 0.04, only in its last phase (an evaluation
# of 310, with the fall at -10), where its walkers rarely fall. From WZ's unsolved walkers that
# fall in ~5% of episodes, v 0.04 lowered the falls (LWV, calibration.md); from phase 2 on
# (WZV) it slowed the last mile on calibration seeds 200 and 201. Until phase 3 a run is WZ's.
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
