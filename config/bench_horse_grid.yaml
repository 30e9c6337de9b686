# The paper's headline run (3.6.4) as the paper set it up: SAH hand, the horse statuette, about
# 5000 grasp frames on the bounding-box grid, the paper's 60 deg force-ellipsoid threshold and a
# sharp-edge distance of the fingertip width (26 mm). The paper found 163 grasps in < 5 min on one
# 2 GHz core. Used by scripts/bench.sh (paper reproduction figures).
hand: ../hands/sah/hand.yaml
object: ../objects/horse.yaml
frames: grid
positions: 70
orientations: 72
k_max: 40
r_min: 0.004
force_ellipsoid_angle_deg: 60
sharp_edge_angle_deg: 80
sharp_edge_distance: 0.026
friction: 0.5
cone_edges: 8
min_contacts: 3
seed: 1
threads: 1
output:
  dir: ../out/bench_horse_grid
  name: horse_sah_grid
  scenes: 1
