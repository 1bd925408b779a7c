// Compares our tangents with the reference MikkTSpace (npm package `mikktspace`, the reference
// implementation compiled to WebAssembly) on the meshes tangent_dump wrote.
// usage: node oracle.cjs DIR [--max-angle DEG]
// For every corner of every non-degenerate triangle: the angle between our tangent and the
// reference's must be at most the bound (1e-3 degrees by default) and our w must be the
// reference's negated (glTF's v runs the other way). Where neither defines a tangent (a corner of
// a triangle without UV area that no group reaches) the reference leaves its default (1, 0, 0)
// or zero and ours a fallback: those corners must agree on being undefined. Where only the
// reference's is undefined (its float angle weights all rounded to zero) ours must be unit. Prints max and mean angle per mesh, and for
// meshes whose file supplies tangents, their angle to the reference too.
'use strict';
const fs = require('fs');
const path = require('path');
const { generateTangents } = require('mikktspace');

const args = process.argv.slice(2);
const dir = args[0];
const maxAngleIndex = args.indexOf('--max-angle');
const maxAngle = maxAngleIndex >= 0 ? Number(args[maxAngleIndex + 1]) : 1e-3;

function readMesh(file) {
  const buffer = fs.readFileSync(file);
  if (buffer.toString('latin1', 0, 4) !== 'BVTG') throw new Error(`${file}: not a tangent dump`);
  const corners = buffer.readUInt32LE(4);
  const hasFile = buffer.readUInt32LE(8) !== 0;
  const floatCount = corners * (3 + 3 + 2 + 4 + (hasFile ? 4 : 0));
  const floats = new Float32Array(buffer.buffer.slice(buffer.byteOffset + 12, buffer.byteOffset + 12 + 4 * floatCount));
  let at = 0;
  const take = (n) => { const a = floats.slice(at, at + n * corners); at += n * corners; return a; };
  const mesh = { corners, positions: take(3), normals: take(3), uvs: take(2), ours: take(4) };
  mesh.file = hasFile ? take(4) : null;
  mesh.defined = buffer.subarray(12 + 4 * floatCount, 12 + 4 * floatCount + corners);
  return mesh;
}

function sameCorner(m, a, b) {
  for (let k = 0; k < 3; k++) {
    if (m.positions[3 * a + k] !== m.positions[3 * b + k] || m.normals[3 * a + k] !== m.normals[3 * b + k]) return false;
  }
  return m.uvs[2 * a] === m.uvs[2 * b] && m.uvs[2 * a + 1] === m.uvs[2 * b + 1];
}

// Degenerate: two corners alike, non-finite data, or no UV area (no tangent direction at all).
function degenerate(m, t) {
  const c = [3 * t, 3 * t + 1, 3 * t + 2];
  if (sameCorner(m, c[0], c[1]) || sameCorner(m, c[1], c[2]) || sameCorner(m, c[0], c[2])) return true;
  for (const k of c) {
    for (let j = 0; j < 3; j++) if (!isFinite(m.positions[3 * k + j]) || !isFinite(m.normals[3 * k + j])) return true;
  }
  const u = m.uvs;
  const area = (u[2 * c[1]] - u[2 * c[0]]) * (u[2 * c[2] + 1] - u[2 * c[0] + 1]) -
               (u[2 * c[1] + 1] - u[2 * c[0] + 1]) * (u[2 * c[2]] - u[2 * c[0]]);
  return !(Math.abs(area) > 1.17549435e-38);
}

function angleDeg(a, i, b, j) {
  let dot = 0, la = 0, lb = 0;
  for (let k = 0; k < 3; k++) { dot += a[4 * i + k] * b[4 * j + k]; la += a[4 * i + k] ** 2; lb += b[4 * j + k] ** 2; }
  const c = Math.max(-1, Math.min(1, dot / Math.sqrt(la * lb)));
  // acos loses precision near 1; the cross product's length is exact there.
  let cross = 0;
  const ax = [a[4 * i], a[4 * i + 1], a[4 * i + 2]], bx = [b[4 * j], b[4 * j + 1], b[4 * j + 2]];
  const x = ax[1] * bx[2] - ax[2] * bx[1], y = ax[2] * bx[0] - ax[0] * bx[2], z = ax[0] * bx[1] - ax[1] * bx[0];
  cross = Math.sqrt(x * x + y * y + z * z) / Math.sqrt(la * lb);
  return Math.atan2(cross, c) * 180 / Math.PI;
}

let failures = 0, meshes = 0;
const rows = [];
for (const name of fs.readdirSync(dir).filter((f) => f.endsWith('.bin')).sort()) {
  const m = readMesh(path.join(dir, name));
  const started = process.hrtime.bigint();
  const ref = generateTangents(m.positions, m.normals, m.uvs);
  const refMs = Number(process.hrtime.bigint() - started) / 1e6;
  let max = 0, sum = 0, count = 0, wrongW = 0, excluded = 0, fileMax = 0, fileSum = 0;
  let bothUndefined = 0, refUndefined = 0, undefinedMismatch = 0;
  for (let t = 0; t < m.corners / 3; t++) {
    if (degenerate(m, t)) { excluded += 3; continue; }
    for (let k = 3 * t; k < 3 * t + 3; k++) {
      const rx = ref[4 * k], ry = ref[4 * k + 1], rz = ref[4 * k + 2];
      const refZero = rx === 0 && ry === 0 && rz === 0;
      const refDefault = rx === 1 && ry === 0 && rz === 0;
      if (!m.defined[k]) {
        bothUndefined++;
        if (!refZero && !refDefault) { undefinedMismatch++; }
        continue;
      }
      if (refZero) {
        refUndefined++;
        const len = Math.hypot(m.ours[4 * k], m.ours[4 * k + 1], m.ours[4 * k + 2]);
        if (!(Math.abs(len - 1) < 1e-5)) undefinedMismatch++;
        continue;
      }
      const a = angleDeg(m.ours, k, ref, k);
      max = Math.max(max, a); sum += a; count++;
      if (m.ours[4 * k + 3] !== -ref[4 * k + 3]) wrongW++;
      if (m.file) { const f = angleDeg(m.file, k, ref, k); fileMax = Math.max(fileMax, f); fileSum += f; }
    }
  }
  const ok = max <= maxAngle && wrongW === 0 && undefinedMismatch === 0 && count > 0;
  if (!ok) failures++;
  meshes++;
  rows.push(`${ok ? 'ok  ' : 'FAIL'} ${name.replace('.bin', '').padEnd(28)} ${String(m.corners / 3).padStart(7)} tris ` +
            `max ${max.toExponential(2)} deg, mean ${(count ? sum / count : 0).toExponential(2)} deg, ` +
            `w wrong ${wrongW}, degenerate ${excluded}, undefined in both ${bothUndefined}, ` +
            `in the reference only ${refUndefined}, disagreeing ${undefinedMismatch}; reference ${refMs.toFixed(1)} ms` +
            (m.file ? `; file tangents vs reference: max ${fileMax.toFixed(3)} deg, mean ${(fileSum / count).toFixed(4)} deg` : ''));
}
for (const row of rows) console.log(row);
console.log(`${meshes - failures} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
