// stage: hand
