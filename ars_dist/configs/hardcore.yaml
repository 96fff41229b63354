# The study's future work: BipedalWalkerHardcore-v3 (stumps, pits and stairs, 2000 steps) from
# the normal course's walker, in two phases (docs/hardcore.md has the runs that led here). A new
# run starts from the theta and observation statistics of the shipped last-mile walker
# (`init: pretrained:BipedalWalker-v3_last_mile`; `--init zero` runs the same recipe from the
# zero policy, the comparison docs/hardcore.md reports). Phase 0 clips each training step's
# reward to [-1, 1], so a fall costs -1 and ARS learns to cross obstacles rather than to stop
# before them (with the fall at -100 it learns to step in place: calibration/hardcore_first.yaml).
# From iteration 432 (10 M env steps) training takes the unmodified reward, the fall at -100,
# weighed with winsorized returns (a fall on one course counts as a bad episode, not as a -100
# that outweighs every crossing), so the walker keeps its crossings and falls less. Full
# 2000-step episodes throughout, 30 M env steps (at 20 M both seeds scored lower). The answer
# is the best policy of the cheap 10-episode evaluations, on Hardcore's own reward and limit;
# gymnasium's 300 is far out of reach, so the run goes to its env-step budget. Its seed-0
# answer ships as `pretrained:BipedalWalkerHardcore-v3`.
env_id: BipedalWalkerHardcore-v3
init: pretrained:BipedalWalker-v3_last_mile
num_directions: 32
top_directions: 16
step_size: 0.02
noise_std: 0.03
reward_clip: 1.0
max_episode_steps: null
iterations: 5000
max_env_steps: 30000000
phases:
  - from_iteration: 432
    reward_clip: null
    fitness: winsorized
