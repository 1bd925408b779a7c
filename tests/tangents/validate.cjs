// Runs Khronos' glTF validator (npm package gltf-validator) on each .glb given; prints the
// number of errors and warnings and the first messages, and exits non-zero if any has errors.
// With --require-tangents, every primitive whose material has a normalTexture must also carry
// a TANGENT attribute.
'use strict';
const fs = require('fs');
const validator = require('gltf-validator');

// Normal-mapped primitives without TANGENT, read from the GLB's JSON chunk.
function missingTangents(bytes) {
  const json = JSON.parse(bytes.toString('utf8', 20, 20 + bytes.readUInt32LE(12)));
  let missing = 0;
  for (const mesh of json.meshes || []) {
    for (const primitive of mesh.primitives) {
      const material = (json.materials || [])[primitive.material];
      if (material && material.normalTexture && !('TANGENT' in primitive.attributes)) missing++;
    }
  }
  return missing;
}

async function main(args) {
  const requireTangents = args.includes('--require-tangents');
  const files = args.filter((a) => a !== '--require-tangents');
  let failed = 0;
  for (const file of files) {
    const bytes = fs.readFileSync(file);
    const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 50 });
    const { numErrors, numWarnings } = report.issues;
    const missing = requireTangents ? missingTangents(bytes) : 0;
    const bad = numErrors > 0 || missing > 0;
    console.log(`${bad ? 'FAIL' : 'ok  '} ${file}: ${numErrors} errors, ${numWarnings} warnings` +
                (requireTangents ? `, ${missing} normal-mapped primitives without TANGENT` : ''));
    for (const issue of report.issues.messages.filter((m) => m.severity === 0).slice(0, 5)) {
      console.log(`     ${issue.code} at ${issue.pointer}: ${issue.message}`);
    }
    if (bad) failed++;
  }
  console.log(`${files.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
main(process.argv.slice(2)).catch((error) => { console.error(error); process.exit(1); });
