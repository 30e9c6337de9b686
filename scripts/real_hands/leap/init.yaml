# written by graspgen hand-init from robot.urdf: check it with
#   graspgen hand-info init.yaml
# then edit: the finger order (thumb first), each tip sphere (tip_offset in the tip link's frame, tip_radius),
# the open rest, and the pairs to allow
name: onshape
urdf: robot.urdf
palm_link: palm_lower_left
workspace_margin: 5%
fingers:
  - {name: thumb_fingertip, tip_link: thumb_fingertip, tip_offset: [-0.000555, -0.04866, -0.01418], tip_radius: 0.01381}
  - {name: fingertip, tip_link: fingertip, tip_offset: [-0.0006109, -0.03882, 0.01253], tip_radius: 0.0136}
  - {name: fingertip_2, tip_link: fingertip_2, tip_offset: [-0.0006109, -0.03882, 0.01253], tip_radius: 0.0136}
  - {name: fingertip_3, tip_link: fingertip_3, tip_offset: [-0.0006109, -0.03882, 0.01253], tip_radius: 0.0136}
rest:  # open
  1: 0
  13: 0
  5: 0
  9: 0
  0: 0
  12: -2.0939999999999999
  4: 0
  8: 0
  2: 0
  14: 0
  6: 0
  10: 0
  3: 0
  15: 0
  7: 0
  11: 0
