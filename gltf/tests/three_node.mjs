// SPDX-License-Identifier: BSD-3-Clause
// three.js for the test scripts under node: loaded from the test-only
// node_modules (build/npm, installed from package-lock.json), which is not on
// the scripts' own resolution path. DIR: --node-modules, else
// $LIB3DSC_NODE_MODULES, else the source tree's build/npm/node_modules.
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

// FileLoader reports progress with the DOM's ProgressEvent, which node lacks.
if (typeof globalThis.ProgressEvent === 'undefined') {
  globalThis.ProgressEvent = class ProgressEvent extends Event {
    constructor(type, init = {}) { super(type); Object.assign(this, init); }
  };
}

export async function importThree(dir, loaderName) {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const root = dir || process.env.LIB3DSC_NODE_MODULES || path.join(here, '..', '..', 'build', 'npm', 'node_modules');
  const url = (p) => pathToFileURL(path.join(root, 'three', ...p)).href;
  const THREE = await import(url(['build', 'three.module.js']));
  const mod = await import(url(['examples', 'jsm', 'loaders', loaderName + '.js']));
  return { THREE, loader: mod[loaderName] };
}
