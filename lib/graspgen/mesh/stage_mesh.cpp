// stage: mesh
