# Sourced by the benchmark scripts: the meshes of Debian's glmark2-data that none of the planner's
# stages was tuned on, as object descriptors scaled to graspable sizes.
# glmark2_objects DIR: writes DIR/cat.yaml (15 cm), DIR/asteroid_low.yaml (10 cm) and
# DIR/asteroid_high.yaml (8 cm); exits 2 naming the package when the meshes are missing.
glmark2_models=/usr/share/glmark2/models
glmark2_objects() {
  [ -d "$glmark2_models" ] || { echo "$0: no $glmark2_models (apt-get install glmark2-data)" >&2; exit 2; }
  printf 'mesh: %s\ntarget_size: 0.15\n' "$glmark2_models/cat.3ds" > "$1/cat.yaml"
  printf 'mesh: %s\ntarget_size: 0.10\n' "$glmark2_models/asteroid-low.3ds" > "$1/asteroid_low.yaml"
  printf 'mesh: %s\ntarget_size: 0.08\n' "$glmark2_models/asteroid-high.3ds" > "$1/asteroid_high.yaml"
}
