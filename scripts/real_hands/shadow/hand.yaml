# written by graspgen hand-init from shadow.urdf: check it with
#   graspgen hand-info init.yaml
# then edit: the finger order (thumb first), each tip sphere (tip_offset in the tip link's frame, tip_radius),
# the open rest, and the pairs to allow
name: shadowhand_motor
urdf: shadow.urdf
palm_link: rh_palm
workspace_margin: 5%
fingers:
  - {name: rh_thdistal, tip_link: rh_thdistal, tip_offset: [0.0001339, 0.0005686, 0.02625], tip_radius: 0.009396}
  - {name: rh_ffdistal, tip_link: rh_ffdistal, tip_offset: [4.552e-05, 0.0004803, 0.02482], tip_radius: 0.007286}
  - {name: rh_mfdistal, tip_link: rh_mfdistal, tip_offset: [4.552e-05, 0.0004803, 0.02482], tip_radius: 0.007286}
  - {name: rh_rfdistal, tip_link: rh_rfdistal, tip_offset: [4.552e-05, 0.0004803, 0.02482], tip_radius: 0.007286}
  - {name: rh_lfdistal, tip_link: rh_lfdistal, tip_offset: [4.552e-05, 0.0004803, 0.02482], tip_radius: 0.007286}
rest:  # open
  rh_FFJ4: 0
  rh_LFJ5: 0
  rh_MFJ4: 0
  rh_RFJ4: 0
  rh_THJ5: -1.0471975511965976
  rh_FFJ3: 0
  rh_LFJ4: -0.3490658503988659
  rh_MFJ3: 0
  rh_RFJ3: 0
  rh_THJ4: 0
  rh_FFJ2: 0
  rh_LFJ3: 0
  rh_MFJ2: 0
  rh_RFJ2: 0
  rh_THJ3: 0.20943951023931953
  rh_FFJ1: 0
  rh_LFJ2: 0
  rh_MFJ1: 0
  rh_RFJ1: 0
  rh_THJ2: -0.69813170079773179
  rh_LFJ1: 0
  rh_THJ1: 0
