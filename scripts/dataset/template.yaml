# The template job of a dataset (scripts/dataset/Makefile): every key of a graspgen job except
# hand, object, output and cache_dir, which the Makefile sets per (object, hand). A per-object
# override (OVERRIDES/NAME.yaml) replaces the top-level keys it names.
frames: surface
surface_points: 640
rolls: 8
standoffs: [0.0]
contacts: fingertips
friction: 0.5
min_contacts: 3
seed: 1
