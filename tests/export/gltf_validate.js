// Validates .glb files with the Khronos glTF-Validator (npm package gltf-validator, installed by
// tests/export/gltf_validator.sh into a scratch folder). Usage: node gltf_validate.js MODULE_DIR FILE...
// Prints each file's error/warning/info counts and its error messages; exits 1 if any file has
// an error (or cannot be read), 0 otherwise.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(process.argv[2], 'node_modules', 'gltf-validator'));

async function main(files) {
  let failed = 0;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      maxIssues: 100,
      externalResourceFunction: () => Promise.reject(new Error('external resources are not expected')),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
                ` (validator ${report.validatorVersion})`);
    for (const m of i.messages) if (m.severity <= 1) console.log(`  [${m.severity ? 'warning' : 'error'}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (i.numErrors > 0) failed++;
  }
  return failed;
}

main(process.argv.slice(3)).then((failed) => process.exit(failed ? 1 : 0), (e) => {
  console.error(`gltf_validate: ${e}`);
  process.exit(1);
});
