# Schunk Anthropomorphic Hand (SAH), right hand. URDF written from FACTS.md numbers by
# make_sah_urdf.py (palm frame = the wrist frame of the first FACTS source; the second source's
# palm origin ~10 mm lower is not used). Fingers in planning order, thumb first.
name: sah
urdf: sah.urdf
palm_link: palm
# The thumb opposition joint is held at 90 deg for planning (as in the original LAAS planner):
# grasps are planned with the thumb opposed to the fingers; it is not an actuated joint of q.
fixed_joints:
  thumb_opposition: 1.5707963267948966
# Algorithm 1 samples the joints strictly inside limits reduced by 5 % of each range on both
# sides (paper: "bounds slightly reduced" to drop almost stretched fingers).
workspace_margin: 5%
fingers:
  - name: thumb
    tip_link: thumb_distal
    tip_offset: [0, 0.0295, 0]
    tip_radius: 0.013
    abduction_joint: thumb_abduction
  - name: fore
    tip_link: fore_distal
    tip_offset: [0, 0.0295, 0]
    tip_radius: 0.013
    abduction_joint: fore_abduction
  - name: middle
    tip_link: middle_distal
    tip_offset: [0, 0.0295, 0]
    tip_radius: 0.013
    abduction_joint: middle_abduction
  - name: ring
    tip_link: ring_distal
    tip_offset: [0, 0.0295, 0]
    tip_radius: 0.013
    abduction_joint: ring_abduction
