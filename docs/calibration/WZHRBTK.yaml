# WZHRBTK: WZHRBT (the tenth default) with the env's torque charge doubled in the last mile's
# training (action_cost 0.028, the env's own 0.028 per unit of |torque| again, from phase 2 on;
# evaluations and checks are on the unmodified reward). A walker that reaches the flag scores
# ~362 less its torque charge: WZHRBT's seed-5 walker reaches it in 19 of 20 episodes and spends
# 52.4 (1,436 steps), where the solved seeds 3, 8 and 9 spend 47-48 (`python benchmarks/gait.py
# RUN/best.npz ... --episodes 20`). The dose is the K028 probe's (the last-mile probes of the
# torque account), not tuned. As forks of WZHRBT's phase2.npz (its runs from zero: it changes
# nothing before phase 2) it solved 10 of seeds 0-9, the median seed at 8.97 M env steps
# (WZHRBT: 8, 9.27 M), and 10 of seeds 210-219 (9.52 M; WZHRBT 10, 9.79 M). Its 2-worker
# sweep over seeds 0-9 repeated the forks and took 6.9 minutes for the median seed: the
# eleventh default.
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
    terrain_roughness: 1.5
    action_cost: 0.028
  - when_eval_above: 310
    fall_penalty: -10.0
