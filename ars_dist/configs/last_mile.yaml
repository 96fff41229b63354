# The last mile: fine-tunes a walker that already reaches the flag (start it with --init: a run
# dir, a checkpoint or 'pretrained') until a 100-episode check on the unmodified reward passes
# mean >= 310 with at most 2% falls, or for 3 M env steps. A walker that reaches the flag scores
# ~364 less the env's torque charge (python benchmarks/gait.py shows the account); full-length
# training episodes, with a fall at -10 instead of -100 (so that one trip of a perturbed
# episode does not drown the few points of torque ARS compares), let it lower that charge. From
# the walker that shipped before (first_default, seed 0: 304.4 over 100 episodes) it passed at
# 322.8 within 3.0 M env steps (docs/calibration.md, K0; docs/reproducing.md has the commands).
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
fall_penalty: -10.0
obs_std_floor: 0.1
check_mean: 310
check_max_falls: 0.02
iterations: 1000
max_env_steps: 3000000
