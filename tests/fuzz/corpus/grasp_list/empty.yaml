# grasp list written by graspgen 0.1.0; best grasp first
format: "graspgen-grasp-list/2"
header:
  program_version: "0.1.0"
  job: "job.yaml"
  hand: {name: "sah", yaml: "/h/hand.yaml", urdf: "/h/sah.urdf", digest: "abc"}
  object: {mesh: "/o/mug.obj", scale: 0.001}
  seed: 1
  parameters:
    positions: "64"
grasps: []
