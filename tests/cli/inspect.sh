#!/usr/bin/env bash
# End-to-end test of `graspgen inspect` and `graspgen make-object`:
# good meshes and descriptors (exit 0, the known counts printed, samples PLY consistent),
# a missing file, broken meshes and a bad descriptor (exit 2, the message names the file).
# usage: bash inspect.sh BIN_DIR SOURCE_DIR
set -u
bin="$1/graspgen"
src="$2"
source "$(dirname "$0")/common/check.sh"

# 1. a shipped descriptor: the box has 12 sharp edges and is closed
"$bin" inspect "$src/objects/box.yaml" >"$tmp/box.out" 2>"$tmp/box.err"
check "box exit 0" test $? -eq 0
check "box closed" contains "$tmp/box.out" "closed: yes"
check "box 12 sharp edges" contains "$tmp/box.out" "sharp edges (> 80 deg): 12 (12 dihedral"
check "box 12 triangles" contains "$tmp/box.out" "triangles: 12"

# 2. make-object, then inspect the mesh file with a target size and a samples PLY
"$bin" make-object cylinder "$tmp/cyl.obj" --radius 0.5 --height 2 --segments 32 >"$tmp/make.out" 2>&1
check "make-object exit 0" test $? -eq 0
"$bin" inspect "$tmp/cyl.obj" --target-size 0.12 --step 0.01 --samples-ply "$tmp/cyl.ply" >"$tmp/cyl.out" 2>"$tmp/cyl.err"
check "cylinder exit 0" test $? -eq 0
check "cylinder scaled to 0.12" contains "$tmp/cyl.out" "size 0.060000 x 0.060000 x 0.120000 m"
check "cylinder 64 rim edges" contains "$tmp/cyl.out" "sharp edges (> 80 deg): 64"
n_out=$(sed -n 's/^surface samples: \([0-9]*\).*/\1/p' "$tmp/cyl.out")
n_ply=$(sed -n 's/^element vertex \([0-9]*\)$/\1/p' "$tmp/cyl.ply")
check "ply has the samples ($n_out = $n_ply)" test -n "$n_out" -a "$n_out" = "$n_ply"
check "ply has the score field" contains "$tmp/cyl.ply" "property double curvature_score"
check "ply has normals" contains "$tmp/cyl.ply" "property double nx"

# 3. a missing file
"$bin" inspect "$tmp/nothing.stl" >"$tmp/miss.out" 2>"$tmp/miss.err"
check "missing exit 2" test $? -eq 2
check "missing names the file" contains "$tmp/miss.err" "$tmp/nothing.stl"

# 4. broken meshes: a NaN coordinate; only degenerate faces
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n' >"$tmp/nan.obj"
"$bin" inspect "$tmp/nan.obj" >"$tmp/nan.out" 2>"$tmp/nan.err"
rc=$?
check "nan exit 2 (got $rc)" test $rc -eq 2
check "nan names the file" contains "$tmp/nan.err" "$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n' >"$tmp/flat.obj"
"$bin" inspect "$tmp/flat.obj" >"$tmp/flat.out" 2>"$tmp/flat.err"
rc=$?
check "degenerate exit 2 (got $rc)" test $rc -eq 2
check "degenerate names the file" contains "$tmp/flat.err" "$tmp/flat.obj"
printf 'this is not a mesh\n' >"$tmp/junk.stl"
"$bin" inspect "$tmp/junk.stl" >"$tmp/junk.out" 2>"$tmp/junk.err"
check "junk exit 2" test $? -eq 2
check "junk names the file" contains "$tmp/junk.err" "$tmp/junk.stl"

# 5. a descriptor with an unknown key: file and line
printf 'mesh: %s\ncolour: red\n' "$src/objects/box.obj" >"$tmp/bad.yaml"
"$bin" inspect "$tmp/bad.yaml" >"$tmp/bad.out" 2>"$tmp/bad.err"
check "bad descriptor exit 2" test $? -eq 2
check "bad descriptor names file and line" contains "$tmp/bad.err" "$tmp/bad.yaml:line 2"

# 6. an open mesh is reported, not refused
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n' >"$tmp/open.obj"
"$bin" inspect "$tmp/open.obj" --step 0.2 >"$tmp/open.out" 2>"$tmp/open.err"
check "open mesh exit 0" test $? -eq 0
check "open mesh not closed" contains "$tmp/open.out" "closed: no"
check "open mesh boundary" contains "$tmp/open.out" "4 boundary edges"

# 7. the shipped generated meshes are what make-object writes today (byte for byte)
"$bin" make-object box "$tmp/box.obj" --size 0.06 0.06 0.10 >/dev/null 2>&1
check "objects/box.obj regenerates" cmp -s "$tmp/box.obj" "$src/objects/box.obj"
"$bin" make-object cylinder "$tmp/cylinder.obj" --radius 0.035 --height 0.12 --segments 64 >/dev/null 2>&1
check "objects/cylinder.obj regenerates" cmp -s "$tmp/cylinder.obj" "$src/objects/cylinder.obj"
"$bin" make-object sphere "$tmp/sphere.obj" --radius 0.04 --subdivisions 4 >/dev/null 2>&1
check "objects/sphere.obj regenerates" cmp -s "$tmp/sphere.obj" "$src/objects/sphere.obj"
"$bin" make-object mug "$tmp/mug.obj" >/dev/null 2>&1
check "objects/mug.obj regenerates" cmp -s "$tmp/mug.obj" "$src/objects/mug.obj"
"$bin" make-object teapot "$tmp/t.obj" >/dev/null 2>"$tmp/kind.err"
check "unknown kind exit 2" test $? -eq 2

if [ $fail -ne 0 ]; then
  for f in "$tmp"/*.err; do echo "== $f"; cat "$f"; done
fi
exit $fail
