// Writes the Stanford bunny of the npm package `bunny` (positions and cells) as OBJ files:
// bunny.obj as packaged (3,674 triangles) and bunny-58k.obj, each triangle split in four at its
// edges' midpoints twice (58,784 triangles, the same shape), for tests that need a real model
// of at least 50,000 triangles.
// usage: node scripts/bunny_to_obj.js OUT_DIR   (after `npm install` in third_party/npm)
'use strict';
const fs = require('fs');
const path = require('path');
const bunny = require(path.join(__dirname, '..', 'third_party', 'npm', 'node_modules', 'bunny'));

// One level of midpoint subdivision; midpoints shared between neighbours, so no cracks.
function subdivide(positions, cells) {
  const out = positions.slice();
  const midpoint = new Map();
  const mid = (a, b) => {
    const key = a < b ? `${a},${b}` : `${b},${a}`;
    if (!midpoint.has(key)) {
      const p = positions[a], q = positions[b];
      midpoint.set(key, out.length);
      out.push([(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2]);
    }
    return midpoint.get(key);
  };
  const faces = [];
  for (const [a, b, c] of cells) {
    const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    faces.push([a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]);
  }
  return [out, faces];
}

function write(file, positions, cells, note) {
  const lines = [`# The Stanford bunny, from the npm package "bunny"${note}, by scripts/bunny_to_obj.js`];
  for (const [x, y, z] of positions) lines.push(`v ${x} ${y} ${z}`);
  for (const cell of cells) lines.push('f ' + cell.map((i) => i + 1).join(' '));  // OBJ counts from 1
  fs.writeFileSync(file + '.tmp', lines.join('\n') + '\n');
  fs.renameSync(file + '.tmp', file);
  console.log(`bunny: ${positions.length} vertices, ${cells.length} triangles -> ${file}`);
}

const dir = process.argv[2];
write(path.join(dir, 'bunny.obj'), bunny.positions, bunny.cells, '');
let [positions, cells] = subdivide(bunny.positions, bunny.cells);
[positions, cells] = subdivide(positions, cells);
write(path.join(dir, 'bunny-58k.obj'), positions, cells, ', subdivided twice at edge midpoints');
