# grasp list written by graspgen 0.1.0; best grasp first
format: "graspgen-grasp-list/4"
header:
  program_version: "0.1.0"
  job: "job.yaml"
  hand: {name: "sah", yaml: "/h/hand.yaml", urdf: "/h/sah.urdf", digest: "abc"}
  object: {mesh: "/o/mug.obj", scale: 0.001}
  seed: 1
  parameters:
    positions: "64"
grasps:
  - rank: 1
    frame: 7
    palm_position: [0.1, 0.2, 0.3]
    palm_quaternion_wxyz: [1, 0, 0, 0]
    contact_count: 3
    curvature_quality: 0.5
    epsilon: 0.01
    joints: {j1: 0.1, j2: -0.2}
    fingers:
      - {finger: thumb, status: contact, position: [0, 0, 0], normal: [0, 0, 1], triangle: 42, curvature_score: 0.9}
      - {finger: fore, status: rest}
    motion:
      pregrasp: {j1: 0.05, j2: 0}
      squeeze: {j1: 0.12, j2: -0.25}
      approach: {direction: [0, 0, -1], distance: 0.05, backoff: 0.01, close_direction: [0, 1, 0]}
      retreat: {direction: [0, 0, 1], distance: 0.1}
