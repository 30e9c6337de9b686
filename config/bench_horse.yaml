# The paper's headline job (3.6.4: SAH hand, the horse statuette, about 5000 grasp frames) with
# graspgen's defaults: frames from the surface (640 chords x 8 rolls), fingertip contacts, the
# contact-patch sharp-edge distance and the 70 deg force-ellipsoid threshold; one thread.
# Used by scripts/bench.sh; config/bench_horse_grid.yaml is the paper's own set-up.
hand: ../hands/sah/hand.yaml
object: ../objects/horse.yaml
frames: surface
surface_points: 640
rolls: 8
seed: 1
threads: 1
output:
  dir: ../out/bench_horse
  name: horse_sah
  scenes: 1
