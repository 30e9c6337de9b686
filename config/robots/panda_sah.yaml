# A mobile manipulator for graspselect with a 7-DOF arm: a Franka Emika Panda (panda/panda.urdf,
# written from Franka's published DH table and joint limits) on a box-shaped mobile base, the
# Schunk Anthropomorphic Hand on the Panda flange (panda_link8). Paths are relative to this file;
# lengths in metres, angles in radians (rpy) or degrees (rpy_deg).
arm:
  urdf: panda/panda.urdf
  base_link: panda_link0
  flange_link: panda_link8
  # 7 joints, 6 pose constraints: damped least squares finds a solution, Ipopt then spends the
  # redundancy on the distance from the joint limits (README, "Redundant arms")
  ik: ipopt
hand:
  yaml: ../../hands/sah/hand.yaml
  # palm (SAH wrist frame: fingers +z, palm side +x) on the flange: fingers along the flange z
  mount:
    position: [0, 0, 0]
    rpy_deg: [0, 0, 0]
mobile_base:
  # the base frame is on the floor, x forward; the footprint box is checked against the scene
  # (1 cm ground clearance); its top is at 0.61 m, below the table top
  footprint:
    size: [0.6, 0.5, 0.6]
    position: [0, 0, 0.31]
  # panda_link0 on top of the box, 0.15 m ahead of its centre
  arm_mount:
    position: [0.15, 0, 0.61]
    rpy_deg: [0, 0, 0]
allowed_collisions: {}
