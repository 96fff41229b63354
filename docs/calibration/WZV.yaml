# WZV: WZ (the sixth default) with a larger noise in its last mile: v 0.04 from phase 2 (an
# evaluation of 280) on, instead of 0.03. On WZ's seed-6 walker the step's direction repeats
# across terrains at a cosine of 0.43 winsorized at v 0.04 against 0.30 at 0.03 and 0.16 at 0.02
# (benchmarks/direction_signal.py --sets 4 --noise V), and from WZ's two unsolved walkers that
# fall (LWV, calibration.md) its checks fell less than LW3's. Until phase 2 a run is WZ's own.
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
    noise_std: 0.04
    fitness: winsorized
  - when_eval_above: 310
    fall_penalty: -10.0
