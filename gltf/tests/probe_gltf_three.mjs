// SPDX-License-Identifier: BSD-3-Clause
// node probe_gltf_three.mjs NODE_MODULES FILE...: what three.js's GLTFLoader
// makes of each glTF file (.gltf or .glb), one JSON line per file: the glTF
// nodes, meshes and primitives it built objects for, the triangles drawn
// (meshes whose world matrix is not singular: a hidden node is scaled to 0),
// their world bounds, and the image files its textures asked for.  Node has
// no DOM to decode images: textures are stubbed (the request is recorded and
// the file must exist beside FILE); buffers are read from disk.
import fs from 'fs';
import path from 'path';
import { importThree } from './three_node.mjs';

const [modules, ...files] = process.argv.slice(2);
const { THREE, loader: GLTFLoader } = await importThree(modules, 'GLTFLoader');

function probe(file) {
  const dir = path.dirname(file);
  const images = [];
  const loader = new GLTFLoader();
  loader.register((parser) => {
    parser.fileLoader = {   // external buffers, from disk
      load(uri, onLoad, onProgress, onError) {
        fs.readFile(decodeURIComponent(uri), (err, b) => err ? onError(err)
          : onLoad(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength)));
      },
      setRequestHeader() {},
    };
    return {
      name: 'lib3dsc_stub_images',
      loadTexture(index) {
        const uri = parser.json.images[parser.json.textures[index].source].uri;
        images.push(uri);
        if (!fs.existsSync(path.join(dir, decodeURIComponent(uri))))
          return Promise.reject(new Error('image not found: ' + uri));
        return Promise.resolve(new THREE.Texture());
      },
    };
  });
  const bytes = fs.readFileSync(file);
  const data = file.toLowerCase().endsWith('.glb') ? bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length)
    : bytes.toString('utf8');
  return new Promise((resolve, reject) => loader.parse(data, dir + path.sep, (gltf) => {
    const assoc = gltf.parser.associations;
    // One object per node; instances of a mesh are clones sharing one
    // association record, so nodes are counted by object, not by index.
    let nodes = 0;
    const meshes = new Set(), primitives = new Set();
    let triangles = 0;
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    gltf.scene.updateMatrixWorld(true);
    gltf.scene.traverse((o) => {
      const a = assoc.get(o) || {};
      if (a.nodes !== undefined) ++nodes;
      if (a.meshes !== undefined) meshes.add(a.meshes);
      if (!o.isMesh) return;
      primitives.add(a.meshes + '/' + a.primitives);
      if (o.matrixWorld.determinant() === 0) return;
      const g = o.geometry, p = g.attributes.position;
      triangles += (g.index ? g.index.count : p.count) / 3;
      for (let i = 0; i < p.count; i++)
        box.expandByPoint(v.fromBufferAttribute(p, i).applyMatrix4(o.matrixWorld));
    });
    resolve({
      nodes, meshes: meshes.size, primitives: primitives.size, drawn_faces: triangles,
      bounds: box.isEmpty() ? [] : [box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z],
      images: [...new Set(images)].sort(),
    });
  }, reject));
}

for (const file of files) {
  try {
    console.log(JSON.stringify({ file, ...(await probe(file)) }));
  } catch (err) {
    console.log(JSON.stringify({ file, error: String(err && err.message || err) }));
  }
}
