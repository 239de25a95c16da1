#!/usr/bin/env bash
# Builds the seed corpora fuzz/corpus/<target>/ (not committed): small valid files of every
# format, made here with the cager CLI from a tiny synthetic animation (an octahedron moving
# inside a tetrahedral cage), plus the small files of ../shared/data (64 KiB at most each; larger
# ones slow every execution down and teach the fuzzer nothing the small ones do not).
# Seeds only start the search: libFuzzer adds what it finds to the same folders.
# Needs cargo (builds the CLI in the main target folder), perl and base64 (coreutils).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
DATA=$ROOT/../shared/data
CORPUS=$ROOT/fuzz/corpus
MAX_SEED=65536

# CAGER=path/to/cager uses that binary instead of building one.
if [ -z "${CAGER:-}" ]; then
  cargo build -q --locked -p cager-cli
  CAGER=${CARGO_TARGET_DIR:-$ROOT/target}/debug/cager
fi

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

# The animation: 4 frames of an octahedron (6 vertices) whose top vertex rises, as OBJ, OFF and
# ascii PLY; the cage: a tetrahedron around it.
mkdir -p obj off ply
for k in 0 1 2 3; do
  top=$(perl -e "printf '%.3f', 0.5 + $k / 20")
  verts="0.5 0 0
-0.5 0 0
0 0.5 0
0 -0.5 0
0 0 $top
0 0 -0.5"
  tris="0 2 4
2 1 4
1 3 4
3 0 4
2 0 5
1 2 5
3 1 5
0 3 5"
  {
    sed 's/^/v /' <<<"$verts"
    awk '{ print "f", $1 + 1, $2 + 1, $3 + 1 }' <<<"$tris"
  } >"obj/f_000$k.obj"
  {
    echo "OFF"
    echo "6 8 0"
    echo "$verts"
    sed 's/^/3 /' <<<"$tris"
  } >"off/f_000$k.off"
  {
    printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n'
    printf 'property float z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n'
    echo "$verts"
    sed 's/^/3 /' <<<"$tris"
  } >"ply/f_000$k.ply"
done
printf 'v 2 2 2\nv 2 -2 -2\nv -2 2 -2\nv -2 -2 2\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n' >cage.obj

"$CAGER" fit --frames obj --cage cage.obj -o tiny.cager >/dev/null
"$CAGER" compress tiny.cager --frames obj -o tiny.cgz >/dev/null
"$CAGER" compress tiny.cager --frames obj -o tiny_bounded.cgz --max-error 1% >/dev/null
"$CAGER" compress --frames obj --cage cage.obj -o tiny_frames.cgz >/dev/null
for ext in pc2 mdd glb; do
  "$CAGER" reconstruct tiny.cager -o "mesh.$ext" >/dev/null
  "$CAGER" export-cages tiny.cager -o "cage.$ext" >/dev/null
done
# Binary little-endian PLY: what cager writes for a .ply output, here a blended pose.
"$CAGER" interp tiny.cager --keys 0,3 --weights 0.5,0.5 -o pose.ply >/dev/null

# The same GLB as a .gltf with its buffer in a base64 data: URI.
gltf_from_glb() {
  local glb=$1 json bin
  json=$(perl -e 'local $/; my $d = <STDIN>; my ($jl) = unpack("V", substr($d, 12, 4));
    my $j = substr($d, 20, $jl); $j =~ s/\s+$//; print $j' <"$glb")
  bin=$(perl -e 'local $/; my $d = <STDIN>; my ($jl) = unpack("V", substr($d, 12, 4));
    my $o = 20 + $jl; my ($bl) = unpack("V", substr($d, $o, 4)); print substr($d, $o + 8, $bl)' \
    <"$glb" | base64 -w0)
  sed "s|\"buffers\":\[{|\"buffers\":[{\"uri\":\"data:application/octet-stream;base64,$bin\",|" \
    <<<"$json"
}
gltf_from_glb mesh.glb >mesh.gltf
gltf_from_glb cage.glb >cage.gltf

# A two-frame MD2 of the tetrahedron (Quake II layout: 68-byte header, triangles, frames).
perl -e '
  my ($nv, $nt, $nf) = (4, 4, 2); my $fs = 40 + 4 * $nv;
  my $tris = 68; my $frames = $tris + 12 * $nt; my $end = $frames + $fs * $nf;
  print pack("a4 l<16", "IDP2", 8, 64, 64, $fs, 0, $nv, 0, $nt, 0, $nf,
             68, 68, $tris, $frames, $end, $end);
  for my $t ([0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]) { print pack("v6", @$t, @$t) }
  for my $k (0 .. $nf - 1) {
    print pack("f<6 a16", 0.1, 0.1, 0.1 + $k / 100, -1, -1, -1, "frame$k");
    print pack("C4", @$_, 0) for [0, 0, 0], [20, 0, 0], [0, 20, 0], [0, 0, 20];
  }' >tiny.md2

# A big-endian binary PLY (the writer only makes little-endian ones).
perl -e '
  print "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\n",
        "property double y\nproperty double z\nelement face 4\n",
        "property list uchar uint vertex_indices\nend_header\n";
  print pack("d>3", @$_) for [0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1];
  print pack("C N3", 3, @$_) for [0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3];' >be.ply

# The viewer's save body: selector byte m - 1 = 3 (the tetrahedron), then F x m x 3 f32 LE.
{ printf '\x03'; tail -c $((4 * 4 * 12)) cage.pc2; } >save_tet.bin

seed() { # target file...
  local dir=$CORPUS/$1
  shift
  mkdir -p "$dir"
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le $MAX_SEED ] || continue
    cp "$f" "$dir/seed_$(basename "$(dirname "$f")")_$(basename "$f")"
  done
}
shopt -s nullglob
seed obj obj/*.obj cage.obj mesh.rest.obj "$DATA"/cages/*.obj "$DATA"/pairs/*/cage.obj
seed off off/*.off "$DATA"/meshes/*.off
seed ply ply/*.ply pose.ply be.ply
seed md2 tiny.md2 "$DATA"/md2/*.md2
seed pc2 mesh.pc2 cage.pc2 "$DATA"/thirdparty/*/*.pc2
seed mdd mesh.mdd cage.mdd "$DATA"/thirdparty/*/*.mdd
seed gltf mesh.glb cage.glb mesh.gltf cage.gltf "$DATA"/thirdparty/gltf*/*.gl*
seed cager_file tiny.cager
seed cgz tiny.cgz tiny_bounded.cgz tiny_frames.cgz
seed view_save save_tet.bin
for d in "$CORPUS"/*/; do
  echo "$(basename "$d"): $(find "$d" -type f | wc -l) files"
done
