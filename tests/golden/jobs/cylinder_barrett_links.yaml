# Golden job: Barrett hand on the shipped cylinder (surface frames, link contacts), small enough for CI.
# Its list is tests/golden/cylinder_barrett_links.csv; scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/barrett/hand.yaml
object: ../../../objects/cylinder.yaml
frames: surface
surface_points: 80
rolls: 8
contacts: links
# motions planned: the can (7 cm) is wider than the open tips' cage (2.6 cm), so the hand slides
# on from the side between the thumb and the fingers (docs/method.md, "The way in and out"); 11 of
# the 28 force-closure grasps get a way in
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: cylinder_barrett_links
  formats: [csv, yaml]
  scenes: 0
