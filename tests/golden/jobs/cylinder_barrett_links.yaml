# Golden job: Barrett hand on the shipped cylinder (surface frames, link contacts), small enough for CI.
# Its list is tests/golden/cylinder_barrett_links.csv; scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/barrett/hand.yaml
object: ../../../objects/cylinder.yaml
frames: surface
surface_points: 80
rolls: 8
contacts: links
# no motion planning: the Barrett's power grasps here hold the can between the palm and almost
# straight fingers, and no linear closing from an open pre-grasp (the list's motion contract) gets
# there without a distal link sweeping through the can: with motion.plan all 28 are dropped
motion: {plan: false}
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: cylinder_barrett_links
  formats: [csv, yaml]
  scenes: 0
