# Companion of bench_horse.yaml: SAH hand, the Stanford bunny, about 5000 grasp frames.
# Used by scripts/bench.sh for the per-stage split and peak memory on a denser mesh.
hand: ../hands/sah/hand.yaml
object: ../objects/bunny.yaml
frames: grid
positions: 70
orientations: 72
k_max: 40
r_min: 0.004
force_ellipsoid_angle_deg: 60
sharp_edge_angle_deg: 80
friction: 0.5
cone_edges: 8
min_contacts: 3
seed: 1
threads: 1
output:
  dir: ../out/bench_bunny
  name: bunny_sah
  scenes: 1
