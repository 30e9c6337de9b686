# Barrett BH8-282 (3 fingers, 4 actuated DOF). URDF written from FACTS.md numbers.
# Finger 3 (no spread) opposes fingers 1 and 2 and is planned first, as the thumb. The spread j11
# is shared by fingers 1 and 2 (j21 mimics it): the planner locks it once finger 1 is placed.
# Each finger has one flexion DOF: its fingertip reaches a surface (fingers 1, 2) or a curve
# (finger 3), not a volume; finger IK returns the least-squares configuration.
name: barrett
urdf: barrett.urdf
palm_link: palm
workspace_margin: 5%
fingers:
  - name: finger3
    tip_link: finger3_distal
    tip_offset: [0, 0, 0.04]
    tip_radius: 0.01
  - name: finger1
    tip_link: finger1_distal
    tip_offset: [0, 0, 0.04]
    tip_radius: 0.01
    abduction_joint: j11
  - name: finger2
    tip_link: finger2_distal
    tip_offset: [0, 0, 0.04]
    tip_radius: 0.01
    abduction_joint: j21
