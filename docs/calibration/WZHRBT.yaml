# WZHRBT: WZHRB (the ninth default) with a rougher grass in the training episodes of the last
# mile (terrain_roughness 1.5 from an evaluation of 280 on; evaluations and checks run the real
# course). On the real course the walkers that miss the bar fall in 3-10% of episodes, too rarely
# for a step of 16 directions to see. On grass 1.5 times as rough, WZHRB's seed-7 walker (4-10%
# falls in its checks) fell in 31 of 100 episodes and its seed-1 answer (0 of 100 fresh episodes
# on the real course) in 28 (`python benchmarks/gait.py
# benchmarks/carry/runs/time_to_solve/WZHRB/runs/WZHRB__seed7/best.npz
# benchmarks/carry/runs/time_to_solve/WZHRB/runs/WZHRB__seed1/solved.npz --episodes 100
# --terrain-roughness 1.5`), so a step meets several falls an iteration. The roughness was set
# before any run, from those fall rates alone. Over seeds 0-9 it solved 8 (WZHRB 8), the median
# seed at 9.27 M env steps (WZHRB 11.85 M), and seven of its answers held on fresh episodes
# (WZHRB six): the tenth default.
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
  - when_eval_above: 310
    fall_penalty: -10.0
