// Writes the Stanford bunny of the npm package `bunny` (positions and cells) as an OBJ file.
// usage: node scripts/bunny_to_obj.js OUT.obj   (run after `npm install` in third_party/npm)
'use strict';
const fs = require('fs');
const path = require('path');
const bunny = require(path.join(__dirname, '..', 'third_party', 'npm', 'node_modules', 'bunny'));

const out = process.argv[2];
const lines = ['# The Stanford bunny, from the npm package "bunny", by scripts/bunny_to_obj.js'];
for (const [x, y, z] of bunny.positions) lines.push(`v ${x} ${y} ${z}`);
// OBJ indices start at 1.
for (const cell of bunny.cells) lines.push('f ' + cell.map((i) => i + 1).join(' '));
const tmp = out + '.tmp';
fs.writeFileSync(tmp, lines.join('\n') + '\n');
fs.renameSync(tmp, out);
console.log(`bunny: ${bunny.positions.length} vertices, ${bunny.cells.length} triangles -> ${out}`);
