# Golden job: SAH hand on the shipped box, small enough for CI. Its list is tests/golden/box_sah.csv;
# scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/sah/hand.yaml
object: ../../../objects/box.yaml
frames: grid
positions: 12
orientations: 72
# the paper's pipeline, pinned: its ranking (3.6.3) and no quality floor
ranking: paper
min_epsilon: 0
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: box_sah
  formats: [csv, yaml]
  scenes: 0
