# Golden job: SAH hand on the shipped mug (surface frames, fingertip contacts), small enough for CI.
# Its list is tests/golden/mug_sah.csv; scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/sah/hand.yaml
object: ../../../objects/mug.yaml
frames: surface
surface_points: 80
rolls: 8
# the paper's ranking (3.6.3) pinned, and no quality floor
ranking: paper
min_epsilon: 0
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: mug_sah
  formats: [csv, yaml]
  scenes: 0
