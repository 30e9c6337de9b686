# The default graspgen job: the Schunk Anthropomorphic Hand on a mug with a handle.
# Run it with:  build/bin/graspgen config/default.yaml
# Paths are relative to this file. Angles in degrees, lengths in metres.
hand: ../hands/sah/hand.yaml
object: ../objects/mug.yaml

# grasp frames (paper 3.1): positions on a grid in the object's bounding box x orientations of
# the incremental SO(3) grid (72 = its first resolution)
positions: 64
orientations: 72

# finger workspace spheres (paper 3.4, Algorithm 1)
k_max: 40
r_min: 0.004

# contact filters (paper 3.6.1); sharp_edge_distance defaults to the fingertip width
force_ellipsoid_angle_deg: 60
sharp_edge_angle_deg: 80

# stability (paper 3.6.2): point contacts with friction
friction: 0.5
cone_edges: 8
min_contacts: 3

seed: 1
threads: 0          # 0 = every core

output:
  dir: ../out/default
  name: mug_sah
  formats: [csv, yaml]
  scenes: 3         # PLY scenes of the 3 best grasps
