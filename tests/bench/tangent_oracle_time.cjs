// Times the reference MikkTSpace (npm package mikktspace) on the de-indexed mesh tangent_bench
// dumped: median of RUNS runs. usage: node tangent_oracle_time.cjs FILE [RUNS]
'use strict';
const fs = require('fs');
const { generateTangents } = require('mikktspace');
const bytes = fs.readFileSync(process.argv[2]);
const runs = Number(process.argv[3] || 3);
const floats = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
const corners = floats.length / 8;
const positions = floats.slice(0, 3 * corners);
const normals = floats.slice(3 * corners, 6 * corners);
const uvs = floats.slice(6 * corners, 8 * corners);
const times = [];
for (let r = 0; r < runs; r++) {
  const started = process.hrtime.bigint();
  generateTangents(positions, normals, uvs);
  times.push(Number(process.hrtime.bigint() - started) / 1e6);
}
times.sort((a, b) => a - b);
const ms = times[Math.floor(runs / 2)];
console.log(`  reference (npm mikktspace, WebAssembly) ${ms.toFixed(1)} ms  ${(corners / 3 / ms / 1e3).toFixed(2)} M triangles/s`);
