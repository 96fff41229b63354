# WZHRBTS: WZHRBT (the tenth default) with a smoother training grass in phase 1 (an evaluation of
# 100 to 280): terrain_roughness 0.5, half the real course's slopes, then phase 2's 1.5 as in
# WZHRBT. The grass 1.5 times as rough in phase 1 (WZHRBTP) made phase 1 slower on all four seeds
# it was screened on; the walkers that miss the 9 M deadline are slow gaits, and an easier ground
# may let phase 1 find a faster one, with the last mile's rough grass for the falls. 0.5 was set
# before any run (the inverse dose, rounded). Screened as forks of WZHRBT's phase1.npz.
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
    terrain_roughness: 0.5
  - when_eval_above: 280
    step_size: 0.02
    max_episode_steps: null
    noise_std: 0.03
    fitness: winsorized
    num_directions: 16
    top_directions: 8
    terrain_roughness: 1.5
  - when_eval_above: 310
    fall_penalty: -10.0
