# written by graspgen hand-init from allegro.urdf: check it with
#   graspgen hand-info init.yaml
# then edit: the finger order (thumb first), each tip sphere (tip_offset in the tip link's frame, tip_radius),
# the open rest, and the pairs to allow
name: allegro_hand_right
urdf: allegro.urdf
palm_link: palm_link
workspace_margin: 5%
fingers:
  - {name: link_15.0_tip, tip_link: link_15.0_tip, tip_offset: [0, 0, 0], tip_radius: 0.012}
  - {name: link_3.0_tip, tip_link: link_3.0_tip, tip_offset: [0, 0, 0], tip_radius: 0.012}
  - {name: link_7.0_tip, tip_link: link_7.0_tip, tip_offset: [0, 0, 0], tip_radius: 0.012}
  - {name: link_11.0_tip, tip_link: link_11.0_tip, tip_offset: [0, 0, 0], tip_radius: 0.012}
allowed_collisions: [[palm_link, link_13.0]]  # overlap by design (hand-info: 131 of 200, also at rest)
rest:  # open
  joint_0.0: 0
  joint_12.0: 0.26300000000000001
  joint_4.0: 0
  joint_8.0: 0
  joint_1.0: 0
  joint_13.0: 0
  joint_5.0: 0
  joint_9.0: 0
  joint_2.0: 0
  joint_14.0: 0
  joint_6.0: 0
  joint_10.0: 0
  joint_3.0: 0
  joint_15.0: 0
  joint_7.0: 0
  joint_11.0: 0
