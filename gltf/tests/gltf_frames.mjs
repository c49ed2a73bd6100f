// SPDX-License-Identifier: BSD-3-Clause
// The glTF's own evaluation by an independent reader (three.js's GLTFLoader and
// AnimationMixer): every mesh's world-space vertex positions at each integer
// frame k, glTF time k / fps, turned from glTF's Y up to 3DS's Z up
// ((x, y, z) -> (x, -z, y)); cameras' and lights' world position and -Z
// direction likewise. Prints one JSON object (the format of
// blender/make_scenes.py's NAME.blender.json) per FILE, one a line, on stdout;
// exit 1 when a FILE could not be read (its line left out, the error on stderr).
//
//   node gltf_frames.mjs FILE.glb|FILE.gltf... [--fps 30] [--frames A:B]
//                        [--animation N|NAME] [--rest] [--corners] [--node-modules DIR]
//
// --frames: default 0 to round(duration * fps) of the animation played (0
// alone without one). --animation: the glTF animation played, default the
// first. --rest: nodes animated, but skins and morph targets not applied (the
// geometry as stored). --corners: each mesh's triangle corners at the first
// frame, world position and unit normal (x, y, z, nx, ny, nz per corner, in
// triangle order; normals as stored, by the normal matrix). Meshes are keyed by their glTF node's name (a node's
// primitives together), with their triangles; also stored_triangles (every
// glTF mesh once), the materials (has a base-colour texture?) and the
// lights' types. Images are not decoded (three.js needs a DOM for that).
import fs from 'node:fs';
import path from 'node:path';
import { importThree } from './three_node.mjs';

function usage(msg) {
  process.stderr.write(`gltf_frames: ${msg}\nusage: node gltf_frames.mjs FILE... [--fps N] [--frames A:B] [--animation N|NAME] [--rest]\n`);
  process.exit(2);
}

const args = process.argv.slice(2);
const opts = { fps: 30, frames: null, animation: null, rest: false, files: [] };
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === '--fps') opts.fps = Number(args[++i]);
  else if (a === '--frames') opts.frames = args[++i];
  else if (a === '--animation') opts.animation = args[++i];
  else if (a === '--rest') opts.rest = true;
  else if (a === '--corners') opts.corners = true;
  else if (a === '--node-modules') opts.nodeModules = args[++i];
  else if (a.startsWith('--')) usage(`unknown option ${a}`);
  else opts.files.push(a);
}
if (!opts.files.length) usage('FILE missing');
if (!(opts.fps > 0)) usage('--fps must be positive');
const { THREE, loader: GLTFLoader } = await importThree(opts.nodeModules, 'GLTFLoader');

// .gltf: external buffers inlined as data URIs (node's fetch reads no files).
function loadInput(file) {
  const bytes = fs.readFileSync(file);
  if (bytes.length >= 4 && bytes.toString('latin1', 0, 4) === 'glTF')
    return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length);
  const json = JSON.parse(bytes.toString('utf8'));
  for (const buffer of json.buffers || []) {
    if (buffer.uri && !buffer.uri.startsWith('data:')) {
      const data = fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(buffer.uri)));
      buffer.uri = 'data:application/octet-stream;base64,' + data.toString('base64');
    }
  }
  return JSON.stringify(json);
}

// Textures are not decoded: an empty Texture for each, so materials still load.
class NoImages {
  constructor(parser) { this.name = 'lib3dsc_no_images'; this.parser = parser; }
  loadTexture() { return Promise.resolve(new THREE.Texture()); }
}

function parse(file) {
  const loader = new GLTFLoader();
  loader.register((parser) => new NoImages(parser));
  return new Promise((resolve, reject) =>
    loader.parse(loadInput(file), path.dirname(file) + '/', resolve, reject));
}

// The glTF node an object draws for: the nearest ancestor (or itself) that is
// one of the parser's node objects (a mesh used by several nodes is cloned, and
// the clones share one association record, so associations cannot tell them apart).
let nodeIndex = new Map();
function nodeName(gltf, object) {
  for (let o = object; o; o = o.parent) {
    if (nodeIndex.has(o)) {
      const i = nodeIndex.get(o), name = gltf.parser.json.nodes[i].name;
      return name !== undefined ? name : `node${i}`;
    }
  }
  return object.name;
}

const round = (x) => Math.round(x * 1e7) / 1e7;
const zUp = (v, out) => { out.push(round(v.x), round(-v.z), round(v.y)); };

// The drawn positions of one three.js mesh, world space: morph targets
// (relative, as glTF's) and the skin applied unless --rest.
function meshPoints(mesh, out) {
  const pos = mesh.geometry.attributes.position;
  const morphs = mesh.geometry.morphAttributes.position;
  const weights = mesh.morphTargetInfluences;
  const v = new THREE.Vector3();
  for (let i = 0; i < pos.count; i++) {
    v.fromBufferAttribute(pos, i);
    if (!opts.rest && morphs && weights) {
      for (let m = 0; m < morphs.length; m++) {
        if (weights[m] === 0) continue;
        const d = morphs[m];
        if (mesh.geometry.morphTargetsRelative)
          v.set(v.x + weights[m] * d.getX(i), v.y + weights[m] * d.getY(i), v.z + weights[m] * d.getZ(i));
        else
          v.lerp(new THREE.Vector3().fromBufferAttribute(d, i), weights[m]);
      }
    }
    if (!opts.rest && mesh.isSkinnedMesh) mesh.applyBoneTransform(i, v);
    v.applyMatrix4(mesh.matrixWorld);
    zUp(v, out);
  }
}

