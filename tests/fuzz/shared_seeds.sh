#!/bin/sh
# Seeds from the reference meshes beside the clone (../shared/meshes, meshes/README.md), read in
# place and never copied into the repository: each small malformed OBJ of assimp's test models,
# prefixed with the mesh_import_fuzz selector byte 0 (OBJ, cloth), written to the run's scratch
# corpus $2. Nothing happens when $1 is absent.
shared="$1"
out="$2"
[ -d "$shared/assimp" ] || exit 0
for f in "$shared"/assimp/*.obj; do
  [ -f "$f" ] && [ "$(wc -c < "$f")" -le 4096 ] || continue
  { printf '\000'; cat "$f"; } > "$out/shared_$(basename "$f")"
done
