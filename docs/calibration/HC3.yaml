# Hardcore probe HC3: the `hardcore` recipe (the fall at -100) with a charge on the actions in
# training (`action_cost` 0.05 per unit of the action's L1 norm, on top of the env's 0.028) and
# full-length (2000-step) training episodes. The warm run learnt not to fall by stepping in
# place before the first obstacle, which costs it ~47 of torque over an episode
# (docs/hardcore.md); with stepping in place charged about three times as much, standing still
# where it stops is the cheaper way not to fall, and the progress it made before keeps a mean
# above zero. Evaluation stays on Hardcore's unmodified reward.
#   python -m ars_dist.run --config docs/calibration/HC3.yaml --seed 0 --workers 1 --out runs/hardcore/HC3_s0
env_id: BipedalWalkerHardcore-v3
init: pretrained:BipedalWalker-v3_last_mile
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
action_cost: 0.05
max_episode_steps: null
iterations: 5000
max_env_steps: 10000000
