// Validates a glTF 2.0 file with Khronos' reference validator (npm gltf-validator): prints its
// counts and every error and warning, exits 1 on an error. usage: node validate-gltf.mjs FILE.gltf
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

const path = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), { uri: path, maxIssues: 100 });
const { numErrors, numWarnings, messages } = report.issues;
for (const m of messages) if (m.severity <= 1) console.log(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
console.log(`${path}: ${numErrors} errors, ${numWarnings} warnings (gltf-validator ${report.validatorVersion})`);
process.exit(numErrors > 0 ? 1 : 0);
