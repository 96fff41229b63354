# WZHRBTP: WZHRBT (the tenth default) with its last mile's rougher training grass from phase 1
# (an evaluation of 100) on, not from phase 2 (280). The attempts that miss the 9 M deadline on
# phase 2 are slow in phase 1, and several of them fall in its evaluations; on the grass 1.5
# times as rough a fall is common enough for a step to see. The roughness is WZHRBT's own 1.5,
# not tuned. Phase 0 is WZHRBT's, so a run is WZHRBT's until phase 1 and is screened as forks of
# WZHRBT's phase1.npz.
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
    terrain_roughness: 1.5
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
