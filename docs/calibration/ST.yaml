# ST: the default (V2) with the step normalized by the std of the 2b selected rewards (Mania et
# al.'s ARS) instead of all 2h (the study's) from its last mile (phase 2, an evaluation of 280,
# on). In the last mile a perturbed walker falls in a few of an iteration's 64 episodes; one
# fall's -100 among returns a few points apart raises the std of all 2h rewards ~10x, so an
# iteration whose selected directions did not fall takes a step ~10x smaller than its
# (reliable) differences warrant. Until phase 2 a run is V2's own, bit for bit.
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
    sigma_rewards: top
  - when_eval_above: 310
    fall_penalty: -10.0
