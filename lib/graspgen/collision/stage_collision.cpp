// stage: collision
