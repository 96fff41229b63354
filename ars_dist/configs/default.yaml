# The default: trains BipedalWalker-v3 from the zero policy and stops when a 100-episode check
# on the unmodified reward passes mean >= 310 with at most 2% falls (above gymnasium's 300, so
# the walker keeps a margin on unseen seeds) and then passes again on 100 other episodes, or at
# 25 M env steps. A run calls the check at every cheap evaluation above 310, so one check alone
# passes on a lucky draw: 4 of the 7 walkers that passed it in V1's validation missed its bar on
# 100 other episodes; with the confirmation, 2 of the 6 that passed in V2's did. How we chose
# every number, and what it gives over seeds 0-9: docs/calibration.md (this is its candidate
# WZHRBTK: WZHRBT, the default before it, with the env's torque charge doubled in training from
# phase 2; WZHRBT is WZHRB with a rougher grass in phase 2's training episodes, WZHRB is WZHR
# with a bias in the linear policy, WZHR is WZH with a deadline on phase 2, and WZH is WZ with
# half the directions from phase 2).
#
# The policy has a bias (policy_bias): a = theta[:, :24] (s - mean) / std + theta[:, 24], so a
# gait can hold an offset (a knee that carries the body) directly; without it the policy acts 0
# at the mean of every state the run has seen.
#
# Phase 0 learns to walk on a per-step clipped reward ([-1, 1]: a fall costs -1, not -100, so
# falling is not worse than standing still, the trap the raw reward sets), h 32, b 16,
# alpha 0.04, v 0.03, 1200-step training episodes: the onset that made the shipped walker's
# ancestor, and gaits that spend little on torque. When the cheap 10-episode evaluation first
# shows a walker (mean >= 100), phase 1 trains on the unmodified reward (a fall costs -100
# again) with 1000-step training episodes, which pay for covering ground fast, and a larger
# noise (v 0.05), with which runs reached 280 sooner. From an evaluation of 280, phase 2 trains on
# full-length episodes with a smaller step (0.02) and noise (0.03), and half the directions (h 16,
# b 8: a step of 16 goes about as far as one of 32 there, at half the env steps), still on the
# unmodified reward, so the walker learns to stop falling before anything else: a walker that
# still trips in 5-10% of episodes is hard to repair later. There the update weighs the returns
# winsorized at 3 robust stds below the iteration's median: a perturbation that falls on one
# terrain counts as a bad episode, not as the -100 that would take over the step or, through
# sigma, shrink it (benchmarks/direction_signal.py measures both). Its training episodes run on
# grass 1.5 times as rough (terrain_roughness: the random slope steps of the terrain scaled;
# evaluations and checks run the real course): the walkers that miss the bar fall in 3-10% of
# real episodes, too rarely for a step of 16 directions to see, and in about 30% on the rougher
# grass (benchmarks/gait.py --terrain-roughness 1.5). Its training reward also charges the
# torque once more (action_cost 0.028, the env's own charge per unit of |torque|, so twice it in
# all): WZHRBT's seed-5 walker reached the flag and missed the bar on its torque, 52.4 where the
# solved seeds' walkers spent 47-48 (benchmarks/gait.py). From 310, phase 3 puts a fall
# at -10 (from V2; winsorized, a fall weighs as the floor whatever it costs, so it changes
# little): a walker that reaches the flag scores ~364 less the env's torque charge
# (benchmarks/gait.py shows the account), and the last points are torque.
# A run that has not reached an evaluation of 280 (phase 2) within 9 M env steps of its start
# restarts (deterministically, with new draws) from zero, at most 3 times: under WZH the seeds
# whose phase 1 was slow to reach 280 were the ones that failed, and over seeds 0-9 the new
# attempts solved two of the three seeds that restart.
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
