# WZHRB: WZHR (the eighth default) with a bias in the linear policy (policy_bias: theta gets a
# 25th column, an offset for each of the 4 actions, searched like every weight). The paper's
# policy acts theta (s - mean) / std, which is 0 at the mean observation: a gait's average torque
# can come only from where its states sit against the running mean of every state seen so far.
# With a bias the walker can hold an offset (a knee that carries the body, a posture) directly;
# it adds 4 weights to 96. Over seeds 0-9 it solved 8 (WZHR 8), the median seed at 11.85 M env
# steps (WZHR 12.81 M), and six of its answers held on fresh episodes (WZHR four): the ninth
# default.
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
  - when_eval_above: 310
    fall_penalty: -10.0
