#!/bin/bash
# Same-machine speed: WZHR and WZHRB seed 9, 2 workers, one after the other, alone on the cores.
cd /work/main
for c in WZHR WZHRB; do
  .venv/bin/python -m ars_dist.run --config docs/calibration/$c.yaml --seed 9 --workers 2 --out runs/speed/${c}_s9 > runs/speed/${c}_s9.log 2>&1
done
