# Hardcore probe HC7: HC1 then HC5, as one run that does what the two runs did. HC6 (the bundled
# `hardcore`) switched to the unmodified reward at iteration 432 and went on from its latest
# state; HC5 started a new run from HC1's *answer* (its best cheap evaluation) and beat HC6 at the
# same 20 M env steps (-15.6 against -28.6). `from_answer: true` makes the phase such a new run:
# the answer's theta and observation statistics, seeds and evaluations counted from the phase's
# start as a new run's are (tests/test_schedule.py checks that it trains as the two runs do, bit
# for bit). So seed 0 of HC7 is HC1_s0_10M then HC5_s0_10M (answer check -15.6), and with
# --max-env-steps 30000000 HC5_s0 (-0.3).
# The rule, written before the runs: HC7 replaces HC6 as the bundled `hardcore` if, at HC6's
# 20 M env steps, the mean of its 100-episode checks over seeds 0-2 beats HC6's over seeds 0-1
# (-41.5), its seed 1 beats HC6's seed 1 (-54.4), and every seed walks (a mean share of the
# course, gait.py, of at least 0.15).
#   python -m ars_dist.run --config docs/calibration/HC7.yaml --seed 1 --workers 1 --out runs/hardcore/HC7_s1
#   python -m ars_dist.run --config docs/calibration/HC7.yaml --seed 2 --workers 1 --out runs/hardcore/HC7_s2
# Result (docs/hardcore.md): it does not pay. Seed 1 -54.6 (92% falls, 0.23 of the course),
# seed 2 -63.5 (89%, 0.20): the mean over seeds 0-2 -44.6; HC5's lead was seed 0's.
# Then 30 M env steps, as HC5_s0 went on to (-15.6 at 20 M, -0.3 at 30 M): is it the budget?
#   python -m ars_dist.run --resume runs/hardcore/HC7_s1 --max-env-steps 30000000   (and HC7_s2)
# The rule, written before the runs continued: the budget pays if at 30 M both seeds' checks
# beat their 20 M checks and their mean beats the 20 M mean (-59.05) by at least 10, each still
# walking (0.15 of the course). HC7 at 30 M replaces HC6 as the bundled `hardcore` if, besides,
# its mean over seeds 0-2 (seed 0: -0.3) beats HC6's -41.5 by at least 10.
# Result (docs/hardcore.md): the budget does not pay by that rule. Seed 2 gains (-18.9, 52%
# falls, 0.29 of the course: it falls less by standing before stumps), seed 1 does not (-55.1,
# 93%); their mean -37.0 (+22.0), over seeds 0-2 -24.8. The bundled `hardcore` stays HC6.
env_id: BipedalWalkerHardcore-v3
init: pretrained:BipedalWalker-v3_last_mile
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: null
iterations: 5000
max_env_steps: 20000000
phases:
  - from_iteration: 432
    from_answer: true
    reward_clip: null
    fitness: winsorized
