# Allegro hand (right), 16 DOF, no coupling. URDF written from FACTS.md numbers by
# make_allegro_urdf.py. Each finger has 4 joints for a 3-D fingertip position: redundant, so finger
# IK uses the numeric solver (no closed form). Thumb first.
name: allegro
urdf: allegro.urdf
palm_link: palm
workspace_margin: 5%
fingers:
  - name: thumb
    tip_link: thumb_link_15
    tip_offset: [0, 0, 0.0423]
    tip_radius: 0.012
    abduction_joint: joint_13
  - name: index
    tip_link: index_link_3
    tip_offset: [0, 0, 0.0267]
    tip_radius: 0.012
    abduction_joint: joint_0
  - name: middle
    tip_link: middle_link_7
    tip_offset: [0, 0, 0.0267]
    tip_radius: 0.012
    abduction_joint: joint_4
  - name: ring
    tip_link: ring_link_11
    tip_offset: [0, 0, 0.0267]
    tip_radius: 0.012
    abduction_joint: joint_8
