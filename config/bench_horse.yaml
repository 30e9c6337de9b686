# The paper's headline run (3.6.4): SAH hand, the horse statuette, about 5000 grasp frames.
# The paper found 163 grasps in < 5 min on one 2 GHz core. Used by scripts/bench.sh.
hand: ../hands/sah/hand.yaml
object: ../objects/horse.yaml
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
  dir: ../out/bench_horse
  name: horse_sah
  scenes: 1
