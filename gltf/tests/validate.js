// SPDX-License-Identifier: BSD-3-Clause
// node validate.js NODE_MODULES FILE...: Khronos' glTF validator on each FILE
// (.gltf or .glb), its external resources read beside it; prints one line of
// JSON per file, in order, with the report's issues:
// {"file": F, "errors": N, "warnings": N, "infos": N, "hints": N, "messages": [...]}.
// One process for every file: loading the validator costs more than a file.
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, ...files] = process.argv.slice(2);
const validator = require(path.join(modules, 'gltf-validator'));

function validate(file) {
  const dir = path.dirname(file);
  return validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0,   // all of them
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) => {
        if (err) reject(err.toString()); else resolve(new Uint8Array(data));
      });
    }),
  }).then((report) => {
    const i = report.issues;
    console.log(JSON.stringify({
      file, errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, hints: i.numHints,
      messages: i.messages.map((m) => ({ code: m.code, severity: m.severity, pointer: m.pointer || '', message: m.message })),
    }));
  });
}

(async () => {
  for (const file of files)
    await validate(file);
})().catch((err) => {
  console.error('validate.js: ' + err);
  process.exit(2);
});
