# Golden job: SAH hand on the shipped mug (surface frames, link contacts: power grasps), small enough for CI.
# Its list is tests/golden/mug_sah_links.csv; scripts/update-goldens.sh regenerates it on purpose.
hand: ../../../hands/sah/hand.yaml
object: ../../../objects/mug.yaml
frames: surface
surface_points: 40
rolls: 8
contacts: links
seed: 3
threads: 2
output:
  dir: ../../../out/golden
  name: mug_sah_links
  formats: [csv, yaml]
  scenes: 0
