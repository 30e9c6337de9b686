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
# table_objects DIR GRASPGEN: the benchmark table's meshes nobody tuned on in DIR: glmark2's three,
# a 5 x 9 cm capsule made by GRASPGEN (capsule.yaml) and scripts/unseen_objects.py's six
table_objects() {
  glmark2_objects "$1"
  "$2" make-object capsule "$1/capsule.obj" --radius 0.025 --height 0.09 > /dev/null
  printf 'mesh: capsule.obj\nscale: 1.0\n' > "$1/capsule.yaml"
  /usr/bin/python3 scripts/unseen_objects.py "$1" > /dev/null
}
