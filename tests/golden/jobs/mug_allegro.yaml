# Golden job: Allegro hand on the shipped mug (numeric finger IK, 4 fingers, no coupling), small enough for CI. Its list is tests/golden/mug_allegro.csv;
# scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/allegro/hand.yaml
object: ../../../objects/mug.yaml
frames: surface
surface_points: 60
rolls: 8
# the paper's ranking (3.6.3) pinned, and no quality floor
ranking: paper
min_epsilon: 0
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: mug_allegro
  formats: [csv, yaml]
  scenes: 0