// Triangle corners, world space: position and normal (stored geometry, no skin or morph).
function meshCorners(mesh, out) {
  const g = mesh.geometry, pos = g.attributes.position, nrm = g.attributes.normal;
  const normalMatrix = new THREE.Matrix3().getNormalMatrix(mesh.matrixWorld);
  const p = new THREE.Vector3(), n = new THREE.Vector3();
  const count = g.index ? g.index.count : pos.count;
  for (let c = 0; c < count; c++) {
    const i = g.index ? g.index.getX(c) : c;
    p.fromBufferAttribute(pos, i).applyMatrix4(mesh.matrixWorld);
    zUp(p, out);
    if (nrm) n.fromBufferAttribute(nrm, i).applyMatrix3(normalMatrix).normalize();
    else n.set(0, 0, 0);
    zUp(n, out);
  }
}

function triangles(mesh) {
  const g = mesh.geometry;
  const n = g.index ? g.index.count : g.attributes.position.count;
  return Math.floor(n / 3);
}

async function evaluate(file) {
  const gltf = await parse(file);
  const scene = gltf.scene;
  const nodeObjects = await Promise.all((gltf.parser.json.nodes || []).map((_, i) => gltf.parser.getDependency('node', i)));
  nodeIndex = new Map(nodeObjects.map((o, i) => [o, i]));
  const clips = gltf.animations;
  let clip = null;
  if (opts.animation !== null) {
    const n = Number(opts.animation);
    clip = Number.isInteger(n) && String(n) === opts.animation ? clips[n] : clips.find((c) => c.name === opts.animation);
    if (!clip) throw new Error(`no animation ${opts.animation}`);
  } else if (clips.length) clip = clips[0];

  let first = 0, last = clip ? Math.round(clip.duration * opts.fps) : 0;
  if (opts.frames) {
    const m = /^(-?\d+):(-?\d+)$/.exec(opts.frames);
    if (!m) usage('--frames wants A:B');
    first = Number(m[1]); last = Number(m[2]);
  }

  const mixer = new THREE.AnimationMixer(scene);
  if (clip) {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }

  const result = {
    source: `three.js ${THREE.REVISION} GLTFLoader + AnimationMixer`,
    fps: opts.fps, frames: [], animation: clip ? clip.name : null,
    animations: clips.map((c) => c.name), rest: opts.rest, meshes: {}, views: {},
  };
  const meshes = [], views = [];
  scene.traverse((o) => {
    if (o.isMesh) meshes.push(o);
    else if (o.isCamera || o.isLight) views.push(o);
  });
  // Every glTF mesh once (the clones of a mesh several nodes use share its geometry).
  result.stored_triangles = [...new Set(meshes.map((m) => m.geometry))]
    .reduce((n, g) => n + Math.floor((g.index ? g.index.count : g.attributes.position.count) / 3), 0);
  result.materials = (gltf.parser.json.materials || []).map((m) => ({
    name: m.name, base_color_texture: !!(m.pbrMetallicRoughness && m.pbrMetallicRoughness.baseColorTexture),
  }));
  for (const mesh of meshes) {
    const name = nodeName(gltf, mesh);
    const entry = result.meshes[name] || (result.meshes[name] = { triangles: 0, frames: [] });
    entry.triangles += triangles(mesh);
  }
  const dir = new THREE.Vector3(), at = new THREE.Vector3();
  for (let k = first; k <= last; k++) {
    // glTF stores key times as float32: frame k is the float32 nearest k / fps,
    // so a STEP key written for frame k applies at frame k.
    mixer.setTime(Math.fround(k / opts.fps));
    scene.updateMatrixWorld(true);
    result.frames.push(k);
    const drawn = {};
    for (const mesh of meshes) {
      if (mesh.isSkinnedMesh) mesh.skeleton.update();
      const name = nodeName(gltf, mesh);
      meshPoints(mesh, drawn[name] || (drawn[name] = []));
    }
    for (const name in drawn) result.meshes[name].frames.push(drawn[name]);
  if (opts.corners && k === first) {
    for (const mesh of meshes) {
      const entry = result.meshes[nodeName(gltf, mesh)];
      meshCorners(mesh, entry.corners || (entry.corners = []));
    }
  }
    for (const o of views) {
      const name = nodeName(gltf, o);
      const type = o.isCamera ? 'camera' : o.isDirectionalLight ? 'directional' : o.isSpotLight ? 'spot' : 'point';
      const entry = result.views[name] ||
        (result.views[name] = { kind: o.isCamera ? 'camera' : 'light', type, frames: [] });
      at.setFromMatrixPosition(o.matrixWorld);
      dir.setFromMatrixColumn(o.matrixWorld, 2).negate().normalize();
      const row = [];
      zUp(at, row); zUp(dir, row);
      entry.frames.push(row);
    }
  }
  return result;
}

let status = 0;
for (const file of opts.files) {
  try {
    const line = JSON.stringify(await evaluate(file)) + '\n';
    await new Promise((done) => process.stdout.write(line, done));
  } catch (e) {
    process.stderr.write(`gltf_frames: ${file}: ${e.message || e}\n`);
    status = 1;
  }
}
// exitCode, not exit(): a pipe's pending output is written first.
process.exitCode = status;
