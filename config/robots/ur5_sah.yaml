# A mobile manipulator for graspselect: a UR5 on a box-shaped mobile base, the Schunk
# Anthropomorphic Hand on the UR5 tool flange. Paths are relative to this file; lengths in
# metres, angles in radians (rpy) or degrees (rpy_deg).
arm:
  urdf: ur5/ur5.urdf
  base_link: base_link      # = the UR DH base frame (z up)
  flange_link: tool0        # = the UR DH flange frame
  ik: ur                    # closed form (all 8 branches); "numeric" works for any 6/7-DOF chain
  dh: [0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823]   # d1 a2 a3 d4 d5 d6 (UR5)
hand:
  yaml: ../../hands/sah/hand.yaml
  # palm (SAH wrist frame: fingers +z, palm side +x) in the tool flange frame: the fingers point
  # along the flange z axis, the palm faces the flange x axis
  mount:
    position: [0, 0, 0]
    rpy_deg: [0, 0, 0]
mobile_base:
  # the base frame is on the floor, x forward; the footprint box is checked against the scene
  # (1 cm ground clearance)
  footprint:
    size: [0.6, 0.5, 0.7]
    position: [0, 0, 0.36]
  # arm base_link on top of the box, 0.1 m ahead of its centre: arm base height 0.71 m
  arm_mount:
    position: [0.1, 0, 0.71]
    rpy_deg: [0, 0, 0]
# link pairs never checked against each other (none needed for this arm: see ur5.urdf)
allowed_collisions: {}
