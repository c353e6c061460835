#!/usr/bin/env bash
# Fetches graspdb's labelled set of real meshes into DEST (default ./real_meshes): 46 closed,
# consistently oriented meshes from Debian's libcgal-demo 5.5.1 (data/meshes, CC0 1.0 as
# distributed by CGAL; several originate in Stanford's, Sumner and Popovic's and AIM@SHAPE's
# data sets: attribute them) and the Stanford bunny from npm's bunny 1.0.1 (public domain),
# written as OFF. Every file is checked against the sha256 sum pinned below (a later Debian
# release could change them: the script then stops and says which file differs), and
# DEST/real.cla labels them in the PSB's class format with the project's own classes
# (examples/data/real.cla labels the bundled subset the same way).
#
# Needs apt-get (package lists updated), dpkg-deb, tar, sha256sum, npm and node; no root.
# Usage: examples/data/fetch-real-meshes.sh [DEST]
set -euo pipefail
DEST=${1:-real_meshes}
mkdir -p "$DEST"
DEST=$(cd "$DEST" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# sha256  file  class path
MANIFEST=$(cat <<'LIST'
5c7b9631f8c278c12b30c0eea0b72da871504674516daf7d7eaaf5fa4154224a  bull.off  animal/quadruped
058f6ce62635e5f86958adea9706a8dca3ebe4fae76a0d32b8318d107d40bda6  bear.off  animal/quadruped
b83c7ae380036e1c102afb15404d68f9bb4a62af2dbe8dfd120d1cfba40b53d0  bear_bis.off  animal/quadruped
9ac960a9fee27e6fcc6baaa2340260834625084ee20f4a97194212404e650a22  camel.off  animal/quadruped
1c5a25c3047fc6b14dd0c962d3562b1796671422ab4634f9d46f9f23814cd54a  cow.off  animal/quadruped
acca16a64f425dd705375ada71ed4cf046beb2a1a06629a3c2325bb0530475db  dino.off  animal/quadruped
661fdac29eca4b205e354da112b3cbfd08dcfae07df989234b71421e62521c96  diplodocus.off  animal/quadruped
be4e1ea68f5f840a3d2ada69d828222e76a57d9e25b21e19a9deacd3f2328e02  elephant.off  animal/quadruped
a170eed4ef33ef412a72b824d791f69ea59ee5f5a7c12dc1ae9077b6eb030650  refined_elephant.off  animal/quadruped
7f1229fd3de0b4fc0884bbbfbd056a57ff0cb0f7afd71b5168a84209cc585abb  elk.off  animal/quadruped
0fb444933884486a09eb4329a832f15ab792590f2a5bb75385d157e654ddbf5c  triceratops.off  animal/quadruped
ab651cb04955c161efaeb079035a1e5e1f0e0d1f816a2df67beaea68f393ff2b  bunny00.off  animal/quadruped
6f7f3ca1abc506569466b72f2f59d49493a284e7376d7a7e23c08115ec8cec4e  armadillo.off  figure
99396cceb6f97e9681545d5c718d4ed87da3ceb78d22afb0218d570e9f0a0873  homer.off  figure
9f04482c1028de539f02319c476d6c95141e9fbc389e9d469041ab63096de5d4  man.off  figure
cfcf1562726167ca704a091a8651bfd1d72f6eb96b4b2819321f0520721b35c7  hand.off  body_part
75d208fabf7a7b134cfcf2171bad68c331e3bff55309ffe38a01a7b31352fbc6  femur.off  body_part
5009b3400b73ef199b6ac9a24a27f4f76e1aa7b71d957a50cb6dcbe09868ff3b  anchor.off  mechanical_part
8d66f31c54745535811768ab1e04e580c441a6824a4a64e0accf241c3763adb7  anchor_dense.off  mechanical_part
01fc9017b44a803b1130f8f5d51f0c7d8bbfa27b908f5166c498fe21e57f2284  couplingdown.off  mechanical_part
edffb263f037b023757259befd5532fccb48bdc3c35a1da2e11e235a647bd050  fandisk.off  mechanical_part
afd1fda7ca6b7175945d329c365d18f52da50987b8957b58e6f1fb3c07f5555f  fandisk_large.off  mechanical_part
a412da1a4b90a1d018d44e0b06307ee692da4afd255975d2a93945e091098649  joint.off  mechanical_part
191a8cdfa3807e09d7dffb4bdc94dabe1231b4594001ca134100a9a32e996599  pinion.off  mechanical_part
f52e7546230062d30b1998e601bb5228f132cdfd81a1994433b7bffe50fc5d62  pinion_small.off  mechanical_part
8db85ca5041eef6d952e48f0553a25fddb42f237b80a37b7aff096b8df3aca32  rotor.off  mechanical_part
4bb13c727456322d90aa21cf5270de83bde77435ea1c77ab1e264e1e1800bed2  rotor_small.off  mechanical_part
84ec2367becf6994f96055fa88aaf3a00df1fdd84bd0fa615bdc043c9944b7b1  spool.off  mechanical_part
8ae52b6b325a05e0755983706ab55aba0f42d3ea0569dd29b33cdcb16c20f4c8  turbine.off  mechanical_part
333a41cbf5e30f2f675392adb7b0f7fb3f5919b39f15d2ae280830e662247925  cactus.off  plant
99fd008c5ba804d0d779501a8ef11b0784646504d8801b62a359cae768081ed0  knot.off  knot
13d9d2f3459189630680dad6a3b5528d5cc794967b791580a0e1f6642903d030  knot1.off  knot
6c90e93f1a966abd73847d40909a90c0b2067affdd471a27b50c2d4416142c06  knot2.off  knot
e673579960f3b25361bb5ea4bd9e520baa582994361b91abcbb303e1383b06a7  blob-closed.off  blob
ab217f67fefdf8a8e01563d09135f05ab02330064a3c0180570546887d01b7f1  blobby.off  blob
17e2f9b1f9385f6cb605ac3978b9ca3c64dcf7724517620534518e964cebce73  cube.off  primitive/box
5244c3f5f3eab5011aa44fd09d2702be91defbbee9b58e01e2aca4e9937c3c8a  cube-meshed.off  primitive/box
082e3da6cd66aef1d054c53675e1268016d8836095117990424d5b1398981b6f  sphere.off  primitive/sphere
18a485e58b82c1415886c908d499bb7ffc75800123c1587880c8d71fc1b3e5fb  geosphere.off  primitive/sphere
f78270e4a9a720b35c7706f588fc34aa49ac6f2d59b4c342c230754106877b6e  larger_sphere.off  primitive/sphere
a11a37ac10c4b917c8512f5631c12c4cbd545d7a8a33d06891ea9b7e94f16e30  sphere966.off  primitive/sphere
6f3271c0c9d8398c0ad1399230fa7f7fc1b20c90116d44b7ddbd2e5c42fb7470  ellipsoid.off  primitive/ellipsoid
201e70477156a4d18e2e662a3e8b12316d985838258a4589afb7e8f468717372  ellipe0.003.off  primitive/ellipsoid
087cb70c4a1f23a8a75271f8695f4f130ef189552627a5adeee34144235beeac  tetrahedron.off  polyhedron
e6945c7c61d9e8ff1bd81175c13c32b28b99a3c74ed7a05a4145e1ef577a3bbb  octahedron.off  polyhedron
a2e76fb48a977ca406945389e804bf43ad433e418abb920211215c80b1a52df6  icosahedron.off  polyhedron
cc3ecf02ab0d26a5b5ad01f1d3cf1a146ab437b6ab8c7ee2fe293cacddb1146d  bunny.off  animal/quadruped
LIST
)

cd "$TMP"
# 1) CGAL's sample meshes from the Debian package (downloaded, not installed).
apt-get download libcgal-demo >/dev/null
dpkg-deb -x libcgal-demo_*.deb deb
tar xzf deb/usr/share/doc/libcgal-dev/data.tar.gz data/meshes
# 2) The Stanford bunny: npm's bunny exports {positions, cells}; written as OFF.
npm pack --silent bunny@1.0.1 >/dev/null
mkdir -p bunny && tar xzf bunny-1.0.1.tgz -C bunny
node -e '
const fs = require("fs");
const m = require(process.argv[1]);
let s = `OFF\n${m.positions.length} ${m.cells.length} 0\n`;
for (const p of m.positions) s += p.join(" ") + "\n";
for (const c of m.cells) s += c.length + " " + c.join(" ") + "\n";
fs.writeFileSync(process.argv[2], s);' "$TMP/bunny/package/index.js" "$TMP/bunny.off"

# 3) Copy, check every sum, write the class file.
failed=0
while read -r sum file class; do
  if [[ $file == bunny.off ]]; then src=$TMP/bunny.off; else src=$TMP/data/meshes/$file; fi
  if [[ ! -f $src ]]; then echo "missing from the package: $file" >&2; failed=1; continue; fi
  got=$(sha256sum "$src" | cut -d' ' -f1)
  if [[ $got != "$sum" ]]; then echo "sha256 mismatch: $file (got $got)" >&2; failed=1; continue; fi
  cp "$src" "$DEST/$file"
done <<<"$MANIFEST"
[[ $failed == 0 ]] || { echo "some meshes differ from the pinned ones; $DEST is incomplete" >&2; exit 1; }

# The PSB format: header, counts, then each class (parents first, parent 0 at the root) with
# its model ids (file stems), a blank line after each class.
awk '
{ stem = $2; sub(/\.off$/, "", stem); n = split($3, seg, "/"); parent = "0"
  for (i = 1; i <= n; ++i) {
    if (!(seg[i] in seen)) { seen[seg[i]] = 1; order[++classes] = seg[i]; up[seg[i]] = parent }
    parent = seg[i] }
  members[parent] = members[parent] "\n" stem; count[parent]++; models++ }
END {
  printf "PSB 1\n%d %d\n\n", classes, models
  for (i = 1; i <= classes; ++i) {
    c = order[i]; printf "%s %s %d%s\n\n", c, up[c], count[c] + 0, members[c] }
}' <<<"$MANIFEST" >"$DEST/real.cla"
echo "$(wc -l <<<"$MANIFEST") meshes and real.cla in $DEST"
