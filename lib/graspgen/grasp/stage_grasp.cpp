// stage: grasp
