# written by graspgen hand-init from robotiq_2f_85.urdf: check it with
#   graspgen hand-info init.yaml
# then edit: the finger order (thumb first), each tip sphere (tip_offset in the tip link's frame, tip_radius),
# the open rest, and the pairs to allow
name: robotiq_arg2f_85_model
urdf: robotiq_2f_85.urdf
palm_link: robotiq_arg2f_base_link
workspace_margin: 5%
fingers:
  - {name: left_inner_finger_pad, tip_link: left_inner_finger_pad, tip_offset: [0, 0, 0.007301], tip_radius: 0.01145}
  - {name: right_inner_finger_pad, tip_link: right_inner_finger_pad, tip_offset: [0, 0, 0.007301], tip_radius: 0.01145}
rest:  # open
  finger_joint: 0
allowed_collisions:  # these collide in every sampled configuration
  - [left_inner_knuckle, left_inner_finger]
  - [right_inner_knuckle, right_inner_finger]
