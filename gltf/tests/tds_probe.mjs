// SPDX-License-Identifier: BSD-3-Clause
// What three.js's TDSLoader (a third 3DS reader, after lib3ds and assimp)
// reads of each .3ds file, one JSON object per line on stdout: meshes,
// triangles, materials, the texture file names its materials ask for, and
// errors (an exception, console errors and warnings). Exit 0 when every file
// parsed, 1 when one threw.
//
//   node tds_probe.mjs FILE.3ds... [--node-modules DIR]
//
// Images are not decoded (TextureLoader needs a DOM): the names are recorded.
import fs from 'node:fs';
import path from 'node:path';
import { importThree } from './three_node.mjs';

const usage = 'usage: node tds_probe.mjs FILE.3ds... [--node-modules DIR]\n';
const args = process.argv.slice(2);
const files = [];
let nodeModules = null;
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--node-modules') nodeModules = args[++i];
  else if (!args[i].startsWith('--')) files.push(args[i]);
  else { process.stderr.write(usage); process.exit(2); }
}
if (!files.length) { process.stderr.write(usage); process.exit(2); }

const { THREE, loader: TDSLoader } = await importThree(nodeModules, 'TDSLoader');
let textures = [], errors = [];
THREE.TextureLoader.prototype.load = function (url) {
  textures.push(url);
  return new THREE.Texture();
};
for (const level of ['error', 'warn']) {
  console[level] = (...parts) => errors.push(parts.map(String).join(' '));
}

function read(file) {
  textures = []; errors = [];
  const result = { file, meshes: 0, triangles: 0, vertices: 0, materials: 0, mesh_names: [], textures, errors };
  try {
    const bytes = fs.readFileSync(file);
    // TDSLoader returns an empty group for any other file: the probe says so.
    const root = bytes.length >= 2 ? bytes.readUInt16LE(0) : -1;
    if (![0x4d4d, 0xc23d, 0x3daa].includes(root)) throw new Error(`not a 3DS file (root chunk 0x${root.toString(16)})`);
    const loader = new TDSLoader();
    const group = loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length),
                               path.dirname(file) + '/');
    group.traverse((o) => {
      if (!o.isMesh) return;
      const g = o.geometry, count = g.attributes.position ? g.attributes.position.count : 0;
      result.meshes += 1;
      result.mesh_names.push(o.name);
      result.vertices += count;
      result.triangles += Math.floor((g.index ? g.index.count : count) / 3);
    });
    result.materials = Object.keys(loader.materials).length;
    return [result, true];
  } catch (e) {
    errors.push(String(e && e.stack ? e.stack.split('\n')[0] : e));
    return [result, false];
  }
}

let status = 0;
for (const file of files) {
  const [result, ok] = read(file);
  if (!ok) status = 1;
  await new Promise((done) => process.stdout.write(JSON.stringify(result) + '\n', done));
}
process.exitCode = status;
