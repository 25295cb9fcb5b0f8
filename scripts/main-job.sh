#!/usr/bin/env bash
# Sets up and builds poplar, then runs the main job on the garden with defaults (results in out/garden/):
#   plan      equal weights, 100 random weights (seed 1) and the exact front; plan.json and front.png
#   export    the product for PRISM/Storm, the automaton and its preference graph as DOT
#   simulate  10^5 Box2D rollouts of the equal-weight policy; simulate.json
#   validate  the equal-weight policy and the front's vertices (at epsilon 1e-3), 10^4 Box2D rollouts each,
#             against the predictions; validation/report.{json,csv,md} and charts (exit 1 on FAIL)
#   render    rollout 0 as a video and the final frames of rollouts 0..11 as a contact sheet
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
poplar=build/tools/poplar
garden=scenarios/garden.yaml
out=out/garden
$poplar plan $garden --weights 0.25,0.25,0.25,0.25 --random 100 --seed 1 --front --out $out --plot $out/front.png
$poplar export $garden --format prism --what product --out $out
$poplar export $garden --format dot --out $out
$poplar simulate $garden --rollouts 100000 --out $out
$poplar validate $garden --weights 1,1,1,1 --front --front-epsilon 1e-3 --rollouts 10000 --out $out/validation
$poplar render $garden --rollout 0 --out $out/rollout-0.mp4
$poplar render $garden --grid 12 --out $out/sheet-0-11.png
